// SPDX-License-Identifier: GPL-3.0-or-later
// The command line never deletes or replaces what it did not write, never writes through a
// special file, refuses a bad output folder before the analysis runs, and never blocks or
// recurses without bound on its input.
#include "cablecell/model/examples.hpp"
#include "run_process.hpp"
#include "test_folder.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

using cablecell::testing::read_text_file;
using cablecell::testing::run_cablecell;

namespace fs = std::filesystem;
using nlohmann::json;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class OutputSafety : public ::testing::Test {
 protected:
  fs::path cell_file(const std::string& name = "cell.json") {
    const fs::path file = dir_ / name;
    std::ofstream(file) << cablecell::model::example_json("paper-2014");
    return file;
  }
  // A cell whose trajectory no configuration can follow: its analysis ends infeasible (exit 1).
  fs::path infeasible_cell() {
    json cell = json::parse(cablecell::model::example_json("paper-2014"));
    cell["trajectories"][0]["max_acceleration"] = json::array({10.0, 10.0, 10.0, 40.0, 40.0, 40.0});
    const fs::path file = dir_ / "fast.json";
    std::ofstream(file) << cell.dump(2);
    return file;
  }
  static std::map<std::string, std::string> folder_contents(const fs::path& folder) {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::directory_iterator(folder)) {
      files[e.path().filename().string()] = e.is_regular_file() ? read_text_file(e.path()) : "<folder>";
    }
    return files;
  }
  cablecell::testing::TestFolder folder_{"cablecell-safety"};
  const fs::path& dir_ = folder_.path();
};

// ------------------------------------------------------------------------------- export

TEST_F(OutputSafety, ExportIntoAProjectFolderThatHoldsTheInputIsRefusedUntouched) {
  const fs::path project = dir_ / "proj";
  auto r = run_cablecell({"export", cell_file().string(), "--mode", "offline", "--out", project.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  fs::copy_file(dir_ / "cell.json", project / "cell.json");
  std::ofstream(project / "README.md") << "n\n";
  const auto before = folder_contents(project);
  r = run_cablecell(
      {"export", (project / "cell.json").string(), "--mode", "offline", "--out", project.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "which is not part of a Cablecell controller package")) << r.err;
  EXPECT_EQ(folder_contents(project), before);
}

TEST_F(OutputSafety, ExportOverACopiedConfigBesideASubfolderKeepsTheSubfolder) {
  const fs::path package = dir_ / "pkg";
  ASSERT_EQ(run_cablecell({"export", cell_file().string(), "--mode", "offline", "--out", package.string()})
                .exit_code,
            0);
  const fs::path project = dir_ / "controller-src";
  fs::create_directories(project / "src");
  fs::copy_file(package / "config.json", project / "config.json");
  std::ofstream(project / "src" / "main.cpp") << "int main() {}\n";
  const auto r =
      run_cablecell({"export", cell_file().string(), "--mode", "offline", "--out", project.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "it holds 'src'")) << r.err;
  EXPECT_EQ(read_text_file(project / "src" / "main.cpp"), "int main() {}\n");
}

TEST_F(OutputSafety, ExportRefusesABadFolderBeforeTheAnalysis) {
  // The analysis of this cell ends infeasible (exit 1): exit 2 shows the folder was judged first.
  const fs::path folder = dir_ / "documents";
  fs::create_directory(folder);
  std::ofstream(folder / "budget.ods") << "precious";
  auto r = run_cablecell({"export", infeasible_cell().string(), "--out", folder.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--out:")) << r.err;
  EXPECT_FALSE(contains(r.err, "refused: the analysis")) << r.err;
  // The cell file itself as the folder.
  r = run_cablecell({"export", infeasible_cell().string(), "--out", (dir_ / "fast.json").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "it is a file, not a folder")) << r.err;
  r = run_cablecell({"export", infeasible_cell().string(), "--out", "/"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(contains(r.err, "refused: the analysis")) << r.err;
}

TEST_F(OutputSafety, ExportThroughALinkedFolderUpdatesTheTargetAndKeepsTheLink) {
  const fs::path real = dir_ / "real";
  ASSERT_EQ(
      run_cablecell({"export", cell_file().string(), "--mode", "rmin", "--out", real.string()}).exit_code, 0);
  fs::create_directory_symlink("real", dir_ / "link");
  const auto r =
      run_cablecell({"export", cell_file().string(), "--mode", "offline", "--out", (dir_ / "link").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "link"));
  EXPECT_EQ(json::parse(read_text_file(real / "config.json"))["mode"], "offline");
}

TEST_F(OutputSafety, AReadOnlyPackageIsNotReplaced) {
  const fs::path package = dir_ / "pkg";
  ASSERT_EQ(
      run_cablecell({"export", cell_file().string(), "--mode", "rmin", "--out", package.string()}).exit_code,
      0);
  fs::permissions(package, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                               fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  const auto before = read_text_file(package / "config.json");
  const auto r =
      run_cablecell({"export", cell_file().string(), "--mode", "offline", "--out", package.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "the folder is read-only (permissions 0555)")) << r.err;
  EXPECT_EQ(read_text_file(package / "config.json"), before);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"cell.json", "pkg"}));  // no hidden copy left
}

// ------------------------------------------------------------------------------- report

TEST_F(OutputSafety, ReportRefusesAFolderWithOtherFilesBeforeTheAnalysis) {
  const fs::path folder = dir_ / "documents";
  fs::create_directory(folder);
  std::ofstream(folder / "thesis.tex") << "precious";
  const auto r = run_cablecell({"report", infeasible_cell().string(), "--out", folder.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "it holds 'thesis.tex', which is not part of a Cablecell report")) << r.err;
  EXPECT_EQ(folder_contents(folder), (std::map<std::string, std::string>{{"thesis.tex", "precious"}}));
}

TEST_F(OutputSafety, AReportThatFailsPartWayLeavesThePreviousRunWhole) {
  const fs::path folder = dir_ / "report";
  ASSERT_EQ(run_cablecell({"report", cell_file().string(), "--out", folder.string()}).exit_code, 0);
  const auto before = folder_contents(folder);
  ASSERT_TRUE(before.count("report.json") == 1 && before.count("samples.csv") == 1);
  // A file-size limit between the first and the second file's size makes the second run fail part-way, as a
  // full disk would (even as root); the limit and the ignored SIGXFSZ pass to the child.
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 200'000;  // energy.svg fits, parameters.svg does not
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const auto r =
      run_cablecell({"report", cell_file().string(), "--energy", "motoring", "--out", folder.string()});
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "File too large")) << r.err;
  EXPECT_EQ(folder_contents(folder), before);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"cell.json", "report"}));
}

TEST_F(OutputSafety, AReportFolderIsReplacedAsAWhole) {
  const fs::path folder = dir_ / "report";
  ASSERT_EQ(run_cablecell({"report", cell_file().string(), "--out", folder.string()}).exit_code, 0);
  const auto first = json::parse(read_text_file(folder / "report.json"));
  EXPECT_EQ(first["format"], "cablecell-report");
  EXPECT_EQ(first["energy_mode"], "absolute");
  ASSERT_EQ(run_cablecell({"report", cell_file().string(), "--energy", "motoring", "--out", folder.string()})
                .exit_code,
            0);
  EXPECT_EQ(json::parse(read_text_file(folder / "report.json"))["energy_mode"], "motoring");
}

// ------------------------------------------------------------------------------- one file

TEST_F(OutputSafety, ExampleOntoAFifoIsRefusedAndTheFifoStays) {
  const fs::path fifo = dir_ / "cell.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto r = run_cablecell({"example", "paper-2014", "-o", fifo.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "it is a FIFO, not a regular file")) << r.err;
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST_F(OutputSafety, ExampleOntoAReadOnlyFileIsRefused) {
  const fs::path file = dir_ / "cell.json";
  std::ofstream(file) << "mine";
  fs::permissions(file, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  const auto r = run_cablecell({"example", "paper-2014", "-o", file.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "the file is read-only (permissions 0444)")) << r.err;
  EXPECT_EQ(read_text_file(file), "mine");
}

TEST_F(OutputSafety, ExampleOntoALinkThatPointsNowhereCreatesNothing) {
  fs::create_symlink("elsewhere/cell.json", dir_ / "cell.json");
  const auto r = run_cablecell({"example", "paper-2014", "-o", (dir_ / "cell.json").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "which does not exist")) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "cell.json"));
  EXPECT_FALSE(fs::exists(dir_ / "elsewhere"));
}

// ------------------------------------------------------------------------------- input

TEST_F(OutputSafety, ACellFileThatIsAFifoOrADeviceIsRefusedWithoutBlocking) {
  const fs::path fifo = dir_ / "cell.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto r = run_cablecell({"validate", fifo.string()});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(contains(r.out + r.err, "it is a FIFO, not a regular file")) << r.out << r.err;
  for (const char* device : {"/dev/zero", "/dev/urandom"}) {
    r = run_cablecell({"info", device});
    EXPECT_EQ(r.exit_code, 2) << device;
    EXPECT_TRUE(contains(r.out + r.err, "it is a character device, not a regular file")) << r.out << r.err;
  }
}

TEST_F(OutputSafety, ADeeplyNestedCellFileIsRefusedWithTheDepth) {
  const fs::path file = dir_ / "deep.json";
  std::ofstream(file) << std::string(60000, '[') << std::string(60000, ']');
  for (const char* command : {"validate", "info", "bounds"}) {
    const auto r = run_cablecell({command, file.string()});
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_TRUE(contains(r.out + r.err, "nested deeper than 64 levels")) << command << ": " << r.out << r.err;
  }
}

}  // namespace
