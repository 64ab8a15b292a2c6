// libFuzzer target for the PDSTRIP section-file reader (hullgen/pdstrip_offsets.hpp), through the
// format detection of hullgen/offsets_file.hpp, and the hydrostatics of what it accepts.
#include <cstddef>
#include <cstdint>
#include <string>

#include "seakeep/core/error.hpp"
#include "seakeep/hullgen/hydrostatics.hpp"
#include "seakeep/hullgen/offsets_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    seakeep::hullgen::OffsetsReadOptions o;
    o.format = seakeep::hullgen::OffsetsFormat::Pdstrip;
    const auto hull = seakeep::hullgen::parse_offsets_text(text, "fuzz.out", o);
    if (hull.stations.size() <= 64 && hull.depth() > 0.0)
      seakeep::hullgen::compute_hydrostatics(hull, {0.5 * hull.depth(), 0.0, 0.0}, 1025.0, 0.0);
    seakeep::hullgen::parse_offsets_text(text, "fuzz", {});  // auto-detection on the same bytes
  } catch (const seakeep::core::InputError&) {
  } catch (const seakeep::core::NumericalError&) {
  }
  return 0;
}
