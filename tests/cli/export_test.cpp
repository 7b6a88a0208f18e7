// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end test of `cablecell export`: the package of the paper cell, the options refused
// with their names, an infeasible case refused with exit code 1, and a user folder left alone.
#include "cablecell/model/examples.hpp"
#include "run_process.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

using cablecell::testing::read_text_file;
using cablecell::testing::run_cablecell;

namespace fs = std::filesystem;
using nlohmann::json;

std::size_t line_count(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  std::string line;
  while (std::getline(in, line)) ++n;
  return n;
}

class Export : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("cablecell-export-cli-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Export, PaperCellPackageWithRos2) {
  const fs::path out = dir_ / "controller";
  const auto r = run_cablecell(
      {"export", "--example", "paper-2014", "--mode", "online", "--ros2", "--json", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  // Every JSON document names its kind and version first (docs/cli.md, "JSON output").
  EXPECT_EQ(r.out.rfind("{\n  \"format\": \"cablecell-export\",\n  \"version\": 1,\n", 0), 0U) << r.out;
  EXPECT_EQ(read_text_file(out / "config.json")
                .rfind("{\n  \"format\": \"cablecell-controller-config\",\n  \"version\": 1,\n", 0),
            0U);
  EXPECT_EQ(
      read_text_file(out / ".cablecell-files").rfind("{\"format\":\"cablecell-files\",\"version\":1,", 0),
      0U);
  const json j = json::parse(r.out);
  EXPECT_EQ(j["status"], "exported");
  EXPECT_EQ(j["mode"], "online");
  EXPECT_EQ(j["trajectory"], "paper-trajectory");
  const auto rows = j["rows"].get<std::size_t>();
  EXPECT_EQ(rows, 4181U);  // 41.80 s at 10 ms, both ends included
  EXPECT_EQ(j["files"], json({"config.json", "setpoints.csv", "trajectory.yaml"}));
  EXPECT_EQ(line_count(out / "setpoints.csv"), rows + 1);
  std::ifstream config_file(out / "config.json");
  const json config = json::parse(config_file);
  EXPECT_EQ(config["format"], "cablecell-controller-config");
  EXPECT_EQ(config["trajectory"]["samples"].get<std::size_t>(), rows);
  EXPECT_EQ(config["cables"].size(), 8U);
  EXPECT_DOUBLE_EQ(config["energy"]["total"].get<double>(), j["energy_J"].get<double>());
  // The paper's energies are ~4e5 J; ours is in that decade (docs/paper-reproduction.md).
  EXPECT_GT(j["energy_J"].get<double>(), 1e5);
  EXPECT_LT(j["energy_J"].get<double>(), 1e6);
  EXPECT_GT(fs::file_size(out / "trajectory.yaml"), 100'000U);
}

TEST_F(Export, BadOptionsNameTheOption) {
  auto r = run_cablecell(
      {"export", "--example", "paper-2014", "--mode", "fastest", "--out", (dir_ / "p").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--mode: 'fastest' is not online, offline or rmin"), std::string::npos) << r.err;
  r = run_cablecell({"export", "--example", "paper-2014"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--out DIR is required"), std::string::npos) << r.err;
  r = run_cablecell(
      {"export", "--example", "paper-2014", "--trajectory", "nowhere", "--out", (dir_ / "p").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no trajectory 'nowhere'"), std::string::npos) << r.err;
  // An empty id (an unset shell variable) is refused, not taken for the default.
  for (const char* command : {"export", "report"}) {
    r = run_cablecell(
        {command, "--example", "paper-2014", "--trajectory", "", "--out", (dir_ / "p").string()});
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_NE(r.err.find("--trajectory: an empty id; give one of: paper-trajectory, or leave the option out"),
              std::string::npos)
        << r.err;
  }
  r = run_cablecell(
      {"export", "--example", "paper-2014", "--energy", "free", "--out", (dir_ / "p").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--energy: 'free'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "p"));
}

TEST_F(Export, InfeasibleCaseIsRefusedAndNothingIsWritten) {
  json cell = json::parse(cablecell::model::example_json("paper-2014"));
  // 10 m/s² on a 2-tonne platform: the first fast samples have no feasible tensions.
  cell["trajectories"][0]["max_acceleration"] = json::array({10.0, 10.0, 10.0, 40.0, 40.0, 40.0});
  const fs::path file = dir_ / "fast.json";
  std::ofstream(file) << cell.dump(2);
  const fs::path out = dir_ / "controller";
  const auto r = run_cablecell({"export", file.string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err << r.out;
  EXPECT_NE(r.err.find("refused: the analysis is not complete (infeasible)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is infeasible"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Export, FolderWithOtherFilesIsLeftAlone) {
  const fs::path out = dir_ / "documents";
  fs::create_directories(out);
  std::ofstream(out / "budget.ods") << "precious";
  const auto r =
      run_cablecell({"export", "--example", "paper-2014", "--mode", "offline", "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
  EXPECT_NE(r.err.find("is not part of a Cablecell controller package"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out / "budget.ods"));
  EXPECT_FALSE(fs::exists(out / "config.json"));
}

}  // namespace
