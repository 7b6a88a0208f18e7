// SPDX-License-Identifier: GPL-3.0-or-later
// validate() on in-memory cells, as an editor calls it before applying a change.
#include "cablecell/model/validation.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace cablecell::model {
namespace {

std::string listing(const Problems& problems) {
  std::string s;
  for (const auto& p : problems) s += "\n  " + p.to_string();
  return s;
}

void expect_only(const Problems& problems, const std::string& pointer, const std::string& message_part) {
  ASSERT_EQ(problems.size(), 1U) << listing(problems);
  EXPECT_EQ(problems[0].pointer, pointer);
  EXPECT_NE(problems[0].message.find(message_part), std::string::npos) << listing(problems);
}

TEST(Validation, NanInMemoryIsCaught) {
  Cell c = testing::paper_cell();
  c.platform.mass = std::numeric_limits<double>::quiet_NaN();
  const auto problems = validate(c);
  expect_only(problems, "/platform/mass", "must be a finite number");
  EXPECT_EQ(problems[0].value, "NaN");
}

TEST(Validation, MoreParametersThanTheComputeLibraryHoldsAreRefused) {
  Cell c = testing::paper_cell();
  // Seventeen copies of the first parameter: the count is refused on its own pointer (the
  // copies' duplicate ids and drives are refused too).
  while (c.parameters.size() < 17) {
    c.parameters.push_back(c.parameters.front());
    c.parameters.back().id = "extra-" + std::to_string(c.parameters.size());
  }
  const auto problems = validate(c);
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems.front().pointer, "/parameters");
  EXPECT_EQ(problems.front().value, "17 parameters");
  EXPECT_EQ(problems.front().message, "must hold at most 16 parameters");
}

TEST(Validation, InfiniteAngleIsReportedInDegreesTerms) {
  Cell c = testing::paper_cell();
  c.trajectories[0].via_points[2][4] = std::numeric_limits<double>::infinity();
  expect_only(validate(c), "/trajectories/0/via_points/2/4", "must be a finite number (degrees)");
}

TEST(Validation, NonUnitDirectionInMemory) {
  Cell c = testing::paper_cell();
  c.cranes[1].bridge_direction = Vec3(2, 0, 0);  // the loader normalises; an editor must too
  expect_only(validate(c), "/cranes/1/bridge_direction", "must be a unit vector (length 2)");
}

TEST(Validation, AngleRangeProblemsShowDegrees) {
  Cell c = testing::paper_cell();
  std::swap(c.performance.theta_y.min, c.performance.theta_y.max);
  const auto problems = validate(c);
  expect_only(problems, "/performance/theta_y/min", "must be <= max (-5)");
  EXPECT_EQ(problems[0].value, "0");
}

TEST(Validation, CaseCountDoesNotOverflow) {
  Cell c = testing::paper_cell();
  for (Range* r : {&c.performance.x, &c.performance.y, &c.performance.z, &c.performance.acc_x}) {
    r->samples = 2000000000;
  }
  const auto problems = validate(c);
  expect_only(problems, "/performance", "is too large");
  EXPECT_EQ(problems[0].value, "4.096e+39 cases");
}

TEST(Validation, FixedBasePositionOutsideItsTravel) {
  Cell c = testing::paper_cell();
  c.bases[2].position = 13;
  expect_only(validate(c), "/bases/2/position", "must lie within the travel [14, 22] m");
}

TEST(Validation, TravelBeyondTheBridge) {
  Cell c = testing::paper_cell();
  c.bases[1].travel_max = 23;
  expect_only(validate(c), "/bases/1/travel_max", "must be <= the bridge length of crane-a (22 m)");
}

TEST(Validation, ParameterWithoutDrives) {
  Cell c = testing::paper_cell();
  c.parameters[0].drives.clear();
  expect_only(validate(c), "/parameters/0/drives", "must hold at least one drive");
}

TEST(Validation, PlatformWithoutAnchors) {
  Cell c = testing::paper_cell();
  c.platform.anchors.clear();
  c.cables.resize(1);
  const auto problems = validate(c);
  ASSERT_EQ(problems.size(), 2U) << listing(problems);
  EXPECT_EQ(problems[0].pointer, "/platform/anchors");
  EXPECT_EQ(problems[1].pointer, "/cables/0/anchor");
}

// The building's box (x -11..11, y -8..6, z -0.1..6.3 on the paper cell) holds the workspace,
// the via points and at least part of every obstacle.
TEST(Validation, WorkspaceOutsideTheBuilding) {
  Cell c = testing::paper_cell();
  c.performance.x.max = 11.5;
  expect_only(validate(c), "/performance/x", "must lie inside the building (x from -11 to 11 m)");
  c = testing::paper_cell();
  c.performance.z.min = -0.2;
  expect_only(validate(c), "/performance/z", "must lie inside the building (z from -0.1 to 6.3 m)");
  c = testing::paper_cell();
  c.trajectories[0].via_points[1][1] = -8.5;
  expect_only(validate(c), "/trajectories/0/via_points/1/1",
              "must lie inside the building (y from -8 to 6 m)");
  EXPECT_EQ(validate(c)[0].value, "-8.5 m");
  // A smaller building then leaves the paper cell's workspace (x from -4 to 4) outside.
  c = testing::paper_cell();
  c.building.min_corner.x() = -3;
  c.building.size.x() = 14;
  const Problems problems = validate(c);
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems[0].pointer, "/performance/x") << listing(problems);
}

TEST(Validation, ObstacleWhollyOutsideTheBuilding) {
  Cell c = testing::paper_cell();
  Obstacle o;
  o.id = "press";
  BoxShape box;
  box.center = Vec3(0, 0, 1);
  box.size = Vec3(2, 2, 2);
  o.shape = box;
  c.building.obstacles.push_back(o);
  EXPECT_TRUE(validate(c).empty()) << listing(validate(c));
  // Millimetres typed for metres: 1000 m away.
  std::get<BoxShape>(c.building.obstacles[0].shape).center = Vec3(1000, 0, 1);
  expect_only(validate(c), "/building/obstacles/0/shape/center", "wholly outside the building");
  // Running into a wall is a fair model: half of it is inside.
  std::get<BoxShape>(c.building.obstacles[0].shape).center = Vec3(11, 0, 1);
  EXPECT_TRUE(validate(c).empty()) << listing(validate(c));
  // Centre outside, but a long beam turned by 45° about z reaches in.
  BoxShape beam;
  beam.center = Vec3(12.5, 0, 1);
  beam.size = Vec3(6, 0.2, 0.2);
  beam.rotation = Vec3(0, 0, std::numbers::pi / 4);  // reaches x = 12.5 - 2.19 = 10.3
  c.building.obstacles[0].shape = beam;
  EXPECT_TRUE(validate(c).empty()) << listing(validate(c));
  beam.rotation = Vec3::Zero();
  beam.center.x() = 14.5;  // from 11.5 to 17.5
  c.building.obstacles[0].shape = beam;
  expect_only(validate(c), "/building/obstacles/0/shape/center",
              "reaches from [11.5, -0.1, 0.9] to [17.5, 0.1, 1.1] m");
  // A cylinder above the roof, and one lying down that reaches under it.
  CylinderShape post;
  post.center = Vec3(0, 0, 7.0);
  post.radius = 0.3;
  post.height = 1.0;  // z 6.5 .. 7.5, above the roof at 6.3
  c.building.obstacles[0].shape = post;
  expect_only(validate(c), "/building/obstacles/0/shape/center", "wholly outside the building");
  post.rotation = Vec3(std::numbers::pi / 2, 0, 0);  // axis along y: z 6.7 .. 7.3
  c.building.obstacles[0].shape = post;
  expect_only(validate(c), "/building/obstacles/0/shape/center", "wholly outside the building");
  post.height = 3.0;
  post.center.z() = 6.5;  // lying at z 6.2 .. 6.8: partly inside
  c.building.obstacles[0].shape = post;
  EXPECT_TRUE(validate(c).empty()) << listing(validate(c));
}

TEST(Validation, AnalysisSettings) {
  Cell c = testing::paper_cell();
  c.analysis.online_step = 0;
  c.analysis.online_iterations = 0;
  c.analysis.cable_clearance = -0.1;
  const auto problems = validate(c);
  ASSERT_EQ(problems.size(), 3U) << listing(problems);
  EXPECT_EQ(problems[0].pointer, "/analysis/online_step");
  EXPECT_EQ(problems[1].pointer, "/analysis/online_iterations");
  EXPECT_EQ(problems[2].pointer, "/analysis/cable_clearance");
  EXPECT_NE(problems[2].message.find(">= 0"), std::string::npos);
}

}  // namespace
}  // namespace cablecell::model
