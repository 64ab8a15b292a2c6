// Output files are written to a temporary file beside the target and renamed when complete, so a
// failed run never leaves a partial or corrupt file behind (docs/architecture.md, Files). A run
// that writes several files stages them all in a private folder inside the output folder and
// moves them into place only once every one is written (StagedDirectory), so a full disk leaves
// the previous set whole.
#pragma once

#include <filesystem>
#include <string>

namespace seakeep::core {

// Writes `content` to `path` atomically: a temporary file created exclusively beside it
// (O_CREAT|O_EXCL|O_NOFOLLOW: a planted file or symlink of that name is never followed), written,
// fsynced, renamed over `path`, then the folder fsynced. Stale temporaries of `path` left by dead
// processes (kill -9) are removed first. Throws InputError naming `path` on failure.
void write_file_atomically(const std::string& path, const std::string& content);

// The files of one run, written into a private staging folder inside `target`
// (`target/.staging.<pid>.<random>`, created exclusively) and moved into `target` by commit():
// each staged file replaces the file of the same relative path; other files of `target` are
// left alone. Until commit() the previous files are untouched; the destructor removes the
// staging folder (every error path). Staging folders of dead processes are removed on creation,
// after finishing the moves of a commit that was cut short (its journal lists them), so that an
// interruption between the renames never leaves a mix of old and new files for the next run.
class StagedDirectory {
 public:
  explicit StagedDirectory(const std::string& target);  // creates `target` when missing
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  // The staging folder, for writers that draw files there themselves (figures).
  const std::filesystem::path& path() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }
  // Writes and fsyncs `staging/relative` (sub-folders created). Throws InputError naming the
  // final path on failure.
  void write(const std::string& relative, const std::string& content);
  // Fsyncs every staged file, renames them into `target` (folders created), fsyncs the folders
  // and removes the staging folder. The renames need no space, so a full disk fails before them.
  void commit();

 private:
  std::filesystem::path target_, staging_;
  bool done_ = false;
};

}  // namespace seakeep::core
