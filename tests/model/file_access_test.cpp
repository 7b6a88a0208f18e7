// SPDX-License-Identifier: GPL-3.0-or-later
// Inputs are read only from regular files of bounded size; outputs replace only regular files the
// user may write and folders that hold nothing but what the same writer put there.
#include "cablecell/model/file_access.hpp"
#include "cablecell/model/cell_io.hpp"
#include "cablecell/model/mesh.hpp"
#include "test_folder.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

namespace cablecell::model {
namespace {

namespace fs = std::filesystem;
using cablecell::testing::read_text_file;

const OutputFolderKind kPackage{
    "controller package", {"config.json", "setpoints.csv"}, "config.json", "pkg-format"};

class FileAccess : public ::testing::Test {
 protected:
  // A folder as the package writer leaves it.
  fs::path package(const std::string& name) {
    const fs::path p = dir_ / name;
    fs::create_directory(p);
    std::ofstream(p / "config.json") << R"({"format": "pkg-format"})";
    std::ofstream(p / "setpoints.csv") << "t\n0\n";
    return p;
  }
  testing::TestFolder folder_{"cablecell-access"};
  const fs::path& dir_ = folder_.path();
};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// ------------------------------------------------------------------------------- reading

TEST_F(FileAccess, ReadingAFifoIsRefusedWithoutBlocking) {
  const fs::path fifo = dir_ / "cell.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string bytes, error;
  EXPECT_FALSE(read_regular_file(fifo, kMaxCellFileBytes, bytes, &error));
  EXPECT_EQ(error, "it is a FIFO, not a regular file");
  const auto loaded = load_cell(fifo);
  ASSERT_EQ(loaded.problems.size(), 1U);
  EXPECT_EQ(loaded.problems[0].message, "cannot read the cell file: it is a FIFO, not a regular file");
}

TEST_F(FileAccess, ReadingADeviceIsRefused) {
  std::string bytes, error;
  EXPECT_FALSE(read_regular_file("/dev/zero", kMaxCellFileBytes, bytes, &error));
  EXPECT_EQ(error, "it is a character device, not a regular file");
  EXPECT_TRUE(bytes.empty());
  const auto loaded = load_cell("/dev/urandom");
  ASSERT_EQ(loaded.problems.size(), 1U);
  EXPECT_EQ(loaded.problems[0].value, "/dev/urandom");
  EXPECT_TRUE(contains(loaded.problems[0].message, "a character device")) << loaded.problems[0].message;
}

TEST_F(FileAccess, ReadingAFolderIsRefused) {
  std::string bytes, error;
  EXPECT_FALSE(read_regular_file(dir_, kMaxCellFileBytes, bytes, &error));
  EXPECT_EQ(error, "it is a directory, not a regular file");
}

TEST_F(FileAccess, AFileLargerThanTheLimitIsRefusedBeforeItIsRead) {
  const fs::path big = dir_ / "big.json";
  std::ofstream(big) << "{}";
  fs::resize_file(big, (std::uintmax_t{1} << 20) + 1);  // sparse: costs no disk
  std::string bytes, error;
  EXPECT_FALSE(read_regular_file(big, std::uintmax_t{1} << 20, bytes, &error));
  EXPECT_EQ(error, "it is larger than 1 MiB, the most Cablecell reads (docs/errors.md)");
  EXPECT_TRUE(bytes.empty());
  EXPECT_TRUE(read_regular_file(big, std::uintmax_t{2} << 20, bytes, &error)) << error;
  EXPECT_EQ(bytes.size(), (std::size_t{1} << 20) + 1);
  EXPECT_EQ(bytes.substr(0, 2), "{}");
}

TEST_F(FileAccess, AMeshThatIsAFifoIsRefusedWithoutBlocking) {
  const fs::path fifo = dir_ / "hangar.stl";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto mesh = read_mesh(fifo);
  ASSERT_EQ(mesh.problems.size(), 1U);
  EXPECT_TRUE(contains(mesh.problems[0].message, "it is a FIFO, not a regular file"))
      << mesh.problems[0].message;
}

// ------------------------------------------------------------------------------- JSON depth

TEST_F(FileAccess, DeeplyNestedJsonIsRefusedWithTheDepth) {
  // 60 000 levels: enough to overflow the stack of any step that recurses once per level.
  const std::string text = std::string(60000, '[') + std::string(60000, ']');
  EXPECT_EQ(json_nesting_depth(text), 60000U);
  const auto loaded = cell_from_json_text(text);
  EXPECT_FALSE(loaded.ok());
  ASSERT_EQ(loaded.problems.size(), 1U);
  EXPECT_TRUE(contains(loaded.problems[0].message, "nested deeper than 64 levels"))
      << loaded.problems[0].message;
  EXPECT_EQ(json_nesting_depth(R"({"a": "[[[[", "b": [{"c": "\"]]"}]})"), 3U);
}

// ------------------------------------------------------------------------------- one file

TEST_F(FileAccess, WritingOverAFifoIsRefusedAndTheFifoStays) {
  const fs::path fifo = dir_ / "cell.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string error;
  EXPECT_FALSE(write_file_atomically(fifo, "{}", &error));
  EXPECT_TRUE(contains(error, "it is a FIFO, not a regular file")) << error;
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST_F(FileAccess, WritingOverASocketIsRefused) {
  const fs::path path = dir_ / "s.json";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  ASSERT_LT(path.string().size(), sizeof address.sun_path);
  path.string().copy(address.sun_path, sizeof address.sun_path - 1);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  std::string error;
  EXPECT_FALSE(write_file_atomically(path, "{}", &error));
  EXPECT_TRUE(contains(error, "it is a socket, not a regular file")) << error;
  EXPECT_TRUE(fs::is_socket(path));
  ::close(fd);
}

TEST_F(FileAccess, WritingOverADeviceNodeIsRefusedAndTheNodeStays) {
  // A node with /dev/full's numbers inside the test folder: as root the old writer replaced it.
  if (::geteuid() != 0) GTEST_SKIP() << "creating a device node needs root";
  const fs::path node = dir_ / "full";
  ASSERT_EQ(::mknod(node.c_str(), S_IFCHR | 0666, ::makedev(1, 7)), 0);
  std::string error;
  EXPECT_FALSE(write_file_atomically(node, "{}", &error));
  EXPECT_TRUE(contains(error, "it is a character device, not a regular file")) << error;
  EXPECT_TRUE(fs::is_character_file(node));
}

TEST_F(FileAccess, ALinkLoopIsRefusedInWords) {
  fs::create_symlink("b.json", dir_ / "a.json");
  fs::create_symlink("a.json", dir_ / "b.json");
  std::string error;
  EXPECT_FALSE(write_file_atomically(dir_ / "a.json", "{}", &error));
  EXPECT_TRUE(contains(error, "it is a symbolic link to 'b.json', which leads into a loop of symbolic links"))
      << error;
  EXPECT_TRUE(fs::is_symlink(dir_ / "a.json"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "b.json"));
}

TEST_F(FileAccess, ALinkThatPointsNowhereIsRefusedAndNothingIsCreated) {
  const fs::path link = dir_ / "cell.json";
  fs::create_symlink("gone/cell.json", link);
  std::string error;
  EXPECT_FALSE(write_file_atomically(link, "{}", &error));
  EXPECT_TRUE(contains(error, "it is a symbolic link to 'gone/cell.json', which does not exist")) << error;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_FALSE(fs::exists(dir_ / "gone"));
}

TEST_F(FileAccess, AReadOnlyFileIsNotReplacedEvenByRoot) {
  const fs::path file = dir_ / "cell.json";
  std::ofstream(file) << "old";
  fs::permissions(file, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  std::string error;
  EXPECT_FALSE(write_file_atomically(file, "new", &error));
  EXPECT_TRUE(contains(error, "the file is read-only (permissions 0444)")) << error;
  EXPECT_EQ(read_text_file(file), "old");
}

TEST_F(FileAccess, AFileInAReadOnlyFolderIsNotReplacedEvenByRoot) {
  const fs::path file = dir_ / "cell.json";
  std::ofstream(file) << "old";
  fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
  std::string error;
  EXPECT_FALSE(write_file_atomically(file, "new", &error));
  EXPECT_TRUE(contains(error, "is read-only (permissions 0500)")) << error;
  fs::permissions(dir_, fs::perms::owner_all);
  EXPECT_EQ(read_text_file(file), "old");
}

TEST_F(FileAccess, AnotherUsersFileIsNotReplaced) {
  if (::geteuid() != 0) GTEST_SKIP() << "giving a file to another user needs root";
  const fs::path file = dir_ / "cell.json";
  std::ofstream(file) << "theirs";
  fs::permissions(
      file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
  ASSERT_EQ(::chown(file.c_str(), 65534, 65534), 0);
  std::string error;
  EXPECT_FALSE(write_file_atomically(file, "mine", &error));
  // Writable by its owner, so not "read-only": whose it is.
  EXPECT_TRUE(contains(error, "the file is not writable by this user: it belongs to ")) << error;
  EXPECT_TRUE(contains(error, "(permissions 0644)")) << error;
  EXPECT_FALSE(contains(error, "read-only")) << error;
  EXPECT_EQ(read_text_file(file), "theirs");
}

// ------------------------------------------------------------------------------- a folder

TEST_F(FileAccess, APreviousPackageIsReplacedWhole) {
  const fs::path p = package("pkg");
  std::string error;
  ASSERT_TRUE(
      write_folder_atomically(p, {{"config.json", R"({"format": "pkg-format", "n": 2})"}}, kPackage, &error))
      << error;
  EXPECT_EQ(read_text_file(p / "config.json"), R"({"format": "pkg-format", "n": 2})");
  EXPECT_FALSE(fs::exists(p / "setpoints.csv"));  // the old run's file went with its folder
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"pkg"});  // no staging or set-aside folder is left
}

TEST_F(FileAccess, APackageFolderWithAnotherFileIsRefusedUntouched) {
  const fs::path p = package("pkg");
  std::ofstream(p / "cell.json") << "the input";
  std::ofstream(p / "README.md") << "notes";
  std::string error;
  EXPECT_FALSE(write_folder_atomically(p, {{"config.json", "{}"}}, kPackage, &error));
  EXPECT_TRUE(contains(error, "which is not part of a Cablecell controller package")) << error;
  EXPECT_EQ(read_text_file(p / "cell.json"), "the input");
  EXPECT_EQ(read_text_file(p / "README.md"), "notes");
  EXPECT_EQ(read_text_file(p / "config.json"), R"({"format": "pkg-format"})");
}

TEST_F(FileAccess, AFileOfTheWritersNamesThatTheWriterDidNotWriteIsNeverDeleted) {
  const fs::path p = dir_ / "pkg";
  std::string error;
  // Written without setpoints.csv; the folder lists what was written.
  ASSERT_TRUE(write_folder_atomically(p, {{"config.json", R"({"format": "pkg-format"})"}}, kPackage, &error))
      << error;
  EXPECT_TRUE(fs::is_regular_file(p / ".cablecell-files"));
  // A user's own setpoints.csv put there afterwards: not the writer's, so the folder is refused.
  std::ofstream(p / "setpoints.csv") << "the user's own table";
  EXPECT_FALSE(
      write_folder_atomically(p, {{"config.json", R"({"format": "pkg-format", "n": 2})"}}, kPackage, &error));
  EXPECT_TRUE(
      contains(error, "it holds 'setpoints.csv', which is not part of a Cablecell controller package"))
      << error;
  EXPECT_EQ(read_text_file(p / "setpoints.csv"), "the user's own table");
  EXPECT_EQ(read_text_file(p / "config.json"), R"({"format": "pkg-format"})");
  // Without it, the package is replaced whole, list and all.
  fs::remove(p / "setpoints.csv");
  ASSERT_TRUE(write_folder_atomically(
      p, {{"config.json", "{\"format\": \"pkg-format\"}"}, {"setpoints.csv", "t\n"}}, kPackage, &error))
      << error;
  EXPECT_EQ(read_text_file(p / "setpoints.csv"), "t\n");
  EXPECT_NE(read_text_file(p / ".cablecell-files").find(R"("files":["config.json","setpoints.csv"])"),
            std::string::npos);
}

TEST_F(FileAccess, APackageFolderWithASubfolderIsRefusedUntouched) {
  const fs::path p = dir_ / "project";
  fs::create_directories(p / "src");
  std::ofstream(p / "config.json") << R"({"format": "pkg-format"})";
  std::ofstream(p / "src" / "main.cpp") << "int main() {}";
  std::string error;
  EXPECT_FALSE(replaceable_folder(p, kPackage, &error).has_value());
  EXPECT_TRUE(contains(error, "it holds 'src'")) << error;
  EXPECT_FALSE(write_folder_atomically(p, {{"config.json", "{}"}}, kPackage, &error));
  EXPECT_EQ(read_text_file(p / "src" / "main.cpp"), "int main() {}");
}

TEST_F(FileAccess, AFolderOfOurFileNamesWithoutTheMarkerIsRefused) {
  const fs::path p = dir_ / "data";
  fs::create_directory(p);
  std::ofstream(p / "setpoints.csv") << "someone else's";
  std::string error;
  EXPECT_FALSE(replaceable_folder(p, kPackage, &error).has_value());
  EXPECT_TRUE(contains(error, "holds no config.json with \"format\": \"pkg-format\"")) << error;
  std::ofstream(p / "config.json") << R"({"format": "other"})";
  EXPECT_FALSE(replaceable_folder(p, kPackage, &error).has_value());
  EXPECT_EQ(read_text_file(p / "setpoints.csv"), "someone else's");
}

TEST_F(FileAccess, ALinkedFolderIsWrittenThroughAndTheLinkStays) {
  const fs::path real = package("real");
  const fs::path link = dir_ / "link";
  fs::create_directory_symlink("real", link);
  std::string error;
  ASSERT_TRUE(write_folder_atomically(link, {{"config.json", R"({"format": "pkg-format", "n": 3})"}},
                                      kPackage, &error))
      << error;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read_text_file(real / "config.json"), R"({"format": "pkg-format", "n": 3})");
}

TEST_F(FileAccess, AFolderLinkThatPointsNowhereIsRefused) {
  fs::create_directory_symlink("missing", dir_ / "out");
  std::string error;
  EXPECT_FALSE(write_folder_atomically(dir_ / "out", {{"config.json", "{}"}}, kPackage, &error));
  EXPECT_TRUE(contains(error, "which does not exist")) << error;
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
}

TEST_F(FileAccess, AReadOnlyPackageFolderIsRefusedAndNothingIsSetAside) {
  const fs::path p = package("pkg");
  fs::permissions(p, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                         fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  std::string error;
  EXPECT_FALSE(write_folder_atomically(p, {{"config.json", "{}"}}, kPackage, &error));
  EXPECT_TRUE(contains(error, "the folder is read-only (permissions 0555)")) << error;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"pkg"});
}

TEST_F(FileAccess, AFileOrAFifoIsNotAFolder) {
  std::ofstream(dir_ / "cell.json") << "{}";
  ASSERT_EQ(::mkfifo((dir_ / "pipe").c_str(), 0600), 0);
  std::string error;
  EXPECT_FALSE(replaceable_folder(dir_ / "cell.json", kPackage, &error).has_value());
  EXPECT_TRUE(contains(error, "it is a file, not a folder")) << error;
  EXPECT_FALSE(replaceable_folder(dir_ / "pipe", kPackage, &error).has_value());
  EXPECT_TRUE(contains(error, "it is a FIFO, not a folder")) << error;
  EXPECT_FALSE(replaceable_folder("/", kPackage, &error).has_value());
  EXPECT_EQ(read_text_file(dir_ / "cell.json"), "{}");
}

TEST_F(FileAccess, ANameTheWriterDoesNotOwnIsRefused) {
  std::string error;
  EXPECT_FALSE(write_folder_atomically(dir_ / "new", {{"../escape.txt", "x"}}, kPackage, &error));
  EXPECT_TRUE(contains(error, "'../escape.txt' is not a file of a controller package")) << error;
  EXPECT_FALSE(fs::exists(dir_ / "new"));
  EXPECT_FALSE(fs::exists(dir_ / "escape.txt"));
}

}  // namespace
}  // namespace cablecell::model
