// Data safety: a writer killed at any moment (SIGKILL: no handler, no clean-up) leaves the cell
// file as it was before that save, or as that save completed it: never empty, never half a file.
#include "cablecell/model/cell_io.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <random>
#include <string>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

namespace cablecell::model {
namespace {

namespace fs = std::filesystem;

// The paper cell with a trajectory of `via_points` points: 4000 give a file of about 270 kB, so
// that a save takes long enough to be interrupted in the middle of write().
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
  // Temporary files a killed writer left behind (it cannot clean up after SIGKILL); removes them.
  int remove_leftovers(const fs::path& keep) {
    int count = 0;
    for (const auto& e : fs::directory_iterator(dir_)) {
      if (e.path() == keep) continue;
      EXPECT_EQ(e.path().filename().string().rfind(".cell.json.tmp-", 0), 0U) << e.path();
      fs::remove(e.path());
      ++count;
    }
    return count;
  }
  fs::path dir_;
};

TEST_F(KilledWriter, PreviousFileIsAlwaysIntactAndParseable) {
  const Cell first = large_cell("first", 4000);
  const Cell second = large_cell("second", 4001);
  // What each cell reads back as (angles pass through degrees in the file).
  const Cell first_read = *cell_from_json_text(cell_to_json_text(first)).value;
  const Cell second_read = *cell_from_json_text(cell_to_json_text(second)).value;
  ASSERT_NE(first_read, second_read);
  const fs::path file = dir_ / "cell.json";
  std::string error;
  ASSERT_TRUE(save_cell(first, file, &error)) << error;
  ASSERT_GT(fs::file_size(file), 250'000U);

  // Even trials run save_cell (serialise, then write); odd trials write the serialised text
  // with write_file_atomically, the second half of save_cell, so that most of their kills land
  // between the temporary file's creation and the rename. Kill times run from "before the
  // first write" to "three writes in", measured on this build (sanitizers and a loaded machine
  // make a save 10-100 times slower).
  const std::string texts[2] = {cell_to_json_text(first), cell_to_json_text(second)};
  auto time_of = [](auto&& call) {
    const auto t0 = std::chrono::steady_clock::now();
    call();
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0)
        .count();
  };
  const long save_us = time_of([&] { ASSERT_TRUE(save_cell(second, file, &error)) << error; });
  const long write_us = time_of([&] { ASSERT_TRUE(write_file_atomically(file, texts[1], &error)) << error; });
  ASSERT_TRUE(save_cell(first, file, &error)) << error;
  std::mt19937 rng(8);
  constexpr int kTrials = 30;
  int mid_write_kills = 0;
  int replaced = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const bool whole_save = trial % 2 == 0;
    // The child says when its first write is done, so that the delay includes neither the fork
    // nor the child's first touches of the parent's pages (copy-on-write faults; under
    // AddressSanitizer they took longer than a whole write, and no kill landed mid-write).
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0) << "fork failed";
    if (child == 0) {
      ::close(ready[0]);
      // The writer: alternate between the two cells until killed.
      for (int k = 1;; ++k) {
        const bool ok = whole_save ? save_cell(k % 2 == 1 ? second : first, file)
                                   : write_file_atomically(file, texts[k % 2]);
        if (!ok) ::_exit(3);
        if (k == 1 && ::write(ready[1], "w", 1) != 1) ::_exit(4);
      }
    }
    ::close(ready[1]);
    char byte = 0;
    ASSERT_EQ(::read(ready[0], &byte, 1), 1);
    ::close(ready[0]);
    std::uniform_int_distribution<long> delay_us(0, 3 * (whole_save ? save_us : write_us));
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
    ::kill(child, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
        << "the writer stopped by itself (status " << status << ")";

    const auto loaded = load_cell(file);
    ASSERT_TRUE(loaded.ok()) << "trial " << trial << ": " << loaded.problems.front().to_string();
    // Exactly one of the two complete cells, never a mixture.
    const bool is_first = *loaded.value == first_read;
    const bool is_second = *loaded.value == second_read;
    EXPECT_TRUE(is_first || is_second) << "trial " << trial << ": name " << loaded.value->name;
    if (is_first) ++replaced;  // the second write (back to the first cell) completed before the kill
    mid_write_kills += remove_leftovers(file);
    // Start every trial from the first cell (the child's first write replaces it).
    ASSERT_TRUE(write_file_atomically(file, texts[0], &error)) << error;
  }
  // The test only means something if kills did land in the middle of a save, and if some
  // saves did complete before the kill.
  EXPECT_GE(mid_write_kills, 5) << "kills that left a temporary file behind (save " << save_us
                                << " µs, write " << write_us << " µs)";
  EXPECT_GE(replaced, 1) << "trials where the writer completed a save after its first";
}

}  // namespace
}  // namespace cablecell::model
