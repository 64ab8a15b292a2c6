// libFuzzer target for the binary KS table reader (acv_kernel/kernel_table.hpp, format in
// docs/acv_kernel_table.md). The input is tried as is and, so that the fuzzer gets past the
// checksum, with a correct CRC-32 appended. Any exception other than core::InputError is a bug.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "seakeep/acv_kernel/kernel_table.hpp"
#include "seakeep/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace ak = seakeep::acv_kernel;
  std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const auto t = ak::parse_table(bytes, "fuzz.kst");
    (void)ak::interpolate(t, 0, 0.5, 0.1);
  } catch (const seakeep::core::InputError&) {
  }
  const std::uint32_t crc = ak::crc32(data, size);
  char tail[4];
  std::memcpy(tail, &crc, 4);
  bytes.append(tail, 4);
  try {
    const auto t = ak::parse_table(bytes, "fuzz.kst");
    (void)ak::interpolate(t, 0, 0.5, 0.1);
    (void)ak::table_info(t);
  } catch (const seakeep::core::InputError&) {
  }
  return 0;
}
