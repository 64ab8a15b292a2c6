#include "seakeep/core/atomic_file.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <mutex>
#include <random>
#include <set>
#include <signal.h>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>
#include <vector>

#include "seakeep/core/error.hpp"

namespace seakeep::core {

namespace fs = std::filesystem;

namespace {

std::string errno_text(int e) { return std::strerror(e); }

std::string random_suffix() {
  static std::mt19937_64 engine{std::random_device{}() ^ static_cast<std::uint64_t>(::getpid())};
  static const char* kDigits = "0123456789abcdefghijklmnopqrstuvwxyz";
  std::string s;
  for (int i = 0; i < 8; ++i) s += kDigits[engine() % 36];
  return s;
}

// Writes all of `content` to `fd`, then fsyncs it; returns 0 or the errno of the failure.
int write_all(int fd, const std::string& content) {
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += static_cast<std::size_t>(n);
  }
  return ::fsync(fd) == 0 ? 0 : errno;
}

void fsync_path(const fs::path& p, int flags) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC | flags);
  if (fd < 0) return;
  ::fsync(fd);  // a folder's fsync may be refused (EINVAL on some file systems): best effort
  ::close(fd);
}

void fsync_folder(const fs::path& dir) { fsync_path(dir.empty() ? fs::path(".") : dir, O_DIRECTORY); }

// True when `name` is `<prefix><pid>` or `<prefix><pid>.<anything>` and no process `pid` lives.
bool left_by_dead_process(const std::string& name, const std::string& prefix) {
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return false;
  std::size_t end = prefix.size();
  long pid = 0;
  while (end < name.size() && name[end] >= '0' && name[end] <= '9' && pid < 1'000'000'000) pid = 10 * pid + (name[end++] - '0');
  if (end == prefix.size() || (end < name.size() && name[end] != '.')) return false;
  return pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

// Removes the entries of `dir` named `<prefix><dead pid>[.*]` (files, symlinks themselves, or
// staging folders): what kill -9 leaves behind.
void remove_stale(const fs::path& dir, const std::string& prefix) {
  std::error_code ec;
  for (fs::directory_iterator it(dir.empty() ? fs::path(".") : dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (!left_by_dead_process(it->path().filename().string(), prefix)) continue;
    std::error_code ignored;
    if (it->is_symlink(ignored) || !it->is_directory(ignored))
      fs::remove(it->path(), ignored);
    else
      fs::remove_all(it->path(), ignored);
  }
}

constexpr const char* kCommitJournal = ".commit";

// Moves the files of `list` (relative paths) from `staging` into `target`, creating folders.
void move_into_place(const fs::path& staging, const fs::path& target, const std::vector<fs::path>& list,
                     std::set<fs::path>& folders) {
  std::error_code ec;
  // Fault injection for the tests: die after this many renames, as kill -9 or a power loss would.
  const char* crash = std::getenv("SEAKEEP_FAULT_COMMIT_CRASH_AFTER");
  const long crash_after = crash ? std::atol(crash) : -1L;
  long renamed = 0;
  for (const auto& f : list) {
    const fs::path to = target / f;
    if (to.parent_path() != target) {
      fs::create_directories(to.parent_path(), ec);
      if (ec) throw InputError(to.string(), "", "cannot create directory: " + ec.message());
      folders.insert(to.parent_path());
    }
    if (!fs::exists(fs::symlink_status(staging / f))) continue;  // moved before the interruption
    if (::rename((staging / f).c_str(), to.c_str()) != 0)
      throw InputError(to.string(), "", "cannot move the staged file into place: " + errno_text(errno));
    if (crash_after >= 0 && ++renamed >= crash_after) ::_exit(9);
  }
}

// A commit cut short between its renames (kill -9, power loss) would leave the target with some
// new files beside old ones. Its staging folder still holds the journal and the unmoved files:
// finish the moves, so the target is all new.
void roll_forward_interrupted_commits(const fs::path& target, const std::string& prefix) {
  std::error_code ec;
  for (fs::directory_iterator it(target, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path staging = it->path();
    if (!left_by_dead_process(staging.filename().string(), prefix) || !fs::is_regular_file(staging / kCommitJournal)) continue;
    std::ifstream in(staging / kCommitJournal);
    std::vector<fs::path> list;
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) list.push_back(line);
    std::set<fs::path> folders{target};
    move_into_place(staging, target, list, folders);
    for (const auto& d : folders) fsync_folder(d);
  }
}

// Creates `base.<random>` exclusively (never following a symlink); returns its descriptor and name.
int create_exclusive(const fs::path& base, fs::path& made, const std::string& report_as) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name = base.string();  // appended in steps: GCC 12 warns (-Wrestrict, PR 105329) on "." + s
    name += '.';
    name += random_suffix();
    made = name;
    const int fd = ::open(made.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) return fd;
    if (errno != EEXIST) throw InputError(report_as, "", "cannot create output file: " + errno_text(errno));
  }
  throw InputError(report_as, "", "cannot create a temporary file beside it");
}

void write_new_file(const fs::path& temp_base, const std::string& report_as, const std::string& content, fs::path& made) {
  const int fd = create_exclusive(temp_base, made, report_as);
  const int e = write_all(fd, content);
  const int c = ::close(fd) == 0 ? 0 : errno;
  if (e != 0 || c != 0) {
    std::error_code ignored;
    fs::remove(made, ignored);
    throw InputError(report_as, "", "write failed: " + errno_text(e != 0 ? e : c));
  }
}

// Staging folders alive in this process, removed at exit() too: a library that ends the process on
// an error (PLplot's plexit calls exit) skips the destructors, not the atexit handlers.
std::mutex& live_mutex() {
  static std::mutex m;
  return m;
}
std::set<std::string>& live_staging() {
  static std::set<std::string>* live = new std::set<std::string>;  // outlives static destruction
  return *live;
}
void remove_live_staging() {
  std::lock_guard lock(live_mutex());
  for (const auto& dir : live_staging()) {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
  live_staging().clear();
}
void track_staging(const fs::path& dir, bool alive) {
  static const bool registered = [] { return std::atexit(remove_live_staging) == 0; }();
  (void)registered;
  std::lock_guard lock(live_mutex());
  if (alive) live_staging().insert(dir.string());
  else live_staging().erase(dir.string());
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& content) {
  const fs::path target(path);
  const std::string prefix = target.filename().string() + ".tmp.";
  remove_stale(target.parent_path(), prefix);
  fs::path temp = target.parent_path() / (prefix + std::to_string(::getpid()));
  write_new_file(fs::path(temp), path, content, temp);
  if (::rename(temp.c_str(), target.c_str()) != 0) {
    const int e = errno;
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw InputError(path, "", "cannot rename temporary file into place: " + errno_text(e));
  }
  fsync_folder(target.parent_path());
}

StagedDirectory::StagedDirectory(const std::string& target) : target_(target) {
  std::error_code ec;
  fs::create_directories(target_, ec);
  if (ec) throw InputError(target, "", "cannot create output directory: " + ec.message());
  if (!fs::is_directory(target_)) throw InputError(target, "", "exists and is not a directory");
  const std::string prefix = ".staging.";
  roll_forward_interrupted_commits(target_, prefix);
  remove_stale(target_, prefix);
  for (int attempt = 0; attempt < 100; ++attempt) {
    staging_ = target_ / (prefix + std::to_string(::getpid()) + "." + random_suffix());
    if (::mkdir(staging_.c_str(), 0700) == 0) {  // exclusive: fails on any existing entry
      track_staging(staging_, true);
      return;
    }
    if (errno != EEXIST) throw InputError(target, "", "cannot create staging directory: " + errno_text(errno));
  }
  throw InputError(target, "", "cannot create staging directory");
}

StagedDirectory::~StagedDirectory() {
  track_staging(staging_, false);
  if (done_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void StagedDirectory::write(const std::string& relative, const std::string& content) {
  const fs::path final_path = target_ / relative;
  const fs::path at = staging_ / relative;
  std::error_code ec;
  fs::create_directories(at.parent_path(), ec);
  if (ec) throw InputError(final_path.string(), "", "cannot create staging directory: " + ec.message());
  fs::path temp;
  fs::path base = at;
  base += ".new";
  write_new_file(base, final_path.string(), content, temp);
  if (::rename(temp.c_str(), at.c_str()) != 0) throw InputError(final_path.string(), "", "cannot stage: " + errno_text(errno));
}

void StagedDirectory::commit() {
  // Every staged regular file, fsynced (figures drawn by other writers included).
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(staging_, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file() && !it->is_symlink()) files.push_back(fs::relative(it->path(), staging_));
  if (ec) throw InputError(target_.string(), "", "cannot list the staged files: " + ec.message());
  for (const auto& f : files) fsync_path(staging_ / f, O_NOFOLLOW);
  // The journal of the moves, fsynced before the first: the next run into this target finishes
  // a commit that was cut short (roll_forward_interrupted_commits).
  std::string journal;
  for (const auto& f : files) journal += f.string() + "\n";
  fs::path temp;
  write_new_file(staging_ / kCommitJournal, (target_ / kCommitJournal).string(), journal, temp);
  if (::rename(temp.c_str(), (staging_ / kCommitJournal).c_str()) != 0)
    throw InputError(target_.string(), "", "cannot write the commit journal: " + errno_text(errno));
  fsync_folder(staging_);
  std::set<fs::path> folders{target_};
  move_into_place(staging_, target_, files, folders);
  for (const auto& d : folders) fsync_folder(d);
  fs::remove_all(staging_, ec);
  fsync_folder(target_);
  done_ = true;
}

}  // namespace seakeep::core
