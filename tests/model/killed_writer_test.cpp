// SPDX-License-Identifier: GPL-3.0-or-later
// Data safety: a writer killed at any moment (no handler, no clean-up) leaves the cell file as it
// was before that save, or as that save completed it: never empty, never half a file.
#include "cablecell/model/cell_io.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace cablecell::model {
namespace {

namespace fs = std::filesystem;

// The paper cell with a trajectory of `via_points` points: 4000 give a file of about 270 kB, many
// pages, so that a save takes long enough to be interrupted in the middle of write().
Cell large_cell(const std::string& name, int via_points) {
  Cell cell = testing::paper_cell();
  cell.name = name;
  auto& trajectory = cell.trajectories.front();
  trajectory.via_points.clear();
  for (int k = 0; k < via_points; ++k) {
    const double s = k / static_cast<double>(via_points);
    trajectory.via_points.push_back(
        (ViaPoint() << -4 + 8 * s, -5 + 8 * s, 2.5 * s, 0, 0, testing::deg(k % 90)).finished());
  }
  return cell;
}

class KilledWriter : public ::testing::Test {
 protected:
  void SetUp() override {
    // A memory file system when there is one: fsync() there costs nothing, so the test spends
    // its time writing, not waiting for a disk that other builds keep busy. Rename and the
    // temporary file behave the same on every file system.
    const fs::path shm = "/dev/shm";
    std::error_code ec;
    const fs::path root =
        fs::is_directory(shm, ec) && ::access(shm.c_str(), W_OK) == 0 ? shm : fs::temp_directory_path();
    dir_ = root / ("cablecell-killed-writer-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Temporary files a killed writer left behind (it cannot clean up after a kill).
  std::vector<fs::path> leftovers(const fs::path& keep) {
    std::vector<fs::path> found;
    for (const auto& e : fs::directory_iterator(dir_)) {
      if (e.path() == keep) continue;
      EXPECT_EQ(e.path().filename().string().rfind(".cell.json.tmp-", 0), 0U) << e.path();
      found.push_back(e.path());
    }
    return found;
  }
  void remove_leftovers(const fs::path& keep) {
    for (const auto& path : leftovers(keep)) fs::remove(path);
  }
  fs::path dir_;
};

// The writer, in a child process: saves `cell` (save_cell, or write_file_atomically with its
// text) once, under a file-size limit of `limit` bytes when one is given. The kernel stops a
// write at the limit and kills the process with SIGXFSZ on the next one: a kill at an exact byte
// of the temporary file, whatever the machine's load.
pid_t start_writer(const Cell& cell, const std::string& text, bool whole_save, const fs::path& file,
                   std::optional<rlim_t> limit) {
  const pid_t child = ::fork();
  if (child != 0) return child;
  if (limit) {
    std::signal(SIGXFSZ, SIG_DFL);  // an ignored SIGXFSZ, inherited, would turn the kill into EFBIG
    const rlimit r{*limit, *limit};
    if (::setrlimit(RLIMIT_FSIZE, &r) != 0) ::_exit(5);
  }
  const bool ok = whole_save ? save_cell(cell, file) : write_file_atomically(file, text);
  ::_exit(ok ? 0 : 3);
}

TEST_F(KilledWriter, PreviousFileIsAlwaysIntactAndParseable) {
  const Cell first = large_cell("first", 4000);
  const Cell second = large_cell("second", 4001);
  // What each cell reads back as (angles pass through degrees in the file).
  const Cell first_read = *cell_from_json_text(cell_to_json_text(first)).value;
  const Cell second_read = *cell_from_json_text(cell_to_json_text(second)).value;
  ASSERT_NE(first_read, second_read);
  const std::string first_text = cell_to_json_text(first);
  const std::string second_text = cell_to_json_text(second);
  const fs::path file = dir_ / "cell.json";
  std::string error;
  ASSERT_TRUE(write_file_atomically(file, first_text, &error)) << error;
  const auto size = static_cast<rlim_t>(second_text.size());
  ASSERT_GT(size, 250'000U);

  // Killed at every kind of byte of the new file: before the first, after one, at a page edge,
  // half way, one short of the end. Even cases run the whole save_cell (serialise, then write),
  // odd cases the write alone.
  const rlim_t kill_at[] = {0, 1, 4096, size / 2, size - 1};
  int trial = 0;
  for (const rlim_t limit : kill_at) {
    for (const bool whole_save : {true, false}) {
      SCOPED_TRACE("killed after " + std::to_string(limit) + " bytes" + (whole_save ? ", save_cell" : ""));
      const pid_t child = start_writer(second, second_text, whole_save, file, limit);
      ASSERT_GE(child, 0) << "fork failed";
      int status = 0;
      ASSERT_EQ(::waitpid(child, &status, 0), child);
      ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGXFSZ)
          << "the writer was not killed at the limit (status " << status << ")";
      const auto loaded = load_cell(file);
      ASSERT_TRUE(loaded.ok()) << loaded.problems.front().to_string();
      EXPECT_EQ(*loaded.value, first_read) << "name " << loaded.value->name;
      // The kill left the temporary file it was writing, cut at the limit.
      const auto left = leftovers(file);
      ASSERT_EQ(left.size(), 1U);
      EXPECT_EQ(fs::file_size(left.front()), limit);
      remove_leftovers(file);
      ++trial;
    }
  }
  EXPECT_EQ(trial, 10);

  // A save that completed replaced the file whole, and left nothing beside it.
  for (const bool whole_save : {true, false}) {
    ASSERT_TRUE(write_file_atomically(file, first_text, &error)) << error;
    const pid_t child = start_writer(second, second_text, whole_save, file, std::nullopt);
    ASSERT_GE(child, 0) << "fork failed";
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
    const auto loaded = load_cell(file);
    ASSERT_TRUE(loaded.ok()) << loaded.problems.front().to_string();
    EXPECT_EQ(*loaded.value, second_read) << "name " << loaded.value->name;
    EXPECT_TRUE(leftovers(file).empty());
  }
}

// SIGKILL at moments the test does not choose (between any two instructions, also between the
// write and the rename): the file is always one of the two complete cells.
TEST_F(KilledWriter, KilledAtAnyMomentLeavesOneCompleteCell) {
  const Cell first = large_cell("first", 4000);
  const Cell second = large_cell("second", 4001);
  const Cell first_read = *cell_from_json_text(cell_to_json_text(first)).value;
  const Cell second_read = *cell_from_json_text(cell_to_json_text(second)).value;
  const std::string texts[2] = {cell_to_json_text(first), cell_to_json_text(second)};
  const fs::path file = dir_ / "cell.json";
  std::string error;
  ASSERT_TRUE(write_file_atomically(file, texts[0], &error)) << error;
  std::mt19937 rng(8);
  std::uniform_int_distribution<int> delay_us(0, 20'000);
  for (int trial = 0; trial < 12; ++trial) {
    const bool whole_save = trial % 2 == 0;
    const pid_t child = ::fork();
    ASSERT_GE(child, 0) << "fork failed";
    if (child == 0) {
      // Alternate between the two cells until killed.
      for (int k = 1;; ++k) {
        const bool ok = whole_save ? save_cell(k % 2 == 1 ? second : first, file)
                                   : write_file_atomically(file, texts[k % 2]);
        if (!ok) ::_exit(3);
      }
    }
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
    ::kill(child, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
        << "the writer stopped by itself (status " << status << ")";
    const auto loaded = load_cell(file);
    ASSERT_TRUE(loaded.ok()) << "trial " << trial << ": " << loaded.problems.front().to_string();
    EXPECT_TRUE(*loaded.value == first_read || *loaded.value == second_read)
        << "trial " << trial << ": name " << loaded.value->name;
    EXPECT_LE(leftovers(file).size(), 1U);
    remove_leftovers(file);
  }
}

}  // namespace
}  // namespace cablecell::model
