// SPDX-License-Identifier: GPL-3.0-or-later
// Every JSON document a command prints starts with "format": "cablecell-<kind>" and "version"
// (docs/cli.md, "JSON output"), and its fields with a unit name it (docs/cli.md, "Units in field
// names"). The slower commands (bounds, offline, report, export) are checked in their own tests.
#include "cablecell/model/examples.hpp"
#include "run_process.hpp"
#include "test_folder.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <vector>

namespace {

using cablecell::testing::run_cablecell;
using nlohmann::json;

std::string head(const std::string& kind, int version) {
  return "{\n  \"format\": \"cablecell-" + kind + "\",\n  \"version\": " + std::to_string(version) + ",\n";
}

TEST(JsonDocuments, EveryCommandNamesItsFormatAndVersionFirst) {
  const cablecell::testing::TestFolder folder("cablecell-json-documents");
  const std::string cell = (folder.path() / "cell.json").string();
  std::ofstream(cell) << cablecell::model::example_json("paper-2014");
  const std::string written = (folder.path() / "written.json").string();
  struct Case {
    std::vector<std::string> args;
    std::string kind;
    int exit_code;
  };
  const std::vector<Case> cases = {
      {{"validate", cell, "--json"}, "validation", 0},
      {{"info", cell, "--json"}, "info", 0},
      {{"example", "--json"}, "examples", 0},
      {{"example", "paper-2014", "-o", written, "--json"}, "example-written", 0},
      {{"tensions", cell, "--pose", "0,-1,1,0,0,0", "--json"}, "tensions", 0},
      {{"feasibility", cell, "--r", "3,3,3,3", "--json"}, "feasibility", 0},
      // A failure prints the error object instead.
      {{"bounds", "--example", "nowhere", "--json"}, "error", 2},
      {{"tensions", cell, "--json"}, "error", 2},
  };
  for (const auto& c : cases) {
    const auto r = run_cablecell(c.args);
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args.front() << ": " << r.err;
    EXPECT_EQ(r.out.rfind(head(c.kind, 1), 0), 0U) << c.args.front() << ":\n" << r.out.substr(0, 200);
    const json j = json::parse(r.out, nullptr, false);
    EXPECT_TRUE(j.is_object()) << c.args.front();
  }
  // The cell `example` prints is a cell file, which names its format first too.
  const auto cell_text = run_cablecell({"example", "paper-2014"});
  EXPECT_EQ(cell_text.out.rfind("{\n  \"format\": \"cablecell\",\n  \"version\": 1,\n", 0), 0U);
}

TEST(JsonDocuments, FieldsWithAUnitNameIt) {
  const auto r = run_cablecell(
      {"tensions", "--example", "paper-2014", "--r", "3,3,3,3", "--pose", "0,-1,1,0,0,30", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* key :
       {"margin_N", "polygon_area_N2", "required_wrench_SI", "cable_weight_wrench_SI", "wrench_matrix_SI"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* old : {"margin", "polygon_area", "required_wrench", "wrench_matrix"})
    EXPECT_FALSE(j.contains(old)) << old;
  EXPECT_TRUE(j["pose"].contains("position_m"));
  EXPECT_TRUE(j["pose"].contains("angles_deg"));
  for (const char* key : {"exit_point_m", "anchor_m", "chord_length_m", "tension_N", "tension_platform_N",
                          "tension_exit_N", "unstrained_length_m", "sag_m", "axial_stiffness_N_per_m"})
    EXPECT_TRUE(j["cables"][0].contains(key)) << key;
  // A margin in N: positive, and less than half the span of the limits (100 N to 31 kN).
  EXPECT_GT(j["margin_N"].get<double>(), 0.0);
  EXPECT_LT(j["margin_N"].get<double>(), (31000.0 - 100.0) / 2);

  const auto f = run_cablecell(
      {"feasibility", "--example", "paper-2014", "--r", "3,3,3,3", "--no-interference", "--json"});
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const json fj = json::parse(f.out);
  EXPECT_GT(fj["tension_margin_N"].get<double>(), 0.0);
  EXPECT_TRUE(fj["interference_margin_m"].is_null());  // not checked: no number, not 0
  const auto text =
      run_cablecell({"feasibility", "--example", "paper-2014", "--r", "3,3,3,3", "--no-interference"});
  EXPECT_NE(text.out.find("clearance margin n/a (not checked)"), std::string::npos) << text.out;
}

}  // namespace
