// Output files are written to a temporary file beside the target and renamed when complete, so a
// failed run never leaves a partial or corrupt file behind (ARCHITECTURE.md, Files).
#pragma once

#include <string>

namespace seakeep::core {

// Writes `content` to `path` atomically (write temp, flush, rename). Throws InputError on failure.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace seakeep::core
