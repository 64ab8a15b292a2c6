#include "seakeep/core/atomic_file.hpp"

#include <filesystem>
#include <fstream>
#include <system_error>
#include <unistd.h>

#include "seakeep/core/error.hpp"

namespace seakeep::core {

void write_file_atomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  fs::path temp = target;
  temp += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, "", "cannot create output file");
    out << content;
    out.flush();
    if (!out) {
      std::error_code ignored;
      fs::remove(temp, ignored);
      throw InputError(path, "", "write failed");
    }
  }
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw InputError(path, "", "cannot rename temporary file into place: " + ec.message());
  }
}

}  // namespace seakeep::core
