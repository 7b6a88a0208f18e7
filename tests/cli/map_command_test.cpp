// SPDX-License-Identifier: GPL-3.0-or-later
// `cablecell map`: a small map and a profile of the paper cell against `cablecell feasibility` at
// the same configurations, the files it writes and the folders it refuses, and every bad option.
#include "run_process.hpp"
#include "test_folder.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using cablecell::testing::read_text_file;
using cablecell::testing::run_cablecell;
using json = nlohmann::json;

json parsed(const cablecell::testing::ProcessResult& r) {
  auto j = json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << "not JSON: " << r.out;
  return j;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// The feasibility command's answer at r, the other path to every point's numbers.
json feasibility_at(const std::vector<double>& r) {
  std::string list;
  for (const double v : r) list += (list.empty() ? "" : ",") + number_text(v);
  const auto result = run_cablecell({"feasibility", "--example", "paper-2014", "--r", list, "--json"});
  EXPECT_TRUE(result.exit_code == 0 || result.exit_code == 1) << result.err;
  return parsed(result);
}

TEST(MapCommand, PaperCellTwoByTwoEqualsTheFeasibilityCommandAtEveryPoint) {
  const auto r =
      run_cablecell({"map", "--example", "paper-2014", "--params", "r1,r4", "--grid", "2x2", "--range",
                     "r1=2.5:4.5,r4=2.5:4.5", "--fix", "r2=3.3,r3=3.3", "--no-bounds", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = parsed(r);
  EXPECT_EQ(j["format"], "cablecell-map");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["kind"], "grid");
  EXPECT_EQ(j["parameters"], json::array({"r1", "r4"}));
  EXPECT_EQ(j["axes"][0]["values_m"], json::array({2.5, 4.5}));
  EXPECT_EQ(j["axes"][1]["values_m"], json::array({2.5, 4.5}));
  EXPECT_EQ(j["fixed"], json({{"r2", 3.3}, {"r3", 3.3}}));
  EXPECT_EQ(j["fixed_source"]["r2"], "given");
  EXPECT_FALSE(j.contains("bounds"));
  EXPECT_EQ(j["points"], 4);
  EXPECT_EQ(j["feasible_points"], 1);
  EXPECT_EQ(j["performance_set"]["poses"].size(), 144u);
  EXPECT_EQ(j["performance_set"]["motions"].size(), 64u);

  // [j][i]: rows along r4, columns along r1.
  const double expected_margin[2][2] = {{212.30514985674188, -1218.5871259004348},
                                        {-687.5466124191116, -1321.9135154597373}};
  for (std::size_t row = 0; row < 2; ++row) {
    for (std::size_t col = 0; col < 2; ++col) {
      const double r1 = col == 0 ? 2.5 : 4.5, r4 = row == 0 ? 2.5 : 4.5;
      const json f = feasibility_at({r1, 3.3, 3.3, r4});
      EXPECT_EQ(j["tension_margin_N"][row][col].get<double>(), f["tension_margin_N"].get<double>());
      EXPECT_EQ(j["clearance_m"][row][col].get<double>(), f["interference_margin_m"].get<double>());
      EXPECT_EQ(j["feasible"][row][col].get<bool>(), f["feasible"].get<bool>());
      EXPECT_NEAR(j["tension_margin_N"][row][col].get<double>(), expected_margin[row][col], 0.05);
    }
  }
  // The feasible corner: every cable keeps 212 N from its limits; cable-8's lower limit is nearest.
  EXPECT_EQ(j["binding"][0][0],
            json({{"kind", "tension-lower"}, {"cable", "cable-8"}, {"pose", 132}, {"motion", 32}}));
  // r4 = 4.5 and r1 = 2.5: cable-6 goes slack; r1 = 4.5: cable-1 cuts through the platform (the
  // chord inside the cube: clearance -(d/2 + clearance) = -3.75 mm).
  EXPECT_EQ(j["binding"][1][0]["kind"], "tension-lower");
  EXPECT_EQ(j["binding"][1][0]["cable"], "cable-6");
  for (const std::size_t row : {0U, 1U}) {
    EXPECT_EQ(j["binding"][row][1], json({{"kind", "interference"},
                                          {"contact", "cable-platform"},
                                          {"first", "cable-1"},
                                          {"second", "platform"},
                                          {"pose", 16}}));
    EXPECT_NEAR(j["clearance_m"][row][1].get<double>(), -0.00375, 1e-12);
  }
  // The floor under the tilted cube, whatever r (docs/method.md, "Interference").
  EXPECT_NEAR(j["clearance_m"][0][0].get<double>(), 0.0128, 1e-4);
}

TEST(MapCommand, ProfileAlongTheCoupledPairEqualsTheFeasibilityCommand) {
  const auto r = run_cablecell({"map", "--example", "paper-2014", "--profile", "--direction", "group:r1",
                                "--from", "r1=3,r2=3.3,r3=3.3,r4=3", "--span", "-0.5:1.5", "--samples", "5",
                                "--no-bounds", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = parsed(r);
  EXPECT_EQ(j["kind"], "profile");
  const double h = std::sqrt(0.5);
  EXPECT_NEAR(j["direction"]["r1"].get<double>(), h, 1e-15);
  EXPECT_EQ(j["direction"]["r2"].get<double>(), 0.0);
  EXPECT_NEAR(j["direction"]["r4"].get<double>(), h, 1e-15);
  ASSERT_EQ(j["t_m"].size(), 5u);
  EXPECT_EQ(j["t_m"][0].get<double>(), -0.5);
  EXPECT_EQ(j["t_m"][4].get<double>(), 1.5);
  int feasible = 0;
  for (std::size_t k = 0; k < 5; ++k) {
    const json& rk = j["r_m"][k];
    EXPECT_NEAR(rk["r1"].get<double>(), 3 + j["t_m"][k].get<double>() * h, 1e-12);
    EXPECT_EQ(rk["r2"].get<double>(), 3.3);
    const json f = feasibility_at(
        {rk["r1"].get<double>(), rk["r2"].get<double>(), rk["r3"].get<double>(), rk["r4"].get<double>()});
    EXPECT_EQ(j["tension_margin_N"][k].get<double>(), f["tension_margin_N"].get<double>()) << k;
    EXPECT_EQ(j["feasible"][k].get<bool>(), f["feasible"].get<bool>()) << k;
    feasible += f["feasible"].get<bool>() ? 1 : 0;
  }
  // r1 = r4 = 3 ± 0.35 m is inside the certified box; 1.5 m further along (r1 = r4 = 4.06 m) is not.
  EXPECT_TRUE(j["feasible"][0].get<bool>());
  EXPECT_TRUE(j["feasible"][1].get<bool>());
  EXPECT_FALSE(j["feasible"][4].get<bool>());
  EXPECT_EQ(j["feasible_points"], feasible);
}

TEST(MapCommand, WritesJsonCsvAndSvgWithTheBoxesAndReplacesItsOwnFolder) {
  const cablecell::testing::TestFolder folder("cablecell-map");
  const fs::path out = folder.path() / "map";
  const auto r = run_cablecell(
      {"map", "--example", "paper-2014", "--params", "r1,r4", "--grid", "4x3", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "(certified-box-centre)")) << r.out;
  EXPECT_TRUE(contains(r.out, "written:")) << r.out;
  const json j = json::parse(read_text_file(out / "map.json"));
  EXPECT_EQ(j["format"], "cablecell-map");
  EXPECT_EQ(j["version"], 1);
  EXPECT_TRUE(j["bounds"]["certified"].get<bool>());
  // The fixed values are the certified box's centre.
  const double r2 =
      0.5 * (j["bounds"]["r_min"]["r2"].get<double>() + j["bounds"]["r_max"]["r2"].get<double>());
  EXPECT_DOUBLE_EQ(j["fixed"]["r2"].get<double>(), r2);
  EXPECT_EQ(j["fixed_source"]["r3"], "certified-box-centre");
  EXPECT_TRUE(j.contains("r_opt"));
  EXPECT_EQ(j["axes"][0]["samples"], 4);
  EXPECT_EQ(j["axes"][1]["samples"], 3);
  EXPECT_EQ(j["axes"][0]["values_m"], json::array({0.0, 8.0 / 3.0, 16.0 / 3.0, 8.0}));
  EXPECT_EQ(j["tension_margin_N"].size(), 3u);
  EXPECT_EQ(j["tension_margin_N"][0].size(), 4u);

  const std::string csv = read_text_file(out / "map.csv");
  std::istringstream lines(csv);
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(
      header,
      "r1_m,r4_m,tension_margin_N,clearance_m,feasible,binding,cable,tension_pose,tension_motion,contact,"
      "contact_first,contact_second,contact_pose,tension_failures,interference_failures");
  int rows = 0;
  for (std::string line; std::getline(lines, line);) ++rows;
  EXPECT_EQ(rows, 12);

  const std::string svg = read_text_file(out / "map.svg");
  EXPECT_TRUE(contains(svg, "<svg")) << svg.substr(0, 200);
  EXPECT_TRUE(contains(svg, "class=\"certified-box\""));
  EXPECT_TRUE(contains(svg, "class=\"search-box\""));
  EXPECT_TRUE(contains(svg, "class=\"r-opt\""));

  // Its own folder is replaced; a profile may go there too.
  const auto again = run_cablecell({"map", "--example", "paper-2014", "--profile", "--direction", "r2=1",
                                    "--from", "r1=3,r2=3.3,r3=3.3,r4=3", "--span", "-0.2:0.2", "--samples",
                                    "3", "--no-bounds", "--out", out.string()});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(json::parse(read_text_file(out / "map.json"))["kind"], "profile");
  EXPECT_TRUE(contains(read_text_file(out / "map.csv"), "t_m,r1_m,r2_m,r3_m,r4_m,tension_margin_N"));
}

TEST(MapCommand, NeverWritesIntoAFolderItDidNotWrite) {
  const cablecell::testing::TestFolder folder("cablecell-map");
  const fs::path documents = folder.path() / "documents";
  fs::create_directory(documents);
  std::ofstream(documents / "thesis.tex") << "precious";
  const auto r = run_cablecell({"map", "--example", "paper-2014", "--params", "r1,r4", "--grid", "2x2",
                                "--no-bounds", "--out", documents.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--out")) << r.err;
  EXPECT_TRUE(contains(r.err, "'thesis.tex'")) << r.err;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(documents)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"thesis.tex"});
  EXPECT_EQ(read_text_file(documents / "thesis.tex"), "precious");
  // A file where the folder should be is refused too, and kept.
  const fs::path file = folder.path() / "notes.txt";
  std::ofstream(file) << "mine";
  const auto onto_file = run_cablecell({"map", "--example", "paper-2014", "--params", "r1,r4", "--grid",
                                        "2x2", "--no-bounds", "--out", file.string()});
  EXPECT_EQ(onto_file.exit_code, 2);
  EXPECT_EQ(read_text_file(file), "mine");
}

struct BadOption {
  std::vector<std::string> args;
  std::string message;
};

TEST(MapCommand, EveryBadOptionIsNamedWithItsValue) {
  const std::vector<BadOption> cases = {
      {{"--params", "r1,r9"}, "--params: 'r9' is not a parameter of the cell (r1, r2, r3, r4)"},
      {{"--params", "r1"}, "--params: 'r1' must name two parameters"},
      {{"--params", "r1,r1"}, "--params: 'r1,r1' names r1 twice"},
      {{}, "--params P1,P2 is required"},
      {{"--params", "r1,r4", "--grid", "0x64"}, "--grid: '0x64' must be NXxNY (or N) with 2 to 512 points"},
      {{"--params", "r1,r4", "--grid", "513x2"}, "--grid: '513x2' must be NXxNY"},
      {{"--params", "r1,r4", "--grid", "8by8"}, "--grid: '8by8'"},
      {{"--params", "r1,r4", "--fix", "r2"}, "--fix: 'r2' in 'r2' is not ID=VALUE"},
      {{"--params", "r1,r4", "--fix", "r2=3,=4"}, "--fix: '=4' in 'r2=3,=4' is not ID=VALUE"},
      {{"--params", "r1,r4", "--fix", "r2=abc"}, "--fix: r2='abc' is not a finite number"},
      {{"--params", "r1,r4", "--fix", "r2=9"}, "--fix: r2=9 is outside r2's limits [0, 8] m"},
      {{"--params", "r1,r4", "--fix", "r5=3"}, "--fix: 'r5' is not a parameter of the cell"},
      {{"--params", "r1,r4", "--fix", "r2=3,r2=4"}, "--fix: r2 is given twice"},
      {{"--params", "r1,r4", "--fix", "r1=3"}, "--fix: r1 is mapped (--params)"},
      {{"--params", "r1,r4", "--range", "r1=-1:3"}, "--range: r1=-1:3 is outside r1's limits [0, 8] m"},
      {{"--params", "r1,r4", "--range", "r1=5:2"},
       "--range: r1='5:2': the lower end must be below the upper"},
      {{"--params", "r1,r4", "--range", "r1=2"}, "--range: r1='2' is not LOWER:UPPER"},
      {{"--params", "r1,r4", "--range", "r2=1:2"}, "--range: r2 is not mapped"},
      {{"--params", "r1,r4", "--samples", "5"}, "--samples: applies to a profile"},
      {{"--profile"}, "--direction is required with --profile"},
      {{"--profile", "--direction", "r1=0"}, "--direction: 'r1=0' is zero"},
      {{"--profile", "--direction", "group:r7"}, "--direction: 'r7' is not a parameter of the cell"},
      {{"--profile", "--direction", "r1=1", "--samples", "1"},
       "--samples: '1' must be a whole number from 2 to 10001"},
      {{"--profile", "--direction", "r1=1", "--from", "r1=3,r2=3,r3=3,r4=3", "--span", "-4:1"},
       "--span: -4:1 leaves the parameters' limits; along this line t may go from -3 to 5 m"},
      {{"--profile", "--direction", "r1=1", "--from", "r1=8.5"}, "--from: r1=8.5 is outside r1's limits"},
      {{"--profile", "--direction", "r1=1", "--grid", "4x4"}, "--grid: applies to a map"},
  };
  for (const BadOption& c : cases) {
    std::vector<std::string> args = {"map", "--example", "paper-2014", "--no-bounds"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto r = run_cablecell(args);
    std::string line;
    for (const auto& a : c.args) line += a + " ";
    EXPECT_EQ(r.exit_code, 2) << line << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, "cablecell map: " + c.message)) << line << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << line << "\n" << r.out;
  }
}

TEST(MapCommand, IsListedInTheHelp) {
  const auto r = run_cablecell({"--help"});
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_TRUE(contains(r.out, "  map ")) << r.out;
  const auto help = run_cablecell({"map", "--help"});
  ASSERT_EQ(help.exit_code, 0);
  for (const char* option : {"--params", "--grid", "--fix", "--range", "--profile", "--direction", "--from",
                             "--samples", "--span", "--out", "--no-bounds"}) {
    EXPECT_TRUE(contains(help.out, option)) << option;
  }
}

}  // namespace
