// SPDX-License-Identifier: GPL-3.0-or-later
// One test per kind of bad input: each checks the JSON pointer and the message, and that
// nothing is half-loaded.
#include "cablecell/model/cell_io.hpp"
#include "cablecell/model/examples.hpp"
#include "cablecell/model/units.hpp"
#include "cablecell/model/validation.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>

namespace cablecell::model {
namespace {

using nlohmann::json;
using ptr = json::json_pointer;

json paper_json(bool movable = false) {
  return json::parse(example_json(movable ? "paper-2014-movable-cranes" : "paper-2014"));
}

Problems load_text(const std::string& text, const std::filesystem::path& base_dir = {}) {
  const auto loaded = cell_from_json_text(text, base_dir);
  EXPECT_FALSE(loaded.value.has_value()) << "a cell with problems must not be loaded";
  EXPECT_FALSE(loaded.ok());
  return loaded.problems;
}

Problems load_modified(const std::function<void(json&)>& edit, bool movable = false,
                       const std::filesystem::path& base_dir = {}) {
  json j = paper_json(movable);
  edit(j);
  return load_text(j.dump(2), base_dir);
}

std::string listing(const Problems& problems) {
  std::string s;
  for (const auto& p : problems) s += "\n  " + p.to_string();
  return s;
}

// Exactly the expected problems: a stray extra problem is a defect too.
void expect_only(const Problems& problems, const std::string& pointer, const std::string& message_part) {
  ASSERT_EQ(problems.size(), 1U) << listing(problems);
  EXPECT_EQ(problems[0].pointer, pointer) << listing(problems);
  EXPECT_NE(problems[0].message.find(message_part), std::string::npos) << listing(problems);
}

const Problem* find(const Problems& problems, const std::string& pointer) {
  for (const auto& p : problems) {
    if (p.pointer == pointer) return &p;
  }
  return nullptr;
}

void expect_has(const Problems& problems, const std::string& pointer, const std::string& message_part) {
  const Problem* p = find(problems, pointer);
  ASSERT_NE(p, nullptr) << "no problem at " << pointer << listing(problems);
  EXPECT_NE(p->message.find(message_part), std::string::npos) << listing(problems);
}

TEST(CellLoader, PaperExampleLoadsWithoutProblems) {
  const auto loaded = cell_from_json_text(example_json("paper-2014"));
  EXPECT_TRUE(loaded.ok()) << listing(loaded.problems);
  ASSERT_TRUE(loaded.value.has_value());
  EXPECT_EQ(loaded.value->performance.theta_z.max, radians_from_degrees(70.0));
  EXPECT_DOUBLE_EQ(loaded.value->performance.theta_z.max, 70.0 * std::numbers::pi / 180.0);
}

TEST(CellLoader, FromAStreamAtMostTheFileLimit) {
  std::istringstream paper{std::string(example_json("paper-2014"))};
  const auto loaded = load_cell(paper, {});
  ASSERT_TRUE(loaded.ok()) << loaded.problems.front().to_string();
  EXPECT_EQ(loaded.value->cables.size(), 8U);
  // One byte past the limit: refused without parsing, naming the source.
  std::istringstream endless(std::string(kMaxCellFileBytes + 1, ' '));
  const auto refused = load_cell(endless, {}, "-");
  ASSERT_EQ(refused.problems.size(), 1U);
  EXPECT_EQ(refused.problems[0].value, "-");
  EXPECT_EQ(refused.problems[0].message,
            "cannot read the cell: it is larger than 16 MiB, the most Cablecell reads (docs/errors.md)");
  // What a stream gives is checked as a file's text is.
  std::istringstream broken("{\"format\": \"cablecell\"");
  EXPECT_FALSE(load_cell(broken, {}).ok());
}

TEST(CellLoader, NotJson) {
  const auto problems = load_text("this is not a cell");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0].pointer, "");
  // 't' starts the literal true; the 'h' at byte 1 is where it fails.
  EXPECT_NE(problems[0].message.find("not valid JSON at byte 1"), std::string::npos) << listing(problems);
  EXPECT_NE(problems[0].message.find("syntax error"), std::string::npos) << listing(problems);
}

TEST(CellLoader, ANulByteAfterTheCellIsNotValidJson) {
  // The parser would stop at the NUL as at the end, and load the cell before it.
  const std::string cell = paper_json().dump();
  const auto problems = load_text(cell + std::string(1, '\0') + "rest of a binary file");
  ASSERT_EQ(problems.size(), 1U) << listing(problems);
  EXPECT_EQ(problems[0].message, "not valid JSON at byte " + std::to_string(cell.size()) +
                                     ": a NUL byte, which JSON text cannot hold (is it a binary file?)");
}

TEST(CellLoader, TruncatedFileNamesTheBytePosition) {
  const std::string text(example_json("paper-2014"));
  const auto problems = load_text(text.substr(0, 1000));
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0].pointer, "");
  EXPECT_NE(problems[0].message.find("not valid JSON at byte 1000"), std::string::npos) << listing(problems);
  EXPECT_NE(problems[0].message.find("unexpected end of input"), std::string::npos) << listing(problems);
  EXPECT_NE(problems[0].message.find("inside /"), std::string::npos) << listing(problems);
}

TEST(CellLoader, EmptyText) {
  const auto problems = load_text("");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_NE(problems[0].message.find("unexpected end of input"), std::string::npos) << listing(problems);
}

TEST(CellLoader, TopLevelNotAnObject) { expect_only(load_text("[1, 2]"), "", "must be a JSON object"); }

TEST(CellLoader, WrongType) {
  const auto problems = load_modified([](json& j) { j["platform"]["mass"] = "heavy"; });
  expect_only(problems, "/platform/mass", "must be a number, not a string");
  EXPECT_EQ(problems[0].value, "\"heavy\"");
}

TEST(CellLoader, WrongTypeForAnArrayOrObject) {
  expect_only(load_modified([](json& j) { j["cables"] = json::object(); }), "/cables",
              "must be an array, not an object");
  expect_only(load_modified([](json& j) { j["platform"] = 3; }), "/platform",
              "must be an object, not a number");
  expect_only(load_modified([](json& j) { j["trajectories"][0]["blend"] = 1; }), "/trajectories/0/blend",
              "must be true or false");
}

TEST(CellLoader, WrongVectorLength) {
  const auto problems = load_modified([](json& j) { j["building"]["size"] = {22, 14}; });
  expect_only(problems, "/building/size", "must be an array of 3 numbers");
  EXPECT_EQ(problems[0].value, "[22,14]");
}

TEST(CellLoader, WrongTypeInsideAVector) {
  expect_only(load_modified([](json& j) { j["platform"]["anchors"][2]["position"][1] = nullptr; }),
              "/platform/anchors/2/position/1", "must be a number, not null");
}

TEST(CellLoader, MissingRequiredField) {
  const auto problems = load_modified([](json& j) { j["cable_types"][0].erase("young_modulus"); });
  expect_only(problems, "/cable_types/0/young_modulus", "missing required field");
  EXPECT_EQ(problems[0].value, "");
}

TEST(CellLoader, MissingRequiredSection) {
  expect_only(load_modified([](json& j) { j.erase("performance"); }), "/performance",
              "missing required field");
}

TEST(CellLoader, UnknownFieldSuggestsTheClosestName) {
  const auto problems = load_modified([](json& j) { j["platform"]["mas"] = 2000; });
  expect_only(problems, "/platform/mas", "unknown field; did you mean \"mass\"?");
  EXPECT_EQ(problems[0].value, "2000");
}

TEST(CellLoader, UnknownFieldFarFromAnyName) {
  const auto problems = load_modified([](json& j) { j["cables"][3]["colour"] = "red"; });
  expect_only(problems, "/cables/3/colour", "unknown field; expected one of: id exit_point anchor type");
}

TEST(CellLoader, UnknownFieldWithSlashIsEscaped) {
  expect_only(load_modified([](json& j) { j["analysis"]["a/b"] = 1; }), "/analysis/a~1b", "unknown field");
}

TEST(CellLoader, DuplicateKeyInAnObject) {
  std::string text(example_json("paper-2014"));
  const std::string mass = "\"mass\": 2000.0,";
  const auto at = text.find(mass);
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "\"mass\": 20.0, ");
  const auto problems = load_text(text);
  expect_only(problems, "/platform/mass", "duplicate field");
}

TEST(CellLoader, NanAsAString) {
  const auto problems = load_modified([](json& j) { j["platform"]["mass"] = "NaN"; });
  expect_only(problems, "/platform/mass", "must be a finite number (NaN and infinity are not allowed)");
}

TEST(CellLoader, InfinityAsAString) {
  expect_only(load_modified([](json& j) { j["cable_types"][0]["tension_max"] = "-Infinity"; }),
              "/cable_types/0/tension_max", "must be a finite number");
}

TEST(CellLoader, NumberTooLargeBecomesInfinity) {
  std::string text(example_json("paper-2014"));
  const std::string mass = "\"mass\": 2000.0";
  const auto at = text.find(mass);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, mass.size(), "\"mass\": 1e999");
  const auto problems = load_text(text);
  expect_only(problems, "/platform/mass", "must be a finite number");
  EXPECT_EQ(problems[0].value, "1e999");
}

TEST(CellLoader, NumberTooLargeInsideAnArray) {
  std::string text(example_json("paper-2014"));
  const std::string via = "[1.0, -5.0, 2.0, 0.0, -5.0, 30.0]";
  const auto at = text.find(via);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, via.size(), "[1.0, -5.0, 2.0, 0.0, -5.0, -1e400]");
  expect_only(load_text(text), "/trajectories/0/via_points/1/5", "must be a finite number");
}

TEST(CellLoader, NegativeMass) {
  const auto problems = load_modified([](json& j) { j["platform"]["mass"] = -3; });
  expect_only(problems, "/platform/mass", "must be > 0 (a mass in kg)");
  EXPECT_EQ(problems[0].value, "-3");
  EXPECT_EQ(problems[0].to_string(), "/platform/mass: -3 — must be > 0 (a mass in kg)");
}

TEST(CellLoader, ZeroLength) {
  expect_only(load_modified([](json& j) { j["cranes"][1]["bridge_length"] = 0; }), "/cranes/1/bridge_length",
              "must be > 0 m");
}

TEST(CellLoader, ZeroArea) {
  expect_only(load_modified([](json& j) { j["cable_types"][0]["area"] = 0.0; }), "/cable_types/0/area",
              "must be > 0 (a cross-section in m²)");
}

TEST(CellLoader, NegativeModulus) {
  expect_only(load_modified([](json& j) { j["cable_types"][0]["young_modulus"] = -150e9; }),
              "/cable_types/0/young_modulus", "must be > 0 (Young's modulus in Pa)");
}

TEST(CellLoader, ZeroDiameter) {
  expect_only(load_modified([](json& j) { j["cable_types"][0]["diameter"] = 0; }), "/cable_types/0/diameter",
              "must be > 0 m");
}

TEST(CellLoader, ZeroSampleTime) {
  expect_only(load_modified([](json& j) { j["trajectories"][0]["sample_time"] = 0; }),
              "/trajectories/0/sample_time", "must be > 0 (a time in s)");
}

TEST(CellLoader, NegativeBoxSize) {
  expect_only(load_modified([](json& j) { j["platform"]["shape"]["size"][2] = -2; }),
              "/platform/shape/size/2", "must be > 0 m");
}

TEST(CellLoader, TensionMinNotBelowTensionMax) {
  const auto problems = load_modified([](json& j) { j["cable_types"][0]["tension_min"] = 31000; });
  expect_only(problems, "/cable_types/0/tension_min", "must be < tension_max (31000 N)");
  EXPECT_EQ(problems[0].value, "31000");
}

TEST(CellLoader, NegativeTensionMin) {
  expect_only(load_modified([](json& j) { j["cable_types"][0]["tension_min"] = -1; }),
              "/cable_types/0/tension_min", "must be >= 0 (a tension in N)");
}

TEST(CellLoader, CableToUnknownExitPoint) {
  const auto problems = load_modified([](json& j) { j["cables"][3]["exit_point"] = "base-2-middle"; });
  expect_only(problems, "/cables/3/exit_point", "must be the id of an exit point");
  EXPECT_EQ(problems[0].value, "\"base-2-middle\"");
}

TEST(CellLoader, CableToUnknownAnchor) {
  expect_only(load_modified([](json& j) { j["cables"][3]["anchor"] = "B9"; }), "/cables/3/anchor",
              "must be the id of an anchor in /platform/anchors");
}

TEST(CellLoader, CableOfUnknownType) {
  expect_only(load_modified([](json& j) { j["cables"][0]["type"] = "steel-8"; }), "/cables/0/type",
              "must be the id of a cable type in /cable_types");
}

TEST(CellLoader, TwoCablesFromOneExitPoint) {
  expect_only(load_modified([](json& j) { j["cables"][1]["exit_point"] = "base-1-outer"; }),
              "/cables/1/exit_point", "is already used by /cables/0");
}

TEST(CellLoader, BaseOnUnknownCrane) {
  expect_only(load_modified([](json& j) { j["bases"][2]["crane"] = "crane-c"; }), "/bases/2/crane",
              "must be the id of a crane in /cranes");
}

TEST(CellLoader, DriveToUnknownBase) {
  expect_only(load_modified([](json& j) { j["parameters"][1]["drives"][0]["target_id"] = "base-9"; }),
              "/parameters/1/drives/0/target_id", "must be the id of a base in /bases");
}

TEST(CellLoader, DriveToUnknownCrane) {
  expect_only(load_modified([](json& j) { j["parameters"][4]["drives"][0]["target_id"] = "crane-z"; }, true),
              "/parameters/4/drives/0/target_id", "must be the id of a crane in /cranes");
}

TEST(CellLoader, DriveTargetKindUnknown) {
  expect_only(load_modified([](json& j) { j["parameters"][0]["drives"][0]["target"] = "winch"; }),
              "/parameters/0/drives/0/target", "must be one of \"base\", \"crane\"");
}

TEST(CellLoader, DriveDirectionNotUnit) {
  expect_only(load_modified([](json& j) { j["parameters"][0]["drives"][0]["direction"] = 0.5; }),
              "/parameters/0/drives/0/direction", "must be 1 or -1");
}

TEST(CellLoader, BaseDrivenByTwoParameters) {
  const auto problems =
      load_modified([](json& j) { j["parameters"][3]["drives"][0]["target_id"] = "base-1"; });
  expect_only(problems, "/parameters/3/drives/0/target_id", "already driven by /parameters/0/drives/0");
}

TEST(CellLoader, CraneDrivenByTwoParameters) {
  expect_only(
      load_modified([](json& j) { j["parameters"][5]["drives"][0] = j["parameters"][4]["drives"][0]; }, true),
      "/parameters/5/drives/0/target_id", "already driven by /parameters/4/drives/0");
}

TEST(CellLoader, ParameterLowerAboveUpper) {
  const auto problems = load_modified([](json& j) {
    j["parameters"][2]["lower"] = 6;
    j["parameters"][2]["upper"] = 2;
    j["parameters"][2]["initial"] = 4;
  });
  expect_only(problems, "/parameters/2/lower", "must be <= upper (2)");
}

TEST(CellLoader, ParameterInitialOutsideLimits) {
  expect_only(load_modified([](json& j) { j["parameters"][0]["initial"] = 9; }), "/parameters/0/initial",
              "must lie within [lower, upper] = [0, 8]");
}

TEST(CellLoader, ParameterMovesBaseOutsideItsTravel) {
  const auto problems = load_modified([](json& j) { j["parameters"][1]["upper"] = 9; });
  expect_only(problems, "/parameters/1/upper",
              "moves base-2 to 13 m, outside its travel interval [14, 22] m");
}

TEST(CellLoader, ParameterMovesCraneOutsideItsRail) {
  expect_only(load_modified([](json& j) { j["parameters"][5]["upper"] = 2.5; }, true), "/parameters/5/upper",
              "moves crane-b to -2.5 m, outside its rail interval [-2, 0] m");
}

TEST(CellLoader, DuplicateIdWithinOneKind) {
  const auto problems = load_modified([](json& j) { j["cables"][1]["id"] = "cable-1"; });
  expect_only(problems, "/cables/1/id", "duplicate id: already used by /cables/0/id");
}

TEST(CellLoader, DuplicateIdAcrossKinds) {
  expect_only(load_modified([](json& j) { j["trajectories"][0]["id"] = "r1"; }), "/trajectories/0/id",
              "duplicate id: already used by /parameters/0/id");
}

TEST(CellLoader, EmptyId) {
  expect_only(load_modified([](json& j) { j["trajectories"][0]["id"] = ""; }), "/trajectories/0/id",
              "must be a non-empty id");
}

TEST(CellLoader, ExitPointsBelowTheHighestPlatformPosition) {
  // Bridge A at 4 m: below 2.5 m (z max) + 2.07 m (anchor B2) = 4.57 m.
  const auto problems = load_modified([](json& j) { j["cranes"][0]["bridge_origin"][2] = 4.0; });
  ASSERT_EQ(problems.size(), 4U) << listing(problems);  // the two bases of crane A, two exit points each
  expect_has(problems, "/bases/0/exit_points/0/offset", "must be above the highest platform position");
  expect_has(problems, "/bases/1/exit_points/1/offset", "anchor B2 at 2.07 m = 4.57 m");
  EXPECT_EQ(find(problems, "/bases/0/exit_points/0/offset")->value, "z = 4 m");
}

TEST(CellLoader, ExitPointOffsetBelowThePlatform) {
  expect_only(load_modified([](json& j) { j["bases"][3]["exit_points"][1]["offset"][2] = -2.0; }),
              "/bases/3/exit_points/1/offset", "must be above the highest platform position");
}

class MeshFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("cablecell-mesh-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  // tetra.stl: the unit tetrahedron (0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), ASCII STL.
  void write_tetrahedron() {
    write("tetra.stl",
          "solid tetra\n"
          "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
          "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 1 0 0\nendloop\nendfacet\n"
          "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
          "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
          "endsolid tetra\n");
  }
  static void add_mesh_obstacle(json& j, const std::string& path) {
    j["building"]["obstacles"].push_back(
        {{"id", "machine"}, {"shape", {{"type", "mesh"}, {"path", path}, {"translation", {0, 0, 0}}}}});
  }
  std::filesystem::path dir_;
};

TEST_F(MeshFiles, MissingMeshFile) {
  const auto problems = load_modified([](json& j) { add_mesh_obstacle(j, "missing.stl"); }, false, dir_);
  expect_only(problems, "/building/obstacles/0/shape/path", "unreadable mesh");
  EXPECT_EQ(problems[0].value, "\"missing.stl\"");
}

TEST_F(MeshFiles, CorruptMeshFile) {
  write("corrupt.stl", "solid broken\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0 zero\n");
  expect_only(load_modified([](json& j) { add_mesh_obstacle(j, "corrupt.stl"); }, false, dir_),
              "/building/obstacles/0/shape/path", "unreadable mesh");
}

TEST_F(MeshFiles, ReadableMeshRelativeToTheCellFolder) {
  write_tetrahedron();
  json j = paper_json();
  add_mesh_obstacle(j, "tetra.stl");
  const auto loaded = cell_from_json_text(j.dump(), dir_);
  EXPECT_TRUE(loaded.ok()) << listing(loaded.problems);
}

// A mesh obstacle is placed by its vertices: world = R·(scale·v) + translation must reach into
// the building (x from -11 to 11 m on the paper cell).
TEST_F(MeshFiles, MeshObstacleWhollyOutsideTheBuilding) {
  write_tetrahedron();
  auto placed = [&](double x, double turn_deg, double scale) {
    json j = paper_json();
    add_mesh_obstacle(j, "tetra.stl");
    auto& shape = j["building"]["obstacles"][0]["shape"];
    shape["translation"] = {x, 0.0, 1.0};
    shape["rotation"] = {0.0, 0.0, turn_deg};
    shape["scale"] = scale;
    return cell_from_json_text(j.dump(), dir_).problems;
  };
  // Translation in millimetres: x from 4000 to 4001 m.
  const Problems problems = placed(4000, 0, 1);
  expect_only(problems, "/building/obstacles/0/shape/translation", "wholly outside the building");
  EXPECT_EQ(problems[0].value, "[4000, 0, 1]");
  EXPECT_NE(problems[0].message.find("it reaches from [4000, 0, 1] to [4001, 1, 2] m"), std::string::npos)
      << listing(problems);
  // x from 11.5 to 12.5: outside; turned by 180° about z, from 10.5 to 11.5: into the wall.
  expect_only(placed(11.5, 0, 1), "/building/obstacles/0/shape/translation", "wholly outside the building");
  EXPECT_TRUE(placed(11.5, 180, 1).empty()) << listing(placed(11.5, 180, 1));
  // Scaled to 2 m and put at x = 9.5: reaches x = 11.5 but starts inside.
  EXPECT_TRUE(placed(9.5, 0, 2).empty()) << listing(placed(9.5, 0, 2));
  expect_only(placed(12, 0, 2), "/building/obstacles/0/shape/translation", "wholly outside the building");
}

TEST(CellLoader, UnknownFormat) {
  const auto problems = load_modified([](json& j) { j["format"] = "cablecel"; });
  expect_only(problems, "/format", "unknown format; expected \"cablecell\"");
}

TEST(CellLoader, MissingFormat) {
  expect_only(load_modified([](json& j) { j.erase("format"); }), "/format", "missing required field");
}

TEST(CellLoader, UnknownVersion) {
  const auto problems = load_modified([](json& j) { j["version"] = 2; });
  expect_only(problems, "/version", "unsupported version; this program reads version 1");
  EXPECT_EQ(problems[0].value, "2");
}

TEST(CellLoader, RangeWithZeroSamples) {
  expect_only(load_modified([](json& j) { j["performance"]["x"]["samples"] = 0; }), "/performance/x/samples",
              "must be >= 1");
}

TEST(CellLoader, RangeWithOneSampleButAnInterval) {
  const auto problems = load_modified([](json& j) { j["performance"]["theta_z"]["samples"] = 1; });
  expect_only(problems, "/performance/theta_z/samples", "one sample needs min == max (here min 0, max 70)");
}

TEST(CellLoader, RangeMinAboveMax) {
  expect_only(load_modified([](json& j) { j["performance"]["acc_y"]["min"] = 1.0; }),
              "/performance/acc_y/min", "must be <= max (0.7)");
}

TEST(CellLoader, RangeSamplesNotWhole) {
  expect_only(load_modified([](json& j) { j["performance"]["y"]["samples"] = 2.5; }),
              "/performance/y/samples", "must be a whole number");
}

TEST(CellLoader, AbsurdLength) {
  const auto problems = load_modified([](json& j) { j["building"]["size"][0] = 22000; });
  expect_only(problems, "/building/size/0", "must be at most 10000 m");
}

TEST(CellLoader, AbsurdMass) {
  expect_only(load_modified([](json& j) { j["platform"]["mass"] = 2e9; }), "/platform/mass",
              "must be at most 1e7 kg");
}

TEST(CellLoader, MoreCablesThanTheComputeLimit) {
  const auto problems = load_modified([](json& j) {
    // Nine more bases with one exit point each: 17 cables, every other check satisfied.
    for (int k = 0; k < 9; ++k) {
      const std::string id = "extra-" + std::to_string(k);
      j["bases"].push_back({{"id", id},
                            {"crane", "crane-a"},
                            {"position", 10.0},
                            {"travel_min", 10.0},
                            {"travel_max", 10.0},
                            {"exit_points", {{{"id", id + "-exit"}, {"offset", {0, 0, 0}}}}}});
      j["cables"].push_back(
          {{"id", "cable-" + id}, {"exit_point", id + "-exit"}, {"anchor", "B1"}, {"type", "steel-7.5"}});
    }
  });
  expect_only(problems, "/cables", "must hold 1 to 16 cables");
  EXPECT_EQ(problems[0].value, "17 cables");
}

TEST(CellLoader, NoCables) {
  expect_only(load_modified([](json& j) { j["cables"] = json::array(); }), "/cables",
              "must hold 1 to 16 cables");
}

TEST(CellLoader, ZeroRailDirection) {
  expect_only(load_modified([](json& j) {
                j["cranes"][0]["rail_direction"] = {0, 0, 0};
              }),
              "/cranes/0/rail_direction", "must be a non-zero direction");
}

TEST(CellLoader, RailNotOrthogonalToBridge) {
  expect_only(load_modified([](json& j) {
                j["cranes"][1]["rail_direction"] = {1, 1, 0};
              }),
              "/cranes/1/rail_direction", "must be orthogonal to bridge_direction");
}

TEST(CellLoader, DirectionsAreNormalisedOnLoad) {
  json j = paper_json();
  j["cranes"][0]["bridge_direction"] = {3, 0, 0};
  const auto loaded = cell_from_json_text(j.dump());
  ASSERT_TRUE(loaded.ok()) << listing(loaded.problems);
  EXPECT_EQ(loaded.value->cranes[0].bridge_direction, Vec3::UnitX());
  // A direction whose squares overflow still has a length: normalised, not "length inf".
  j["cranes"][0]["bridge_direction"] = {1e300, 0, 0};
  j["cranes"][1]["bridge_direction"] = {1e308, 0, 0};
  const auto huge = cell_from_json_text(j.dump());
  ASSERT_TRUE(huge.ok()) << listing(huge.problems);
  EXPECT_EQ(huge.value->cranes[0].bridge_direction, Vec3::UnitX());
  EXPECT_LT((huge.value->cranes[1].bridge_direction - Vec3::UnitX()).norm(), 1e-15);
}

TEST(CellLoader, TrajectoryWithOneViaPoint) {
  const auto problems = load_modified([](json& j) {
    auto& via = j["trajectories"][0]["via_points"];
    via.erase(via.begin() + 1, via.end());
  });
  expect_only(problems, "/trajectories/0/via_points", "must hold at least 2 via points");
}

TEST(CellLoader, AnAngleBeyondAnyTurnIsRefusedInDegrees) {
  // 1e308 degrees is finite: it is named as typed, not as the inf a careless conversion makes.
  const auto huge = load_modified([](json& j) { j["performance"]["theta_z"]["max"] = 1e308; });
  expect_only(huge, "/performance/theta_z/max", "must be at most 1e+05 degrees in size");
  EXPECT_EQ(huge[0].value, "1e+308");
  const auto turns = load_modified([](json& j) { j["trajectories"][0]["via_points"][1][5] = -2e5; });
  expect_only(turns, "/trajectories/0/via_points/1/5", "must be at most 1e+05 degrees in size");
  EXPECT_EQ(turns[0].value, "-2e+05");
  // Many turns are fine.
  json j = paper_json();
  j["trajectories"][0]["via_points"][1][5] = 7200.0;
  EXPECT_TRUE(cell_from_json_text(j.dump()).ok());
}

TEST(CellLoader, TrajectoryTimesAndMovesAPlannerCanUse) {
  // A time to maximum velocity of 1e-300 s (a velocity limit of nothing) and a smoothing time
  // beyond it are refused by the loader, as the planner would.
  auto problems = load_modified([](json& j) {
    j["trajectories"][0]["time_to_max_velocity"] = 1e-300;
    j["trajectories"][0]["sample_time"] = 1e7;
  });
  ASSERT_EQ(problems.size(), 2U) << listing(problems);
  EXPECT_EQ(problems[0].to_string(),
            "/trajectories/0/time_to_max_velocity: 1e-300 — must be between 1e-06 and 1e+06 s");
  EXPECT_EQ(problems[1].to_string(),
            "/trajectories/0/sample_time: 1e+07 — must be between 1e-06 and 1e+06 s");
  expect_only(load_modified([](json& j) { j["trajectories"][0]["smoothing_time"] = 1e300; }),
              "/trajectories/0/smoothing_time", "must not exceed the time to maximum velocity (0.5 s)");
  // A move of 1e-12 m, or of a denormal, would be planned in no time: equal coordinates are meant.
  problems = load_modified([](json& j) {
    auto& via = j["trajectories"][0]["via_points"];
    via[1] = via[0];
    via[1][0] = via[0][0].get<double>() + 1e-12;
    via[2] = via[1];
    via[2][4] = via[1][4].get<double>() + 1e-310;
  });
  // Via point 3 is back at the old angle: a move of 1e-310 degrees too.
  ASSERT_EQ(problems.size(), 3U) << listing(problems);
  EXPECT_EQ(problems[2].pointer, "/trajectories/0/via_points/3/4");
  EXPECT_EQ(problems[0].pointer, "/trajectories/0/via_points/1/0");
  EXPECT_NE(problems[0].message.find("moves 1e-12 m from via point 0: a move must be 0 or at least 1e-09 m"),
            std::string::npos)
      << problems[0].message;
  EXPECT_EQ(problems[1].pointer, "/trajectories/0/via_points/2/4");
  EXPECT_NE(
      problems[1].message.find("degrees from via point 1: a move must be 0 or at least 5.73e-08 degrees"),
      std::string::npos)
      << problems[1].message;
}

TEST(CellLoader, ViaPointWithFiveCoordinates) {
  expect_only(load_modified([](json& j) {
                j["trajectories"][0]["via_points"][2] = {0, -2, 2.5, 0, -5};
              }),
              "/trajectories/0/via_points/2", "must be an array of 6 numbers");
}

TEST(CellLoader, PerformanceSetTooLarge) {
  const auto problems = load_modified([](json& j) {
    j["performance"]["x"]["samples"] = 1000;
    j["performance"]["y"]["samples"] = 1000;
  });
  // 1000 · 1000 · 2 · 1 · 2 · 4 = 1.6e7 poses, 2⁶ = 64 motions: 1.024e9 cases; at 2 µs a pose
  // and 40 ns a case, 32 s + 41 s per check.
  expect_only(problems, "/performance", "is too large: at most 5e7 cases");
  EXPECT_EQ(problems[0].value, "1024000000 cases");
  EXPECT_NE(
      problems[0].message.find("has 16000000 poses x 64 motions and would take about 73 s per feasibility "
                               "check (about 2 µs a pose and 40 ns a case on one core)"),
      std::string::npos)
      << problems[0].message;
  // Ten times more: the estimate is in minutes.
  const auto minutes = load_modified([](json& j) {
    j["performance"]["x"]["samples"] = 10000;
    j["performance"]["y"]["samples"] = 1000;
  });
  ASSERT_EQ(minutes.size(), 1U) << listing(minutes);
  EXPECT_NE(minutes[0].message.find("would take about 12 min per feasibility check"), std::string::npos)
      << minutes[0].message;
}

TEST(CellLoader, PerformanceSetWithTooManyPosesOrMotions) {
  // 1.44e6 poses of one motion each: few cases, but each pose costs a W and an interference check.
  const auto poses = load_modified([](json& j) {
    j["performance"]["x"]["samples"] = 300;
    j["performance"]["y"]["samples"] = 300;
    for (const char* a : {"acc_x", "acc_y", "acc_z", "alpha_x", "alpha_y", "alpha_z"})
      j["performance"][a] = {{"min", 0.0}, {"max", 0.0}, {"samples", 1}};
  });
  expect_only(poses, "/performance", "1e6 poses (of the position and orientation samples)");
  EXPECT_EQ(poses[0].value, "1440000 poses");
  EXPECT_NE(poses[0].message.find("has 1440000 poses x 1 motions and would take about 3 s"),
            std::string::npos)
      << poses[0].message;
  // 1.77e6 motions (11 samples of each acceleration) at one pose: the motions alone fill 200 MB.
  const auto motions = load_modified([](json& j) {
    for (const char* p : {"x", "y", "z", "theta_y", "theta_z"})
      j["performance"][p] = {{"min", 0.0}, {"max", 0.0}, {"samples", 1}};
    for (const char* a : {"acc_x", "acc_y", "acc_z", "alpha_x", "alpha_y", "alpha_z"})
      j["performance"][a]["samples"] = 11;
  });
  ASSERT_EQ(motions.size(), 1U) << listing(motions);
  EXPECT_EQ(motions[0].value, "1771561 motions");
  // At the limits themselves, a set is accepted: 1e6 poses of one motion, one pose of 1e6 motions.
  json at_pose_limit = paper_json();
  at_pose_limit["performance"]["x"]["samples"] = 250;
  at_pose_limit["performance"]["y"]["samples"] = 250;
  for (const char* a : {"acc_x", "acc_y", "acc_z", "alpha_x", "alpha_y", "alpha_z"})
    at_pose_limit["performance"][a] = {{"min", 0.0}, {"max", 0.0}, {"samples", 1}};
  const auto pose_limit = cell_from_json_text(at_pose_limit.dump());
  EXPECT_TRUE(pose_limit.ok()) << listing(pose_limit.problems);
  json at_motion_limit = paper_json();
  for (const char* p : {"x", "y", "z", "theta_y", "theta_z"})
    at_motion_limit["performance"][p] = {{"min", 0.0}, {"max", 0.0}, {"samples", 1}};
  for (const char* a : {"acc_x", "acc_y", "acc_z", "alpha_x", "alpha_y", "alpha_z"})
    at_motion_limit["performance"][a]["samples"] = 10;
  const auto motion_limit = cell_from_json_text(at_motion_limit.dump());
  EXPECT_TRUE(motion_limit.ok()) << listing(motion_limit.problems);
}

TEST(CellLoader, InertiaNotPositiveDefinite) {
  expect_only(load_modified([](json& j) { j["platform"]["inertia"][1][1] = -5.0; }), "/platform/inertia",
              "must be positive definite");
}

TEST(CellLoader, InertiaNotSymmetric) {
  expect_only(load_modified([](json& j) { j["platform"]["inertia"][0][1] = 10.0; }), "/platform/inertia",
              "must be symmetric");
}

TEST(CellLoader, InertiaRowsOfWrongLength) {
  expect_only(load_modified([](json& j) {
                j["platform"]["inertia"][2] = {0, 0};
              }),
              "/platform/inertia/2", "must be an array of 3 numbers");
}

TEST(CellLoader, PlatformShapeCannotBeACylinder) {
  expect_only(load_modified([](json& j) {
                j["platform"]["shape"] = {{"type", "cylinder"}, {"radius", 1}};
              }),
              "/platform/shape/type", "must be one of \"box\", \"mesh\"");
}

TEST(CellLoader, UnknownCableModel) {
  expect_only(load_modified([](json& j) { j["analysis"]["cable_model"] = "elastic"; }),
              "/analysis/cable_model", "must be one of \"straight\", \"hefty\", \"catenary\"");
}

TEST(CellLoader, EveryProblemIsReportedNotOnlyTheFirst) {
  const auto problems = load_modified([](json& j) {
    j["platform"]["mass"] = -1;
    j["cable_types"][0]["tension_min"] = 50000;
    j["cables"][7]["anchor"] = "B0";
    j["performance"]["z"]["samples"] = "two";
    j["bases"][0]["exit_point"] = {};  // typo of exit_points
  });
  EXPECT_EQ(problems.size(), 5U) << listing(problems);
  expect_has(problems, "/platform/mass", "must be > 0");
  expect_has(problems, "/cable_types/0/tension_min", "must be < tension_max");
  expect_has(problems, "/cables/7/anchor", "must be the id of an anchor");
  expect_has(problems, "/performance/z/samples", "must be a number, not a string");
  expect_has(problems, "/bases/0/exit_point", "did you mean \"exit_points\"?");
}

TEST(CellLoader, ParseProblemsAreNotRepeatedBySemanticChecks) {
  // A missing mass is one problem, not also "mass must be > 0" for the default.
  const auto problems = load_modified([](json& j) { j["platform"].erase("mass"); });
  expect_only(problems, "/platform/mass", "missing required field");
}

TEST(CellLoader, MissingFileNamesTheFile) {
  const auto loaded = load_cell("/nonexistent/cell.json");
  EXPECT_FALSE(loaded.value.has_value());
  ASSERT_EQ(loaded.problems.size(), 1U);
  EXPECT_EQ(loaded.problems[0].value, "/nonexistent/cell.json");
  EXPECT_NE(loaded.problems[0].message.find("cannot read the cell file: No such file or directory"),
            std::string::npos);
}

TEST(CellLoader, DirectoryInsteadOfAFile) {
  const auto loaded = load_cell(std::filesystem::temp_directory_path());
  ASSERT_EQ(loaded.problems.size(), 1U);
  EXPECT_NE(loaded.problems[0].message.find("is a directory"), std::string::npos);
}

TEST(CellLoader, BadFilesInTestDataEachHaveOneProblem) {
  // The files the command-line tests use: one problem each, named in the file name.
  const std::filesystem::path dir = std::filesystem::path(CABLECELL_TEST_DATA_DIR) / "bad";
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"absurd-length.json", "/building/size/0"},
      {"corrupt-mesh.json", "/building/obstacles/0/shape/path"},
      {"duplicate-id.json", "/cables/6/id"},
      {"exit-point-below-platform.json", "/bases/3/exit_points/1/offset"},
      {"missing-field.json", "/cables/5/anchor"},
      {"missing-mesh.json", "/building/obstacles/0/shape/path"},
      {"nan-as-string.json", "/platform/center_of_mass/2"},
      {"negative-mass.json", "/platform/mass"},
      {"not-finite.json", "/platform/mass"},
      {"not-json.json", ""},
      {"performance-set-too-large.json", "/performance"},
      {"tension-min-above-max.json", "/cable_types/0/tension_min"},
      {"truncated.json", ""},
      {"unknown-anchor.json", "/cables/2/anchor"},
      {"unknown-crane.json", "/bases/2/crane"},
      {"wrong-type.json", "/cable_types/0/diameter"},
      {"zero-diameter.json", "/cable_types/0/diameter"},
  };
  for (const auto& [file, pointer] : expected) {
    const auto loaded = load_cell(dir / file);
    ASSERT_EQ(loaded.problems.size(), 1U) << file << listing(loaded.problems);
    EXPECT_EQ(loaded.problems[0].pointer, pointer) << file;
  }
}

}  // namespace
}  // namespace cablecell::model
