// Atomic file output (core/atomic_file.hpp, issue 21): temporaries are created exclusively and
// never through a planted symlink, stale ones of dead processes are removed, and a staged set of
// files appears in its folder only on commit.
#include "seakeep/core/atomic_file.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "seakeep/core/error.hpp"

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("seakeep_atomic_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The id of a process that has exited and been reaped (a child that exits at once).
pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

struct Cleanup {
  ~Cleanup() { fs::remove_all(fs::temp_directory_path() / ("seakeep_atomic_" + std::to_string(::getpid()))); }
} cleanup;

}  // namespace

// Before: the temporary was `<out>.tmp.<pid>` opened with truncation, so a symlink planted under
// that name redirected the write to the file it points at.
TEST(AtomicFile, APlantedSymlinkIsNeverFollowed) {
  const fs::path d = fresh_dir("symlink");
  std::ofstream(d / "victim") << "precious\n";
  const fs::path out = d / "out.csv";
  fs::create_symlink(d / "victim", out.string() + ".tmp." + std::to_string(::getpid()));
  seakeep::core::write_file_atomically(out.string(), "new table\n");
  EXPECT_EQ(read(d / "victim"), "precious\n");
  EXPECT_EQ(read(out), "new table\n");
  EXPECT_FALSE(fs::is_symlink(out));
}

// kill -9 leaves `<out>.tmp.<pid>[.*]`: those of dead processes go, a live process's stays.
TEST(AtomicFile, StaleTemporariesOfDeadProcessesAreRemoved) {
  const fs::path d = fresh_dir("stale");
  const std::string out = (d / "out.csv").string();
  const std::string dead = out + ".tmp." + std::to_string(dead_pid()), live = out + ".tmp." + std::to_string(::getppid());
  std::ofstream(dead) << "torn";
  std::ofstream(dead + ".x7k2") << "torn";
  std::ofstream(live) << "another run's";
  std::ofstream(d / "victim") << "precious\n";
  const std::string dead_link = out + ".tmp." + std::to_string(dead_pid()) + ".ab";
  fs::create_symlink(d / "victim", dead_link);
  seakeep::core::write_file_atomically(out, "x\n");
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_FALSE(fs::exists(dead + ".x7k2"));
  EXPECT_FALSE(fs::is_symlink(dead_link));
  EXPECT_EQ(read(d / "victim"), "precious\n");  // the link removed, not its target
  EXPECT_TRUE(fs::exists(live));
  EXPECT_EQ(read(out), "x\n");
}

TEST(StagedDirectory, FilesAppearOnlyOnCommitAndOthersAreKept) {
  const fs::path d = fresh_dir("staged");
  std::ofstream(d / "a.csv") << "old a\n";
  std::ofstream(d / "mine.txt") << "the user's\n";
  {
    seakeep::core::StagedDirectory stage(d.string());
    stage.write("a.csv", "new a\n");
    stage.write("plots/b.svg", "new b\n");
    EXPECT_EQ(read(d / "a.csv"), "old a\n");
    EXPECT_FALSE(fs::exists(d / "plots"));
    stage.commit();
  }
  EXPECT_EQ(read(d / "a.csv"), "new a\n");
  EXPECT_EQ(read(d / "plots" / "b.svg"), "new b\n");
  EXPECT_EQ(read(d / "mine.txt"), "the user's\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++entries;
  EXPECT_EQ(entries, 3);  // a.csv, mine.txt, plots: no staging folder left
}

TEST(StagedDirectory, AnAbandonedSetLeavesTheFolderAsItWas) {
  const fs::path d = fresh_dir("abandoned");
  std::ofstream(d / "a.csv") << "old a\n";
  std::ofstream(d / (".staging." + std::to_string(dead_pid()) + ".zz")) << "stale";  // kill -9 of an earlier run
  try {
    seakeep::core::StagedDirectory stage(d.string());
    stage.write("a.csv", "new a\n");
    throw seakeep::core::InputError("x", "", "a later file failed");
  } catch (const seakeep::core::InputError&) {
  }
  EXPECT_EQ(read(d / "a.csv"), "old a\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++entries;
  EXPECT_EQ(entries, 1);
}

// A commit cut short between its renames (kill -9 or a power loss, here injected after the first
// rename) leaves some new files beside old ones (issue 21); the next run into the folder finishes
// it from the dead run's journal, so the folder is all new.
TEST(StagedDirectory, ACommitCutShortIsFinishedByTheNextRun) {
  const fs::path d = fresh_dir("cut_short");
  for (const char* f : {"a.csv", "b.csv", "c.csv"}) std::ofstream(d / f) << "old\n";
  const pid_t child = ::fork();
  if (child == 0) {
    ::setenv("SEAKEEP_FAULT_COMMIT_CRASH_AFTER", "1", 1);
    seakeep::core::StagedDirectory stage(d.string());
    for (const char* f : {"a.csv", "b.csv", "c.csv"}) stage.write(f, "new\n");
    stage.commit();
    std::_Exit(0);  // not reached
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 9);
  int fresh = 0;
  for (const char* f : {"a.csv", "b.csv", "c.csv"}) fresh += read(d / f) == "new\n";
  EXPECT_EQ(fresh, 1);  // the mix the interruption leaves
  { seakeep::core::StagedDirectory next(d.string()); }  // the next run, even one that commits nothing
  for (const char* f : {"a.csv", "b.csv", "c.csv"}) EXPECT_EQ(read(d / f), "new\n") << f;
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++entries;
  EXPECT_EQ(entries, 3);  // no staging folder left
}

// A process ended by exit() while staging (PLplot's plexit on an error does so) leaves no staging
// folder: the destructors do not run, the atexit handler does.
TEST(StagedDirectory, ExitWhileStagingLeavesNoStagingFolder) {
  const fs::path d = fresh_dir("exit");
  const pid_t child = ::fork();
  if (child == 0) {
    seakeep::core::StagedDirectory stage(d.string());
    stage.write("a.csv", "new a\n");
    std::exit(1);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++entries;
  EXPECT_EQ(entries, 0);
}
