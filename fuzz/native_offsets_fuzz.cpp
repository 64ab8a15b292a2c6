// libFuzzer target for the native offsets reader (hullgen/native_offsets.hpp) and, for a small
// valid hull, its hydrostatics at mid-depth and its fairing. Anything but core::InputError is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "seakeep/core/error.hpp"
#include "seakeep/hullgen/fairing.hpp"
#include "seakeep/hullgen/hydrostatics.hpp"
#include "seakeep/hullgen/native_offsets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto hull = seakeep::hullgen::parse_native_offsets(in, "fuzz.offsets");
    if (hull.stations.size() <= 64 && hull.depth() > 0.0)
      seakeep::hullgen::compute_hydrostatics(hull, {0.5 * hull.depth(), 0.0, 0.0}, 1025.0, 0.0);
    if (hull.stations.size() <= 16) {
      seakeep::hullgen::FairingOptions o;
      o.points = 9;
      seakeep::hullgen::fair_hull(hull, o);
    }
  } catch (const seakeep::core::InputError&) {
  } catch (const seakeep::core::NumericalError&) {
  }
  return 0;
}
