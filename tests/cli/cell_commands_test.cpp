// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end tests of `cablecell validate`, `example` and `info`: the real binary, its exit
// codes, and its --json output parsed back.
#include "cablecell/model/cell_io.hpp"
#include "cablecell/model/examples.hpp"
#include "paper_cell.hpp"
#include "run_process.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

using cablecell::testing::run_cablecell;

namespace fs = std::filesystem;
using cablecell::testing::ProcessResult;
using cablecell::testing::read_text_file;
using nlohmann::json;

std::string bad(const std::string& name) { return std::string(CABLECELL_TEST_DATA_DIR) + "/bad/" + name; }

class CellCommands : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cablecell-cli-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    paper_ = (dir_ / "paper.json").string();
    std::ofstream(paper_) << cablecell::model::example_json("paper-2014");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string paper_;
};

TEST_F(CellCommands, ValidateAcceptsThePaperCell) {
  const auto r = run_cablecell({"validate", paper_});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(": valid (2 cranes, 4 bases, 4 parameters, 8 cables, 9216 performance cases)"),
            std::string::npos)
      << r.out;
}

TEST_F(CellCommands, ADashReadsTheCellFromStandardInput) {
  const std::string paper(cablecell::model::example_json("paper-2014"));
  auto r = run_cablecell({"validate", "-"}, paper);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "-: valid (2 cranes, 4 bases, 4 parameters, 8 cables, 9216 performance cases)\n");
  r = run_cablecell({"info", "-", "--json"}, paper);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["cables"].size(), 8U) << r.out;
  // A bad cell piped in is refused with its pointer, as a file is.
  json j = json::parse(paper);
  j["platform"]["mass"] = -1;
  r = run_cablecell({"validate", "-"}, j.dump());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("/platform/mass: -1"), std::string::npos) << r.out;
  // Nothing piped in: empty text, not a wait.
  r = run_cablecell({"validate", "-"});
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(CellCommands, DoubleDashEndsTheOptions) {
  const fs::path odd = dir_ / "-paper.json";
  fs::copy_file(paper_, odd);
  // Without "--" a name that starts with a dash is taken for an option.
  const auto refused = run_cablecell({"validate", "-paper.json"});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("unknown option '-paper.json'"), std::string::npos) << refused.err;
  const auto r = run_cablecell({"validate", "--", odd.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto after = run_cablecell({"validate", "--", "--json"});
  EXPECT_EQ(after.exit_code, 2);  // a file named --json, which does not exist
  EXPECT_NE(after.out.find("--json: 1 problem"), std::string::npos) << after.out << after.err;
}

TEST_F(CellCommands, ValidateListsEveryProblemOneALine) {
  json j = json::parse(cablecell::model::example_json("paper-2014"));
  j["platform"]["mass"] = -1;
  j["cables"][4]["anchor"] = "B42";
  j["cable_types"][0]["tension_min"] = 40000;
  const auto file = dir_ / "three.json";
  std::ofstream(file) << j.dump(2);
  const auto r = run_cablecell({"validate", file.string()});
  EXPECT_EQ(r.exit_code, 2);
  std::istringstream lines(r.out);
  std::string header, line;
  std::getline(lines, header);
  EXPECT_NE(header.find(": 3 problems"), std::string::npos) << r.out;
  std::vector<std::string> rest;
  while (std::getline(lines, line)) rest.push_back(line);
  ASSERT_EQ(rest.size(), 3U) << r.out;
  EXPECT_EQ(rest[0], "/platform/mass: -1 — must be > 0 (a mass in kg)");
  EXPECT_EQ(rest[1], "/cable_types/0/tension_min: 40000 — must be < tension_max (31000 N)");
  EXPECT_EQ(rest[2], "/cables/4/anchor: \"B42\" — must be the id of an anchor in /platform/anchors");
}

TEST_F(CellCommands, ValidatePlansEveryTrajectory) {
  // Each field is valid, but at 1e-9 m/s² the paper trajectory would take 2.8e10 s: `report` would
  // refuse it, so `validate` does too, with the trajectory's pointer.
  json j = json::parse(cablecell::model::example_json("paper-2014"));
  j["trajectories"][0]["max_acceleration"] = {1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9};
  const auto file = dir_ / "slow.json";
  std::ofstream(file) << j.dump(2);
  const auto r = run_cablecell({"validate", file.string(), "--json"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  const json out = json::parse(r.out);
  EXPECT_FALSE(out["valid"].get<bool>());
  ASSERT_EQ(out["problems"].size(), 1U) << r.out;
  EXPECT_EQ(out["problems"][0]["pointer"], "/trajectories/0/sample_time");
  EXPECT_EQ(out["problems"][0]["value"], "0.01");
  EXPECT_NE(out["problems"][0]["message"].get<std::string>().find("gives 2800000000181 samples"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(out.contains("summary"));
}

TEST_F(CellCommands, ValidateJsonReportsPointerValueAndMessage) {
  const auto r = run_cablecell({"validate", bad("negative-mass.json"), "--json"});
  EXPECT_EQ(r.exit_code, 2);
  const json j = json::parse(r.out);
  EXPECT_FALSE(j["valid"].get<bool>());
  ASSERT_EQ(j["problems"].size(), 1U);
  EXPECT_EQ(j["problems"][0]["pointer"], "/platform/mass");
  EXPECT_EQ(j["problems"][0]["value"], "-2000");
  EXPECT_EQ(j["problems"][0]["message"], "must be > 0 (a mass in kg)");
}

TEST_F(CellCommands, ValidateJsonOnAValidCell) {
  const auto r = run_cablecell({"validate", paper_, "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_TRUE(j["problems"].empty());
  EXPECT_EQ(j["summary"]["performance_cases"], 9216);
  EXPECT_EQ(j["summary"]["cables"], 8);
}

TEST_F(CellCommands, ValidateTruncatedFile) {
  const auto r = run_cablecell({"validate", bad("truncated.json"), "--json"});
  EXPECT_EQ(r.exit_code, 2);
  const json j = json::parse(r.out);
  ASSERT_EQ(j["problems"].size(), 1U);
  EXPECT_EQ(j["problems"][0]["pointer"], "");
  EXPECT_NE(j["problems"][0]["message"].get<std::string>().find("not valid JSON at byte 700"),
            std::string::npos);
}

TEST_F(CellCommands, ValidateMissingFile) {
  const auto r = run_cablecell({"validate", (dir_ / "nothing.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("cannot read the cell file: No such file or directory"), std::string::npos) << r.out;
}

TEST_F(CellCommands, ValidateWithoutAFileIsAUsageError) {
  const auto r = run_cablecell({"validate"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cablecell validate: expected CELL.json [--json]"), std::string::npos) << r.err;
}

TEST_F(CellCommands, ValidateUnknownOption) {
  const auto r = run_cablecell({"validate", paper_, "--jsn"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown option '--jsn'"), std::string::npos) << r.err;
}

TEST_F(CellCommands, ExampleWithoutNameListsTheExamples) {
  const auto r = run_cablecell({"example"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("  paper-2014\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  paper-2014-movable-cranes\n"), std::string::npos) << r.out;
  const auto listed = run_cablecell({"example", "--json"});
  EXPECT_EQ(listed.exit_code, 0);
  const json names = json::parse(listed.out);
  EXPECT_EQ(names["format"], "cablecell-examples");
  EXPECT_EQ(names["examples"], json({"paper-2014", "paper-2014-movable-cranes"}));
}

TEST_F(CellCommands, ExampleToStandardOutputIsTheBundledCell) {
  const auto r = run_cablecell({"example", "paper-2014"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, cablecell::model::example_json("paper-2014"));
  const auto loaded = cablecell::model::cell_from_json_text(r.out);
  ASSERT_TRUE(loaded.ok());
  EXPECT_EQ(*loaded.value, cablecell::testing::paper_cell(false));
}

TEST_F(CellCommands, ExampleToAFileWithShortAndLongOption) {
  const auto file = dir_ / "out.json";
  auto r = run_cablecell({"example", "paper-2014-movable-cranes", "-o", file.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text_file(file), cablecell::model::example_json("paper-2014-movable-cranes"));
  r = run_cablecell({"example", "paper-2014", "--output=" + file.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text_file(file), cablecell::model::example_json("paper-2014"));
  // And the written file validates.
  EXPECT_EQ(run_cablecell({"validate", file.string()}).exit_code, 0);
}

TEST_F(CellCommands, ExampleUnknownNameListsTheExamples) {
  const auto r = run_cablecell({"example", "paper-2015"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown example 'paper-2015'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("paper-2014-movable-cranes"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST_F(CellCommands, ExampleIntoAMissingFolderFailsAndSaysWhy) {
  const auto r = run_cablecell({"example", "paper-2014", "-o", (dir_ / "missing" / "x.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the folder '" + (dir_ / "missing").string() + "' does not exist"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "missing"));
}

TEST_F(CellCommands, InfoSummarisesThePaperCell) {
  const auto r = run_cablecell({"info", paper_});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Performance set: 9216 cases"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Cranes (2):"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Cables (8):"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("r1 in [0, 8] m, initial 3, group minus-x: moves base base-1 (s = 0 + r)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("theta_z [0, 70] deg, 4 samples"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2000 kg"), std::string::npos) << r.out;
}

TEST_F(CellCommands, InfoJsonOfTheMovableCranesExample) {
  const auto file = dir_ / "movable.json";
  std::ofstream(file) << cablecell::model::example_json("paper-2014-movable-cranes");
  const auto r = run_cablecell({"info", file.string(), "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["performance"]["cases"], 9216);
  EXPECT_EQ(j["parameters"].size(), 6U);
  EXPECT_EQ(j["parameters"][5]["drives"][0]["target"], "crane");
  EXPECT_EQ(j["cranes"][1]["driven_by"], "r6");
  EXPECT_EQ(j["bases"][0]["driven_by"], "r1");
  EXPECT_EQ(j["cables"].size(), 8U);
  EXPECT_EQ(j["platform"]["mass"], 2000.0);
  EXPECT_EQ(j["performance"]["ranges"]["theta_z"]["max"], 70.0);
  EXPECT_EQ(j["performance"]["ranges"]["theta_z"]["unit"], "deg");
  EXPECT_EQ(j["trajectories"][0]["via_points"], 4);
}

TEST_F(CellCommands, InfoOnABadCellPrintsTheProblems) {
  const auto r = run_cablecell({"info", bad("unknown-anchor.json")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/cables/2/anchor: \"B33\""), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST_F(CellCommands, HelpForEachCommand) {
  for (const char* command : {"validate", "example", "info"}) {
    const auto r = run_cablecell({command, "--help"});
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_NE(r.out.find(std::string("Usage: cablecell ") + command), std::string::npos) << r.out;
  }
}

}  // namespace
