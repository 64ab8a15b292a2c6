// Reading and writing hull offsets in any of the supported formats (docs/hull_formats.md): the
// long CSV x,z,y (offsets_io.hpp), the native format (native_offsets.hpp) and PDSTRIP's section
// file (pdstrip_offsets.hpp). The format is given or detected from the extension (.csv,
// .offsets) and otherwise from the first line.
#pragma once

#include <optional>
#include <string>

#include "seakeep/hullgen/hull.hpp"

namespace seakeep::hullgen {

enum class OffsetsFormat { Auto, LongCsv, Native, Pdstrip };

// "auto", "csv", "offsets", "pdstrip"; throws InputError naming `field` for anything else.
OffsetsFormat offsets_format(const std::string& name, const std::string& field = "--format");

// The format of `text` (the file's content) read from `path`; throws InputError when it cannot
// be told (the message asks for an explicit format).
OffsetsFormat detect_offsets_format(const std::string& path, const std::string& text);

struct OffsetsReadOptions {
  OffsetsFormat format = OffsetsFormat::Auto;
  // Metres per file unit given by the user; nullopt: the file's own units, else metres. A native
  // file that states other units than given is refused.
  std::optional<double> unit_scale;
};

Hull read_offsets_file(const std::string& path, const OffsetsReadOptions& options = {});
Hull parse_offsets_text(const std::string& text, const std::string& source, const OffsetsReadOptions& options = {});

// The file content of `hull` for an output path: native format for ".offsets" or for a demihull
// pair (the long CSV cannot carry the separation: a pair to ".csv" is refused), else long CSV.
std::string format_offsets_for(const std::string& path, const Hull& hull);

}  // namespace seakeep::hullgen
