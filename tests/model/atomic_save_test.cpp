// SPDX-License-Identifier: GPL-3.0-or-later
// Saving is atomic: a failed write leaves the old file intact and says why.
#include "cablecell/model/cell_io.hpp"
#include "paper_cell.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

namespace cablecell::model {
namespace {

namespace fs = std::filesystem;
using cablecell::testing::read_text_file;

class AtomicSave : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cablecell-save-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(dir_);
  }
  // Only the target file remains: no temporary is left behind.
  void expect_only_file(const fs::path& file) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{file.filename().string()});
  }
  fs::path dir_;
};

TEST_F(AtomicSave, WritesTheCellText) {
  const auto file = dir_ / "cell.json";
  std::string error;
  ASSERT_TRUE(save_cell(testing::paper_cell(), file, &error)) << error;
  EXPECT_EQ(read_text_file(file), cell_to_json_text(testing::paper_cell()));
  expect_only_file(file);
}

TEST_F(AtomicSave, ReplacesAnExistingFileAndKeepsItsPermissions) {
  const auto file = dir_ / "cell.json";
  std::ofstream(file) << "old";
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  std::string error;
  ASSERT_TRUE(write_file_atomically(file, "new contents", &error)) << error;
  EXPECT_EQ(read_text_file(file), "new contents");
  EXPECT_EQ(fs::status(file).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  expect_only_file(file);
}

TEST_F(AtomicSave, NonexistentDirectoryFailsWithTheReason) {
  std::string error;
  EXPECT_FALSE(save_cell(testing::paper_cell(), dir_ / "no-such-folder" / "cell.json", &error));
  EXPECT_NE(error.find("the folder '" + (dir_ / "no-such-folder").string() + "' does not exist"),
            std::string::npos)
      << error;
}

TEST_F(AtomicSave, TargetThatIsADirectoryFailsAndStaysIntact) {
  const auto target = dir_ / "cell.json";
  fs::create_directory(target);
  std::ofstream(target / "inside.txt") << "keep";
  std::string error;
  EXPECT_FALSE(save_cell(testing::paper_cell(), target, &error));
  EXPECT_NE(error.find("is a directory"), std::string::npos) << error;
  EXPECT_EQ(read_text_file(target / "inside.txt"), "keep");
  expect_only_file(target);
}

TEST_F(AtomicSave, FailedWriteLeavesTheOldFileIntact) {
  // A file-size limit makes write() fail part-way (EFBIG), as a full disk would, even as root.
  const auto file = dir_ / "cell.json";
  const std::string old_text = "{\"old\": true}\n";
  std::ofstream(file) << old_text;
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 1000;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string error;
  const bool saved_ok = save_cell(testing::paper_cell(), file, &error);
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_FALSE(saved_ok);
  EXPECT_NE(error.find("write failed: File too large"), std::string::npos) << error;
  EXPECT_EQ(read_text_file(file), old_text);
  expect_only_file(file);
}

TEST_F(AtomicSave, ReadOnlyDirectoryLeavesTheOldFileIntact) {
  // Refused from the permission bits, so as root too.
  const auto file = dir_ / "cell.json";
  std::ofstream(file) << "old";
  fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
  std::string error;
  EXPECT_FALSE(save_cell(testing::paper_cell(), file, &error));
  EXPECT_NE(error.find("is read-only (permissions 0500)"), std::string::npos) << error;
  EXPECT_EQ(read_text_file(file), "old");
}

TEST_F(AtomicSave, SymbolicLinkKeepsPointingAtTheNewContents) {
  const auto real = dir_ / "real.json";
  const auto link = dir_ / "link.json";
  std::ofstream(real) << "old";
  fs::create_symlink(real.filename(), link);
  std::string error;
  ASSERT_TRUE(write_file_atomically(link, "new", &error)) << error;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read_text_file(real), "new");
}

TEST_F(AtomicSave, EmptyFileNameIsRefused) {
  std::string error;
  EXPECT_FALSE(write_file_atomically("", "x", &error));
  EXPECT_EQ(error, "no file name given");
}

}  // namespace
}  // namespace cablecell::model
