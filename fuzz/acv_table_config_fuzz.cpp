// libFuzzer target for the `seakeep kernel tabulate` TOML configuration reader
// (acv_kernel/table_config.hpp). Any exception other than core::InputError is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "seakeep/acv_kernel/table_config.hpp"
#include "seakeep/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    seakeep::acv_kernel::parse_table_config(std::string(reinterpret_cast<const char*>(data), size), "fuzz.toml");
  } catch (const seakeep::core::InputError&) {
  }
  return 0;
}
