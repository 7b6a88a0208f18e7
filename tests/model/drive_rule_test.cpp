// SPDX-License-Identifier: GPL-3.0-or-later
// Where bases, cranes and exit points are for a configuration r (docs/paper-cell.md).
#include "cablecell/model/drive_rule.hpp"

#include "paper_cell.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace cablecell::model {
namespace {

TEST(DriveRule, ADriveSetsTheCoordinateFromItsOriginInItsDirection) {
  EXPECT_EQ(drive_coordinate(Drive{Drive::Target::Base, "b", 22.0, -1.0}, 3.0), 19.0);
  EXPECT_EQ(drive_coordinate(Drive{Drive::Target::Crane, "c", 0.0, 1.0}, 2.5), 2.5);
}

TEST(DriveRule, FindsTheParameterThatDrivesAPart) {
  const Cell c = testing::paper_cell(true);
  const auto base = find_drive(c, Drive::Target::Base, c.bases[2].id);
  ASSERT_TRUE(base.has_value());
  EXPECT_EQ(base->parameter, 2U);
  EXPECT_EQ(base->drive->id, c.bases[2].id);
  const auto crane = find_drive(c, Drive::Target::Crane, "crane-b");
  ASSERT_TRUE(crane.has_value());
  EXPECT_EQ(crane->parameter, 5U);
  EXPECT_FALSE(find_drive(c, Drive::Target::Crane, c.bases[0].id).has_value());  // a base id, not a crane
  EXPECT_FALSE(find_drive(testing::paper_cell(), Drive::Target::Crane, "crane-a").has_value());
}

TEST(DriveRule, ExitPointsFollowTheirBaseAndCrane) {
  const Cell c = testing::paper_cell(true);
  const std::vector<double> r{1, 2, 3, 4, 0.5, 1.5};
  // Base 3 rides crane B (y = 6, driven by r6 in -y) and is driven by r3 from x = 11 in -x.
  const MobileBase& b3 = c.bases[2];
  EXPECT_EQ(base_bridge_position(c, b3, r), 22.0 - 3.0);
  EXPECT_EQ(crane_rail_position(c, c.cranes[1], r), -1.5);
  const Vec3 reference = base_reference_point(c, b3, r);
  EXPECT_NEAR((reference - Vec3(-11 + 19, 6 - 1.5, 6.3)).norm(), 0, 1e-12) << reference.transpose();
  const Vec3 outer = exit_point_position(c, b3, b3.exit_points[0], r);
  EXPECT_NEAR((outer - Vec3(11 - 3, 6 - 1.5, 6.3)).norm(), 0, 1e-12) << outer.transpose();
  // Affine in r: the rates are the drives' directions along the bridge and the rails.
  const ExitPointMotion motion = exit_point_motion(c, b3, b3.exit_points[0]);
  ASSERT_EQ(motion.rate.size(), 6U);
  EXPECT_EQ(motion.rate[2], Vec3(-1, 0, 0));
  EXPECT_EQ(motion.rate[5], Vec3(0, -1, 0));
  EXPECT_EQ(motion.rate[0], Vec3::Zero());
  EXPECT_EQ(motion.at(r), outer);
}

TEST(DriveRule, AFixedPartStaysAtItsFixedValue) {
  Cell c = testing::paper_cell();
  c.bases[0].position = 4.0;
  c.parameters[0].drives.clear();
  const std::vector<double> r{1, 2, 3, 4};
  EXPECT_EQ(base_bridge_position(c, c.bases[0], r), 4.0);
  EXPECT_EQ(crane_rail_position(c, c.cranes[0], r), c.cranes[0].rail_position);
  EXPECT_EQ(bridge_start(c.cranes[0], 2.0), c.cranes[0].bridge_origin + Vec3(0, 2, 0));
}

TEST(DriveRule, AConfigurationOfTheWrongLengthIsRefused) {
  const Cell c = testing::paper_cell();
  const MobileBase& b = c.bases[0];
  for (const std::vector<double>& r : {std::vector<double>{1, 2, 3}, std::vector<double>{1, 2, 3, 4, 5}}) {
    EXPECT_THROW((void)exit_point_position(c, b, b.exit_points[0], r), std::invalid_argument);
    EXPECT_THROW((void)base_bridge_position(c, b, r), std::invalid_argument);
    EXPECT_THROW((void)crane_rail_position(c, c.cranes[0], r), std::invalid_argument);
  }
  try {
    require_parameter_count(3, 4);
    ADD_FAILURE() << "not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "exit points: r has 3 values, the cell has 4 parameters");
  }
}

TEST(DriveRule, ABaseOnAnUnknownCraneIsRefused) {
  Cell c = testing::paper_cell();
  c.bases[0].crane = "gone";
  EXPECT_THROW((void)exit_point_motion(c, c.bases[0], c.bases[0].exit_points[0]), std::invalid_argument);
}

}  // namespace
}  // namespace cablecell::model
