// libFuzzer target for the section offsets CSV reader (strip/section_offsets.hpp) and, when the
// text is a valid section, the shape and mesh built from it. Any exception other than
// core::InputError, and any sanitizer report, is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "seakeep/core/error.hpp"
#include "seakeep/strip/section_mesh.hpp"
#include "seakeep/strip/section_offsets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto points = seakeep::strip::parse_section_offsets(in, "fuzz.csv");
    const auto shape = seakeep::strip::polyline_section(points, "fuzz.csv");
    if (shape.pieces().size() <= 16) seakeep::strip::discretise(shape, seakeep::strip::allocate_segments(shape, 16));
  } catch (const seakeep::core::InputError&) {
  }
  return 0;
}
