// validate() on in-memory cells, as an editor calls it before applying a change.
#include "cablecell/model/validation.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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
