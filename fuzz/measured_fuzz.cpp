// libFuzzer target for the measured-data reader of seakeep compare (compare/measured.hpp,
// docs/compare.md): metadata, header, units and rows. Anything but core::InputError is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "seakeep/compare/measured.hpp"
#include "seakeep/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    seakeep::compare::parse_measured(in, "fuzz.csv");
  } catch (const seakeep::core::InputError&) {
  }
  return 0;
}
