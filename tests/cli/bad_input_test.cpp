// SPDX-License-Identifier: GPL-3.0-or-later
// Bad input end to end (docs/errors.md, "Bad input, end to end"): every file in tests/data/bad
// through the real binary, by `validate` (the problem list on standard output) and by an analysis
// command (the problems on standard error); each exits with 2 and names the field (JSON pointer)
// and the value. A valid cell that no configuration can carry exits with 1 and says so.
#include "cablecell/model/examples.hpp"
#include "run_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using cablecell::testing::ProcessResult;
using nlohmann::json;

ProcessResult cablecell(std::vector<std::string> args) {
  args.insert(args.begin(), CABLECELL_BINARY);
  return cablecell::testing::run_process(args);
}

std::string bad(const std::string& name) { return std::string(CABLECELL_TEST_DATA_DIR) + "/bad/" + name; }

struct BadFile {
  std::string file;
  std::string pointer;
  std::string value;    // as JSON text, as the message quotes it ("" when missing)
  std::string message;  // a part of the expectation
};

// One row per row of the table in docs/errors.md that a cell file can show.
const std::vector<BadFile>& bad_files() {
  static const std::vector<BadFile> rows = {
      {"not-json.json", "", "c", "not valid JSON at byte 0: parse error at line 1, column 1"},
      {"truncated.json", "", "0.0],", "not valid JSON at byte 700 (inside /cranes/1/bridge_direction)"},
      {"wrong-type.json", "/cable_types/0/diameter", "\"7.5 mm\"", "must be a number, not a string"},
      {"missing-field.json", "/cables/5/anchor", "", "missing required field"},
      {"not-finite.json", "/platform/mass", "1e999", "must be a finite number"},
      {"nan-as-string.json", "/platform/center_of_mass/2", "\"NaN\"",
       "must be a finite number (NaN and infinity are not allowed)"},
      {"absurd-length.json", "/building/size/0", "1e+300", "must be at most 10000 m in size"},
      {"negative-mass.json", "/platform/mass", "-2000", "must be > 0 (a mass in kg)"},
      {"zero-diameter.json", "/cable_types/0/diameter", "0", "must be > 0 m"},
      {"tension-min-above-max.json", "/cable_types/0/tension_min", "40000",
       "must be < tension_max (31000 N)"},
      {"unknown-anchor.json", "/cables/2/anchor", "\"B33\"",
       "must be the id of an anchor in /platform/anchors"},
      {"unknown-crane.json", "/bases/2/crane", "\"crane-c\"", "must be the id of a crane in /cranes"},
      {"duplicate-id.json", "/cables/6/id", "\"cable-2\"", "duplicate id: already used by /cables/1/id"},
      {"exit-point-below-platform.json", "/bases/3/exit_points/1/offset", "z = 4.3 m",
       "exit point must be above the highest platform position"},
      {"missing-mesh.json", "/building/obstacles/0/shape/path", "\"no-such-mesh.stl\"",
       "unreadable mesh: no-such-mesh.stl: the mesh file does not exist"},
      {"corrupt-mesh.json", "/building/obstacles/0/shape/path", "\"corrupt-mesh.stl\"",
       "unreadable mesh: corrupt-mesh.stl, line 4: vertex: coordinate 'zero' is not a number"},
      {"workspace-outside-building.json", "/performance/x", "[-4, 12] m",
       "must lie inside the building (x from -11 to 11 m)"},
      {"obstacle-outside-building.json", "/building/obstacles/0/shape/center", "[1500, 0, 1000]",
       "puts the obstacle wholly outside the building (from [-11, -8, -0.1] to [11, 6, 6.3] m; it reaches "
       "from "
       "[500, -500, 0] to [2500, 500, 2000] m)"},
      {"performance-set-too-large.json", "/performance", "1024000000 cases",
       "is too large: at most 5e7 cases (the product of all samples), 1e6 poses (of the position and "
       "orientation samples) and 1e6 motions (of the acceleration samples) can be analysed; this set has "
       "16000000 poses x 64 motions and would take about 73 s per feasibility check"},
  };
  return rows;
}

// A problem as the command line prints it: "POINTER: VALUE — EXPECTATION" (the root pointer
// shows as "/", a missing value leaves out "VALUE — ").
std::string problem_line(const BadFile& row) {
  return (row.pointer.empty() ? "/" : row.pointer) + ": " + (row.value.empty() ? "" : row.value + " — ") +
         row.message;
}

TEST(BadInput, EveryBadFileIsInTheTable) {
  std::vector<std::string> listed;
  for (const auto& entry : fs::directory_iterator(fs::path(CABLECELL_TEST_DATA_DIR) / "bad")) {
    if (entry.path().extension() == ".json") listed.push_back(entry.path().filename().string());
  }
  std::sort(listed.begin(), listed.end());
  std::vector<std::string> tabled;
  for (const auto& row : bad_files()) tabled.push_back(row.file);
  std::sort(tabled.begin(), tabled.end());
  EXPECT_EQ(listed, tabled);
}

TEST(BadInput, ValidateNamesThePointerValueAndExpectation) {
  for (const auto& row : bad_files()) {
    SCOPED_TRACE(row.file);
    const auto r = cablecell({"validate", bad(row.file), "--json"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    const json j = json::parse(r.out, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << r.out;
    EXPECT_FALSE(j["valid"].get<bool>());
    ASSERT_EQ(j["problems"].size(), 1U) << r.out;
    EXPECT_EQ(j["problems"][0]["pointer"], row.pointer);
    EXPECT_EQ(j["problems"][0]["value"], row.value);
    EXPECT_NE(j["problems"][0]["message"].get<std::string>().find(row.message), std::string::npos) << r.out;
    // The same as text: one line "POINTER: VALUE — EXPECTATION" after the header.
    const auto text = cablecell({"validate", bad(row.file)});
    EXPECT_EQ(text.exit_code, 2);
    EXPECT_NE(text.out.find(": 1 problem"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("\n" + problem_line(row)), std::string::npos) << text.out;
  }
}

TEST(BadInput, AnalysisCommandsRefuseWithTheProblemOnStandardError) {
  for (const auto& row : bad_files()) {
    SCOPED_TRACE(row.file);
    const auto r = cablecell({"feasibility", bad(row.file), "--r", "3,3,3,3", "--json"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("cablecell: " + bad(row.file) + ": 1 problem:\n"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("\n  " + problem_line(row)), std::string::npos) << r.err;
    // No half result: with --json, stdout holds the error object and only that.
    const json j = json::parse(r.out, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << r.out;
    EXPECT_EQ(j["format"], "cablecell-error");
    EXPECT_EQ(j["version"], 1);
    EXPECT_EQ(j["command"], "feasibility");
    EXPECT_EQ(j["exit_code"], 2);
    ASSERT_EQ(j["errors"].size(), 2U) << r.out;
    EXPECT_EQ(j["errors"][1].get<std::string>().rfind("  " + problem_line(row), 0), 0U) << r.out;
  }
}

TEST(BadInput, BoundsRefusesAPerformanceSetTooLargeWithTheEstimateAtOnce) {
  // Not run for hours: the refusal comes from the loader, before any feasibility check.
  const auto r = cablecell({"bounds", bad("performance-set-too-large.json")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/performance: 1024000000 cases — is too large"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("about 73 s per feasibility check"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

class NoFeasibleConfiguration : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cablecell-infeasible-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::create_directories(dir_);
    // A valid cell whose cables are too weak for the platform anywhere: 2000 kg needs about
    // 2.5 kN a cable at rest, the cables may carry 1.5 kN.
    json j = json::parse(cablecell::model::example_json("paper-2014"));
    j["cable_types"][0]["tension_max"] = 1500.0;
    file_ = (dir_ / "weak-cables.json").string();
    std::ofstream(file_) << j.dump(2);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string file_;
};

TEST_F(NoFeasibleConfiguration, ValidatesButEveryAnalysisSaysInfeasibleWithExitOne) {
  EXPECT_EQ(cablecell({"validate", file_}).exit_code, 0);

  auto r = cablecell({"feasibility", file_, "--r", "3,3,3,3", "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  json j = json::parse(r.out);
  EXPECT_FALSE(j["feasible"].get<bool>());
  EXPECT_EQ(j["tension_failures"], 9216);  // not one case can be carried

  r = cablecell({"bounds", file_, "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  j = json::parse(r.out);
  EXPECT_EQ(j["status"], "no-feasible-configuration");
  EXPECT_FALSE(j["certified"].get<bool>());
  ASSERT_FALSE(j["notes"].empty());
  EXPECT_NE(j["notes"][0].get<std::string>().find("no feasible configuration found among"), std::string::npos)
      << j["notes"];

  r = cablecell({"bounds", file_});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("bounds: no-feasible-configuration"), std::string::npos) << r.out;

  r = cablecell({"offline", file_, "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  j = json::parse(r.out);
  EXPECT_FALSE(j["ok"].get<bool>());
  EXPECT_EQ(j["message"], "no certified bounds: no-feasible-configuration");
}

}  // namespace
