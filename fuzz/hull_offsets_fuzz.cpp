// libFuzzer target for the hull offsets long-CSV reader (hullgen/offsets_io.hpp) and, for a valid
// hull, its sections and hydrostatics at mid-depth. Anything but core::InputError is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "seakeep/core/error.hpp"
#include "seakeep/hullgen/hydrostatics.hpp"
#include "seakeep/hullgen/offsets_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto hull = seakeep::hullgen::parse_long_csv(in, "fuzz.csv");
    if (hull.stations.size() <= 64 && hull.depth() > 0.0)
      seakeep::hullgen::compute_hydrostatics(hull, {0.5 * hull.depth(), 0.0, 0.0}, 1025.0, 0.0);
  } catch (const seakeep::core::InputError&) {
  } catch (const seakeep::core::NumericalError&) {
  }
  return 0;
}
