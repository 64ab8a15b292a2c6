// libFuzzer target for the reader of the resumable-tabulation journal (acv_kernel/kernel_table.hpp
// open_journal; docs/acv_kernel_table.md "Resuming"). The input is written as the journal of a
// fixed small configuration, tried as is and behind that configuration's valid header (so that
// the records are reached). Anything but core::InputError is a bug.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "seakeep/acv_kernel/kernel_table.hpp"
#include "seakeep/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace ak = seakeep::acv_kernel;
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("seakeep_fuzz_journal_" + std::to_string(::getpid()))).string();
  ak::TableSpec spec;
  spec.params = {1.0, 5.0, 0.5};
  spec.times = {0.5, 1.0};
  spec.rx = {0.0, 0.1, 0.2};
  spec.ry = {0.0, 0.1};
  std::filesystem::remove(path);
  ak::open_journal(spec, path);  // writes the valid header
  std::ifstream h(path, std::ios::binary);
  const std::string header((std::istreambuf_iterator<char>(h)), std::istreambuf_iterator<char>());
  h.close();
  const std::string input(reinterpret_cast<const char*>(data), size);
  for (const std::string& bytes : {input, header + input}) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    try {
      for (const auto& s : ak::open_journal(spec, path))
        if (s.index >= spec.times.size()) __builtin_trap();
    } catch (const seakeep::core::InputError&) {
    }
  }
  return 0;
}
