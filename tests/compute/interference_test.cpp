// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/interference.hpp"

#include "cablecell/compute/rotation.hpp"
#include "paper_cell.hpp"
#include "performance_poses.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>
#include <vector>

namespace cablecell::compute {
namespace {

using testing::deg;
namespace fs = std::filesystem;

const fs::path kMeshes = fs::path(CABLECELL_TEST_DATA_DIR) / "meshes";
constexpr double kCableRadius = 0.0075 / 2;

// ---------------------------------------------------------------- FCL references

fcl::Transform3d segment_pose(const Vec3& p0, const Vec3& p1) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  const Vec3 axis = p1 - p0;
  if (axis.norm() > 0)
    tf.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis.normalized()).toRotationMatrix();
  tf.translation() = 0.5 * (p0 + p1);
  return tf;
}

fcl::Transform3d placed(const Mat3& rotation, const Vec3& translation) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = rotation;
  tf.translation() = translation;
  return tf;
}

// FCL's distance, with overlaps (reported negative) as 0.
double fcl_distance(const fcl::CollisionGeometryd& a, const fcl::Transform3d& ta,
                    const fcl::CollisionGeometryd& b, const fcl::Transform3d& tb) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(&a, ta, &b, tb, request, result);
  return std::max(0.0, result.min_distance);
}

double fcl_segment_segment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const fcl::Capsuled a(0.0, (p1 - p0).norm()), b(0.0, (q1 - q0).norm());
  return fcl_distance(a, segment_pose(p0, p1), b, segment_pose(q0, q1));
}

double fcl_segment_box(const Vec3& p0, const Vec3& p1, const Vec3& center, const Vec3& half,
                       const Mat3& rot) {
  const fcl::Capsuled a(0.0, (p1 - p0).norm());
  const fcl::Boxd box(2.0 * half);
  return fcl_distance(a, segment_pose(p0, p1), box, placed(rot, center));
}

bool fcl_segment_hits_box(const Vec3& p0, const Vec3& p1, const Vec3& center, const Vec3& half,
                          const Mat3& rot) {
  const fcl::Capsuled a(1e-9, (p1 - p0).norm());
  const fcl::Boxd box(2.0 * half);
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&a, segment_pose(p0, p1), &box, placed(rot, center), request, result);
  return result.isCollision();
}

double point_box_distance(const Vec3& p, const Vec3& center, const Vec3& half, const Mat3& rot) {
  return ((rot.transpose() * (p - center)).cwiseAbs() - half).cwiseMax(0.0).norm();
}

// The distance along the segment is convex in t: golden-section search to ~1e-13 in t.
double golden_segment_box(const Vec3& p0, const Vec3& p1, const Vec3& center, const Vec3& half,
                          const Mat3& rot) {
  auto f = [&](double t) { return point_box_distance(p0 + t * (p1 - p0), center, half, rot); };
  const double g = (std::sqrt(5.0) - 1) / 2;
  double a = 0, b = 1;
  while (b - a > 1e-13) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (f(c) < f(d)) {
      b = d;
    } else {
      a = c;
    }
  }
  return std::min({f(0), f(1), f(0.5 * (a + b))});
}

Vec3 random_point(std::mt19937& rng, double extent) {
  std::uniform_real_distribution<double> u(-extent, extent);
  return {u(rng), u(rng), u(rng)};
}

Mat3 random_rotation(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  return rotation_matrix(Vec3(angle(rng), angle(rng), angle(rng)));
}

// ---------------------------------------------------------------- closed forms

TEST(SegmentSegmentDistance, KnownAnswers) {
  Vec3 on_p, on_q;
  // Perpendicular, crossing over each other 1 m apart.
  EXPECT_DOUBLE_EQ(segment_segment_distance(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0.5, -1, 1), Vec3(0.5, 1, 1),
                                            &on_p, &on_q),
                   1.0);
  EXPECT_TRUE(on_p.isApprox(Vec3(0.5, 0, 0)));
  EXPECT_TRUE(on_q.isApprox(Vec3(0.5, 0, 1)));
  // Crossing exactly.
  EXPECT_NEAR(segment_segment_distance(Vec3(0, 0, 0), Vec3(2, 2, 0), Vec3(0, 2, 0), Vec3(2, 0, 0), &on_p),
              0.0, 1e-15);
  EXPECT_TRUE(on_p.isApprox(Vec3(1, 1, 0)));
  // Parallel and overlapping: the distance between the lines.
  EXPECT_NEAR(segment_segment_distance(Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(1, 3, 0), Vec3(6, 3, 0)), 3.0,
              1e-15);
  // Collinear and apart: end to end.
  EXPECT_NEAR(segment_segment_distance(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(3, 0, 0), Vec3(5, 0, 0)), 2.0,
              1e-15);
  // Closest at an end of one and inside the other.
  EXPECT_NEAR(segment_segment_distance(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, -1, 0), Vec3(2, 1, 0)), 1.0,
              1e-15);
  // Degenerate: a point and a segment, two points.
  EXPECT_NEAR(segment_segment_distance(Vec3(0, 1, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(1, 0, 0)), 1.0,
              1e-15);
  EXPECT_NEAR(segment_segment_distance(Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(3, 4, 0), Vec3(3, 4, 0)), 5.0,
              1e-15);
}

TEST(SegmentSegmentDistance, AgreesWithFclOnRandomCases) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> unit(0, 1);
  double worst = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Vec3 p0 = random_point(rng, 5), p1 = random_point(rng, 5);
    Vec3 q0 = random_point(rng, 5), q1 = random_point(rng, 5);
    if (trial % 4 == 1) q1 = q0 + (p1 - p0) * (0.2 + unit(rng)) + random_point(rng, 1e-4);  // nearly parallel
    if (trial % 4 == 2) q1 = q0 + random_point(rng, 1e-3);                                  // very short
    if (trial % 8 == 3) q0 = p0 + unit(rng) * (p1 - p0) + random_point(rng, 0.01);  // close, often crossing
    Vec3 on_p, on_q;
    const double mine = segment_segment_distance(p0, p1, q0, q1, &on_p, &on_q);
    const double theirs = fcl_segment_segment(p0, p1, q0, q1);
    ASSERT_NEAR(mine, theirs, 1e-6) << "trial " << trial;
    // The closest points lie on their segments and realise the distance.
    EXPECT_NEAR((on_p - on_q).norm(), mine, 1e-12);
    EXPECT_NEAR(segment_segment_distance(on_p, on_p, p0, p1), 0.0, 1e-9);
    EXPECT_NEAR(segment_segment_distance(on_q, on_q, q0, q1), 0.0, 1e-9);
    worst = std::max(worst, std::abs(mine - theirs));
  }
  RecordProperty("worst_difference", std::to_string(worst));
}

TEST(SegmentBoxDistance, KnownAnswers) {
  const Vec3 half(1, 2, 3);
  const Mat3 id = Mat3::Identity();
  Vec3 on;
  // Passing over the top face, 1 m above it.
  EXPECT_NEAR(segment_box_distance(Vec3(-5, 0, 4), Vec3(5, 0, 4), Vec3::Zero(), half, id, &on), 1.0, 1e-15);
  // Skew past an edge: the closest point to the edge x = 1, y = 2 from a line through (2, 3, z).
  EXPECT_NEAR(segment_box_distance(Vec3(2, 3, -10), Vec3(2, 3, 10), Vec3::Zero(), half, id), std::sqrt(2.0),
              1e-15);
  // Through the box, and wholly inside it.
  EXPECT_EQ(segment_box_distance(Vec3(-5, 0, 0), Vec3(5, 0.5, 0.5), Vec3::Zero(), half, id), 0.0);
  EXPECT_EQ(segment_box_distance(Vec3(0.1, 0, 0), Vec3(0.2, 0, 0), Vec3::Zero(), half, id), 0.0);
  // Towards the box, stopping short: the end is closest.
  EXPECT_NEAR(segment_box_distance(Vec3(10, 0, 0), Vec3(4, 0, 0), Vec3::Zero(), half, id, &on), 3.0, 1e-15);
  EXPECT_TRUE(on.isApprox(Vec3(4, 0, 0)));
  // A turned box: 45° about z, corner at x = sqrt(2) on the x axis.
  EXPECT_NEAR(segment_box_distance(Vec3(3, -1, 0), Vec3(3, 1, 0), Vec3::Zero(), Vec3(1, 1, 1),
                                   rotation_matrix(Vec3(0, 0, deg(45)))),
              3.0 - std::sqrt(2.0), 1e-14);
}

TEST(SegmentBoxDistance, AgreesWithFclOnRandomCases) {
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> size(0.05, 2.0);
  int hits = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Vec3 center = random_point(rng, 1);
    const Vec3 half(size(rng), size(rng), size(rng));
    const Mat3 rot = trial % 5 == 0 ? Mat3::Identity() : random_rotation(rng);
    const Vec3 p0 = random_point(rng, 4);
    Vec3 p1 = random_point(rng, 4);
    if (trial % 6 == 1) p1 = p0 + rot.col(trial % 3) * 3.0;  // parallel to a face
    if (trial % 6 == 2) p1 = p0 + random_point(rng, 1e-3);   // very short
    Vec3 on;
    const double mine = segment_box_distance(p0, p1, center, half, rot, &on);
    if (mine == 0) {
      ++hits;
      EXPECT_TRUE(fcl_segment_hits_box(p0, p1, center, half, rot)) << "trial " << trial;
      continue;
    }
    // FCL's GJK stops within its tolerance (relative, up to ~1e-5 here); the exact reference is
    // a golden-section search on the convex point-box distance along the segment.
    ASSERT_NEAR(mine, fcl_segment_box(p0, p1, center, half, rot), 1e-6 + 1e-5 * mine) << "trial " << trial;
    ASSERT_NEAR(mine, golden_segment_box(p0, p1, center, half, rot), 1e-9) << "trial " << trial;
    // The reported point is on the segment and at that distance from the box.
    EXPECT_NEAR(segment_segment_distance(on, on, p0, p1), 0.0, 1e-9);
    EXPECT_NEAR(segment_box_distance(on, on, center, half, rot), mine, 1e-9);
  }
  // Both branches were exercised.
  EXPECT_GT(hits, 300);
  EXPECT_LT(hits, 3700);
}

TEST(BoxBoxDistance, AgreesWithFclOnRandomCases) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> size(0.1, 1.5);
  int overlaps = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const Vec3 ca = random_point(rng, 3), cb = random_point(rng, 3);
    const Vec3 ha(size(rng), size(rng), size(rng)), hb(size(rng), size(rng), size(rng));
    const Mat3 ra = random_rotation(rng), rb = trial % 4 == 0 ? ra : random_rotation(rng);
    const double mine = box_box_distance(ca, ha, ra, cb, hb, rb);
    const fcl::Boxd a(2.0 * ha), b(2.0 * hb);
    const double theirs = fcl_distance(a, placed(ra, ca), b, placed(rb, cb));
    if (mine == 0) ++overlaps;
    ASSERT_NEAR(mine, theirs, 1e-6) << "trial " << trial;
  }
  EXPECT_GT(overlaps, 100);
  // One box wholly inside another.
  EXPECT_EQ(box_box_distance(Vec3::Zero(), Vec3::Constant(0.1), Mat3::Identity(), Vec3::Zero(),
                             Vec3::Constant(2), rotation_matrix(Vec3(0.3, 0.2, 0.1))),
            0.0);
}

// ---------------------------------------------------------------- the checker

Pose pose_of(double x, double y, double z, double theta_y_deg = 0, double theta_z_deg = 0) {
  Pose pose;
  pose.position = Vec3(x, y, z);
  pose.angles = Vec3(0, deg(theta_y_deg), deg(theta_z_deg));
  return pose;
}

ParameterVector uniform_r(double value) { return ParameterVector::Constant(4, value); }

// The chords with cable i's exit point moved (directions and lengths follow).
CableChords with_exit_point(const CableChords& chords, const CellGeometry& geometry, const Pose& pose,
                            int cable, const Vec3& exit_point) {
  CablePoints exits = chords.exit_points;
  exits.col(cable) = exit_point;
  return cable_chords(exits, geometry.anchors(), pose);
}

const Contact* find_contact(const InterferenceResult& result, ContactKind kind, int first, int second) {
  const auto it = std::find_if(result.contacts.begin(), result.contacts.end(), [&](const Contact& c) {
    return c.kind == kind && c.first == first && c.second == second;
  });
  return it == result.contacts.end() ? nullptr : &*it;
}
// The pointer would dangle (AddressSanitizer found two such uses): keep the result in a variable.
const Contact* find_contact(const InterferenceResult&& result, ContactKind kind, int first,
                            int second) = delete;
bool has_contact(const InterferenceResult& result, ContactKind kind, int first, int second) {
  return find_contact(result, kind, first, second) != nullptr;
}

int count_kind(const InterferenceResult& result, ContactKind kind) {
  return static_cast<int>(std::count_if(result.contacts.begin(), result.contacts.end(),
                                        [&](const Contact& c) { return c.kind == kind; }));
}

class PaperCell : public ::testing::Test {
 protected:
  model::Cell cell = testing::paper_cell();
  CellGeometry geometry{cell};
  InterferenceChecker checker{cell, geometry};
};

TEST_F(PaperCell, AnchorsOnBracketsAreNotExempt) {
  // Every anchor sits 0.22..0.30 m outside the cube, so each chord is checked from its anchor.
  for (int i = 0; i < 8; ++i) EXPECT_EQ(checker.anchor_exemption_length(i), 0.0) << "cable " << i;
}

TEST_F(PaperCell, InterferenceFreeAtSmallTravelWithTheFloorAsMargin) {
  for (const double r : {0.0, 2.0}) {
    double margin = std::numeric_limits<double>::infinity();
    for (const Pose& pose : testing::performance_poses(cell)) {
      const auto result = checker.check(cable_chords(geometry, uniform_r(r), pose), pose);
      EXPECT_TRUE(result.free()) << "r = " << r << " at " << pose.position.transpose();
      margin = std::min(margin, result.margin);
    }
    // The tightest spot: a bottom corner tilted 5° down at z = 0, floor at z = -0.1.
    EXPECT_NEAR(margin, 0.1 - std::sin(deg(5)), 1e-12) << "r = " << r;
  }
}

TEST_F(PaperCell, AtFourMetresCableOneGrazesThePlatformAtTwoPoses) {
  // Cable 1 runs from B1 (on the +y side, at the bottom) to base 1 on the y = -8 bridge, so it
  // must pass the cube's -x side; with base 1 four metres in and the platform at x = -4, y = 3
  // (tilted) its chord meets the cube's edge or passes within 52 µm of it.
  std::vector<Pose> failing;
  for (const Pose& pose : testing::performance_poses(cell)) {
    const auto chords = cable_chords(geometry, uniform_r(4), pose);
    const auto result = checker.check(chords, pose);
    if (result.free()) continue;
    failing.push_back(pose);
    ASSERT_EQ(result.contacts.size(), 1U);
    const Contact& c = result.contacts.front();
    EXPECT_EQ(c.kind, ContactKind::CablePlatform);
    EXPECT_EQ(c.first, 0);
    EXPECT_EQ(c.second, -1);
    // FCL measures the same gap between the chord and the cube.
    const Mat3 rot = rotation_matrix(pose.angles);
    const double gap = fcl_segment_box(chords.anchors.col(0), chords.exit_points.col(0),
                                       pose.position + rot * Vec3(0, 0, 1), Vec3::Ones(), rot);
    EXPECT_NEAR(c.clearance, gap - kCableRadius, 1e-6);
    EXPECT_GE(c.clearance + kCableRadius, 0.0);
    EXPECT_LT(c.clearance + kCableRadius, 1e-4);  // through the cube or within 0.1 mm of it
    EXPECT_EQ(result.margin, c.clearance);
  }
  ASSERT_EQ(failing.size(), 2U);
  for (const Pose& pose : failing) {
    EXPECT_EQ(pose.position.x(), -4.0);
    EXPECT_EQ(pose.position.y(), 3.0);
    EXPECT_NEAR(pose.angles.y(), deg(-5), 1e-15);
    EXPECT_EQ(pose.angles.z(), 0.0);
  }
}

TEST_F(PaperCell, AtTheUpperBoundsCablesOneAndFiveCutThePlatform) {
  int failing = 0;
  for (const Pose& pose : testing::performance_poses(cell)) {
    const auto result = checker.check(cable_chords(geometry, uniform_r(8), pose), pose);
    if (result.free()) continue;
    ++failing;
    for (const Contact& c : result.contacts) {
      EXPECT_EQ(c.kind, ContactKind::CablePlatform);
      // The half-turn symmetric pair: cable 1 when the platform is at x = -4, cable 5 at x = +4.
      EXPECT_TRUE(c.first == 0 || c.first == 4) << c.first;
    }
  }
  EXPECT_EQ(failing, 47);
}

TEST_F(PaperCell, CablesCrossWhenThePlatformTurnsFarBeyondThePerformanceSet) {
  // At θz = 130° (the set stops at 70°) cables 2 and 7 come within 1.8 mm of each other.
  const Pose pose = pose_of(-4, -5, 0, 0, 130);
  const auto chords = cable_chords(geometry, uniform_r(0), pose);
  const auto result = checker.check(chords, pose);
  ASSERT_EQ(result.contacts.size(), 1U);
  const Contact& c = result.contacts.front();
  EXPECT_EQ(c.kind, ContactKind::CableCable);
  EXPECT_EQ(c.first, 1);
  EXPECT_EQ(c.second, 6);
  const double fcl = fcl_segment_segment(chords.anchors.col(1), chords.exit_points.col(1),
                                         chords.anchors.col(6), chords.exit_points.col(6));
  EXPECT_NEAR(c.clearance, fcl - 2 * kCableRadius, 1e-6);
  EXPECT_LT(c.clearance, -0.005);
  EXPECT_GT(c.clearance, -2 * kCableRadius);
  // The contact is about 2.5 m up, between the two chords.
  EXPECT_NEAR(c.point.z(), 2.5, 0.05);
}

TEST_F(PaperCell, FirstOnlyStopsAtTheFirstContact) {
  // Make every chord pass through one point: all 28 pairs touch there.
  const Pose pose = pose_of(0, -1, 1);
  auto chords = cable_chords(geometry, uniform_r(4), pose);
  for (int i = 0; i < 8; ++i)
    chords = with_exit_point(chords, geometry, pose, i, 2.0 * Vec3(0, -1, 4.5) - chords.anchors.col(i));
  const auto all = checker.check(chords, pose);
  EXPECT_EQ(count_kind(all, ContactKind::CableCable), 28);
  const auto first = checker.check(chords, pose, true);
  ASSERT_EQ(first.contacts.size(), 1U);
  EXPECT_EQ(first.contacts.front().kind, ContactKind::CableCable);
  EXPECT_FALSE(first.free());
}

TEST_F(PaperCell, TwoCrossingChordsTouchAtTheCrossing) {
  const Pose pose = pose_of(0, -1, 1);
  auto chords = cable_chords(geometry, uniform_r(4), pose);
  // Aim cable 3 (index 2) through a point of cable 1's chord: distance 0.
  const Vec3 on_first = chords.anchors.col(0) + 0.6 * (chords.exit_points.col(0) - chords.anchors.col(0));
  chords = with_exit_point(chords, geometry, pose, 2,
                           chords.anchors.col(2) + 1.5 * (on_first - chords.anchors.col(2)));
  const auto result = checker.check(chords, pose);
  const Contact* c = find_contact(result, ContactKind::CableCable, 0, 2);
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->clearance, -2 * kCableRadius, 1e-12);
  EXPECT_NEAR((c->point - on_first).norm(), 0.0, 1e-9);
  EXPECT_EQ(result.margin, c->clearance);
}

TEST(Interference, CablesSharingAnExitPointOrAnAnchorAreExempt) {
  auto cell = testing::paper_cell();
  const Pose pose = pose_of(0, -1, 1);
  CellGeometry geometry(cell);
  auto chords = cable_chords(geometry, uniform_r(4), pose);
  chords =
      with_exit_point(chords, geometry, pose, 1, chords.exit_points.col(0));  // both chords end at one point
  {
    const InterferenceChecker checker(cell, geometry);
    const auto result = checker.check(chords, pose);
    ASSERT_NE(find_contact(result, ContactKind::CableCable, 0, 1), nullptr);
  }
  cell.cables[1].exit_point = cell.cables[0].exit_point;  // now they really share it
  const InterferenceChecker sharing(cell, CellGeometry(cell));
  EXPECT_FALSE(has_contact(sharing.check(chords, pose), ContactKind::CableCable, 0, 1));
  auto cell2 = testing::paper_cell();
  cell2.cables[1].anchor = cell2.cables[0].anchor;
  const CellGeometry geometry2(cell2);
  const InterferenceChecker sharing_anchor(cell2, geometry2);
  const auto chords2 = cable_chords(geometry2, uniform_r(4), pose);
  EXPECT_TRUE(sharing_anchor.check(chords2, pose).free());
}

TEST_F(PaperCell, ChordThroughThePlatformCentre) {
  const Pose pose = pose_of(1, -2, 1.5, -5, 40);
  auto chords = cable_chords(geometry, uniform_r(4), pose);
  const Vec3 centre = pose.position + rotation_matrix(pose.angles) * Vec3(0, 0, 1);
  chords = with_exit_point(chords, geometry, pose, 3,
                           chords.anchors.col(3) + 3.0 * (centre - chords.anchors.col(3)));
  const auto result = checker.check(chords, pose);
  const Contact* c = find_contact(result, ContactKind::CablePlatform, 3, -1);
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->clearance, -kCableRadius, 1e-15);
}

TEST(Interference, PlatformOutsideTheBuilding) {
  const auto cell = testing::paper_cell();
  const CellGeometry geometry(cell);
  const InterferenceChecker checker(cell, geometry);
  // x = 10.5: the cube's +x face at 11.5, half a metre through the wall at x = 11.
  const Pose pose = pose_of(10.5, 0, 1);
  const auto result = checker.check(cable_chords(geometry, uniform_r(4), pose), pose);
  const Contact* c = find_contact(result, ContactKind::PlatformOutside, -1, -1);
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->clearance, -0.5, 1e-12);
  EXPECT_NEAR(c->point.x(), 11.5, 1e-12);
  // Through the floor: z = -0.3 puts the bottom 0.2 m below z = -0.1.
  const Pose low = pose_of(0, 0, -0.3);
  const auto below = checker.check(cable_chords(geometry, uniform_r(4), low), low);
  const Contact* f = find_contact(below, ContactKind::PlatformOutside, -1, -1);
  ASSERT_NE(f, nullptr);
  EXPECT_NEAR(f->clearance, -0.2, 1e-12);
}

// ---------------------------------------------------------------- obstacles

model::Obstacle box_obstacle(const std::string& id, const Vec3& center, const Vec3& size,
                             const Vec3& rotation = Vec3::Zero()) {
  return model::Obstacle{id, id, model::BoxShape{center, size, rotation}};
}

model::Obstacle cube_mesh_obstacle(const std::string& id, const Vec3& center, double side,
                                   const Vec3& rotation = Vec3::Zero()) {
  // unit_cube.obj spans [0, 1]³: world = R·(side·v) + t, so its centre maps to t + R·(side/2)·1.
  const Vec3 t = center - rotation_matrix(rotation) * Vec3::Constant(0.5 * side);
  return model::Obstacle{id, id, model::MeshShape{(kMeshes / "unit_cube.obj").string(), t, rotation, side}};
}

TEST(Interference, PlatformAgainstABoxObstacle) {
  auto cell = testing::paper_cell();
  // A 1 m crate whose -x face is 0.5 m from the platform's +x face at the test pose.
  cell.building.obstacles = {box_obstacle("crate", Vec3(2.0, -1, 1), Vec3(1, 1, 1))};
  cell.analysis.obstacle_clearance = 0.6;
  const CellGeometry geometry(cell);
  const InterferenceChecker checker(cell, geometry);
  const Pose pose = pose_of(0, -1, 1.2);
  const auto result = checker.check(cable_chords(geometry, uniform_r(4), pose), pose);
  const Contact* c = find_contact(result, ContactKind::PlatformObstacle, -1, 0);
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->clearance, 0.5 - 0.6, 1e-12);
  EXPECT_NEAR(c->point.x(), 1.0, 1e-12);  // on the platform's edge nearest the crate

  // Overlapping by 0.3 m: the clearance carries FCL's penetration depth.
  cell.analysis.obstacle_clearance = 0;
  const InterferenceChecker no_clearance(cell, geometry);
  const Pose into = pose_of(0.8, -1, 1.2);
  const auto overlap = no_clearance.check(cable_chords(geometry, uniform_r(4), into), into);
  const Contact* o = find_contact(overlap, ContactKind::PlatformObstacle, -1, 0);
  ASSERT_NE(o, nullptr);
  EXPECT_NEAR(o->clearance, -0.3, 1e-6);
}

TEST(Interference, PlatformAgainstACylinderObstacle) {
  auto cell = testing::paper_cell();
  // A column of radius 0.5 whose axis is 2 m from the platform's centre: 0.5 m gap.
  model::Obstacle column{"column", "column", model::CylinderShape{Vec3(2, -1, 3), 0.5, 6, Vec3::Zero()}};
  cell.building.obstacles = {column};
  cell.analysis.obstacle_clearance = 1.0;
  const CellGeometry geometry(cell);
  const InterferenceChecker checker(cell, geometry);
  const Pose pose = pose_of(0, -1, 1);
  const auto result = checker.check(cable_chords(geometry, uniform_r(4), pose), pose);
  const Contact* c = find_contact(result, ContactKind::PlatformObstacle, -1, 0);
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->clearance, 0.5 - 1.0, 1e-5);

  cell.analysis.obstacle_clearance = 0;
  const InterferenceChecker tight(cell, geometry);
  EXPECT_FALSE(has_contact(tight.check(cable_chords(geometry, uniform_r(4), pose), pose),
                           ContactKind::PlatformObstacle, -1, 0));
  const Pose into = pose_of(0.7, -1, 1);
  const InterferenceResult inside = tight.check(cable_chords(geometry, uniform_r(4), into), into);
  const Contact* o = find_contact(inside, ContactKind::PlatformObstacle, -1, 0);
  ASSERT_NE(o, nullptr);
  EXPECT_LT(o->clearance, 0.0);
  EXPECT_NEAR(o->clearance, -0.2, 1e-3);
}

TEST(Interference, CableThroughAnObstacleMesh) {
  auto cell = testing::paper_cell();
  const CellGeometry plain_geometry(cell);
  const Pose pose = pose_of(0, -1, 1.25);
  const auto chords = cable_chords(plain_geometry, uniform_r(2), pose);
  // A 0.4 m cube mesh centred on cable 3's chord, 2 m from its anchor.
  const Vec3 on_chord = chords.anchors.col(2) + 2.0 * chords.directions.col(2);
  cell.building.obstacles = {cube_mesh_obstacle("duct", on_chord, 0.4, Vec3(0.2, 0.1, 0.3))};
  const CellGeometry geometry(cell);
  const InterferenceChecker checker(cell, geometry);
  const auto result = checker.check(chords, pose);
  const Contact* c = find_contact(result, ContactKind::CableObstacle, 2, 0);
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->clearance, -kCableRadius, 1e-12);
  EXPECT_LT((c->point - on_chord).norm(), 0.4);
  // No other cable comes near it.
  EXPECT_EQ(count_kind(result, ContactKind::CableObstacle), 1);

  // Moved 0.2 + 0.05 m off the chord (perpendicular to it, along a face normal): a 5 cm gap,
  // reported once the required clearance exceeds it.
  const Vec3 away = chords.directions.col(2).cross(Vec3::UnitZ()).normalized();
  model::Obstacle aligned =
      cube_mesh_obstacle("duct", on_chord + 0.25 * away, 0.4, Vec3(0, 0, std::atan2(away.y(), away.x())));
  cell.building.obstacles = {aligned};
  cell.analysis.obstacle_clearance = 0.1;
  const InterferenceChecker near(cell, CellGeometry(cell));
  const InterferenceResult near_result = near.check(chords, pose);
  const Contact* n = find_contact(near_result, ContactKind::CableObstacle, 2, 0);
  ASSERT_NE(n, nullptr);
  EXPECT_NEAR(n->clearance, 0.05 - 0.1 - kCableRadius, 1e-6);
}

TEST(Interference, MeshObstaclesAgreeWithTheSameBoxes) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> x(-5, 5), y(-6, 4), z(0.5, 4.5), side(0.3, 1.5), angle(-1, 1);
  const auto base = testing::paper_cell();
  int contacts = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Vec3 center(x(rng), y(rng), z(rng));
    const double s = side(rng);
    const Vec3 rotation(angle(rng), angle(rng), angle(rng));
    auto as_box = base;
    auto as_mesh = base;
    // A large clearance turns every pair's distance into a reported contact.
    as_box.analysis.obstacle_clearance = as_mesh.analysis.obstacle_clearance = 8.0;
    as_box.building.obstacles = {box_obstacle("o", center, Vec3::Constant(s), rotation)};
    as_mesh.building.obstacles = {cube_mesh_obstacle("o", center, s, rotation)};
    const CellGeometry geometry(base);
    const InterferenceChecker box_checker(as_box, geometry), mesh_checker(as_mesh, geometry);
    const Pose pose = pose_of(x(rng) * 0.8, y(rng) * 0.8, 1.0, angle(rng) * 5, angle(rng) * 70);
    const auto chords = cable_chords(geometry, uniform_r(3), pose);
    const auto a = box_checker.check(chords, pose), b = mesh_checker.check(chords, pose);
    for (const Contact& ca : a.contacts) {
      if (ca.kind != ContactKind::CableObstacle && ca.kind != ContactKind::PlatformObstacle) continue;
      const Contact* cb = find_contact(b, ca.kind, ca.first, ca.second);
      ASSERT_NE(cb, nullptr) << "trial " << trial;
      // A mesh has no inside for penetration depths: compare only separated pairs.
      if (ca.clearance > -8.0 + 1e-9) {
        EXPECT_NEAR(ca.clearance, cb->clearance, 1e-5) << "trial " << trial << " kind " << to_string(ca.kind);
      }
      ++contacts;
    }
  }
  EXPECT_GT(contacts, 300);
}

TEST(Interference, PlatformInsideAHollowMeshIsFound) {
  // A 6 m cube mesh around the platform: the surfaces never meet, yet the platform is inside it.
  auto cell = testing::paper_cell();
  cell.building.obstacles = {cube_mesh_obstacle("hall", Vec3(0, -1, 2.0), 6.0)};
  const CellGeometry geometry(cell);
  const InterferenceChecker checker(cell, geometry);
  const Pose pose = pose_of(0, -1, 1);
  const auto result = checker.check(cable_chords(geometry, uniform_r(4), pose), pose);
  EXPECT_NE(find_contact(result, ContactKind::PlatformObstacle, -1, 0), nullptr);
}

TEST(Interference, MeshPlatformAgreesWithTheBoxPlatform) {
  auto box_cell = testing::paper_cell();
  auto mesh_cell = box_cell;
  // The 2 m cube [-1, 1]² x [0, 2] as a scaled unit cube.
  mesh_cell.platform.shape =
      model::MeshShape{(kMeshes / "unit_cube.obj").string(), Vec3(-1, -1, 0), Vec3::Zero(), 2.0};
  box_cell.analysis.obstacle_clearance = mesh_cell.analysis.obstacle_clearance = 0.25;
  const CellGeometry geometry(box_cell);
  const InterferenceChecker box_checker(box_cell, geometry), mesh_checker(mesh_cell, geometry);
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(box_checker.anchor_exemption_length(i), mesh_checker.anchor_exemption_length(i), 1e-12);
  }
  int compared = 0;
  for (const double r : {4.0, 8.0}) {
    for (const Pose& pose : testing::performance_poses(box_cell)) {
      const auto chords = cable_chords(geometry, uniform_r(r), pose);
      const auto a = box_checker.check(chords, pose), b = mesh_checker.check(chords, pose);
      ASSERT_EQ(a.contacts.size(), b.contacts.size());
      for (std::size_t k = 0; k < a.contacts.size(); ++k) {
        EXPECT_EQ(a.contacts[k].kind, b.contacts[k].kind);
        EXPECT_EQ(a.contacts[k].first, b.contacts[k].first);
        EXPECT_NEAR(a.contacts[k].clearance, b.contacts[k].clearance, 1e-6);
        ++compared;
      }
      EXPECT_NEAR(a.margin, b.margin, 1e-6);
    }
  }
  EXPECT_GT(compared, 50);
}

TEST(Interference, AnchorOnTheSurfaceExemptsAShortPiece) {
  auto cell = testing::paper_cell();
  cell.platform.anchors[0].position = Vec3(-0.5, 1.0, 1.0);  // B1 on the cube's +y face
  cell.platform.anchors[1].position = Vec3(0.0, -0.9, 1.5);  // B2 0.1 m inside the cube
  const CellGeometry geometry(cell);
  const InterferenceChecker checker(cell, geometry);
  const double sin5 = std::sin(deg(5));
  EXPECT_NEAR(checker.anchor_exemption_length(0), kCableRadius / sin5, 1e-12);
  EXPECT_NEAR(checker.anchor_exemption_length(1), (kCableRadius + 0.1) / sin5, 1e-12);
  EXPECT_EQ(checker.anchor_exemption_length(2), 0.0);

  const Pose pose = pose_of(0, -1, 1);
  auto chords = cable_chords(geometry, uniform_r(4), pose);
  const Vec3 b1 = chords.anchors.col(0);
  // Leaving the face at 10°: free of the platform.
  chords =
      with_exit_point(chords, geometry, pose, 0, b1 + 5.0 * Vec3(0, std::sin(deg(10)), std::cos(deg(10))));
  EXPECT_FALSE(has_contact(checker.check(chords, pose), ContactKind::CablePlatform, 0, -1));
  // Leaving at 2°: it rubs along the face.
  chords = with_exit_point(chords, geometry, pose, 0, b1 + 5.0 * Vec3(0, std::sin(deg(2)), std::cos(deg(2))));
  EXPECT_TRUE(has_contact(checker.check(chords, pose), ContactKind::CablePlatform, 0, -1));
  // Going into the cube and out through the far side.
  chords = with_exit_point(chords, geometry, pose, 0, b1 + Vec3(0, -5, 3));
  EXPECT_TRUE(has_contact(checker.check(chords, pose), ContactKind::CablePlatform, 0, -1));
}

TEST(Interference, MissingMeshThrowsNamingTheFile) {
  auto cell = testing::paper_cell();
  cell.building.obstacles = {model::Obstacle{"duct", "duct", model::MeshShape{"no-such-duct.stl"}}};
  const CellGeometry geometry(cell);
  try {
    const InterferenceChecker checker(cell, geometry, kMeshes);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-duct.stl"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("duct"), std::string::npos) << e.what();
  }
  // Relative paths resolve against base_dir.
  cell.building.obstacles = {
      model::Obstacle{"tet", "tet", model::MeshShape{"tetrahedron.stl", Vec3(20, 0, 0)}}};
  EXPECT_NO_THROW(InterferenceChecker(cell, geometry, kMeshes));
}

TEST(Interference, ConcurrentChecksGiveTheSequentialAnswers) {
  auto cell = testing::paper_cell();
  // The duct hangs across the cables of every pose at x = -4, y = -5.
  cell.building.obstacles = {
      cube_mesh_obstacle("duct", Vec3(-4, -5, 5), 2.0, Vec3(0.3, 0, 0.2)),
      box_obstacle("crate", Vec3(3, 1, 0.4), Vec3(1, 1, 0.8)),
      model::Obstacle{"column", "column", model::CylinderShape{Vec3(-6, 2, 3), 0.3, 6, Vec3::Zero()}}};
  const CellGeometry geometry(cell);
  const InterferenceChecker checker(cell, geometry);
  const auto poses = testing::performance_poses(cell);
  std::vector<InterferenceResult> expected;
  for (const Pose& pose : poses)
    expected.push_back(checker.check(cable_chords(geometry, uniform_r(3), pose), pose));
  int with_contacts = 0;
  for (const auto& e : expected) with_contacts += e.free() ? 0 : 1;
  EXPECT_GT(with_contacts, 0);
  std::vector<std::thread> threads;
  std::vector<int> mismatches(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int round = 0; round < 3; ++round) {
        for (std::size_t k = 0; k < poses.size(); ++k) {
          const auto got = checker.check(cable_chords(geometry, uniform_r(3), poses[k]), poses[k]);
          if (got.contacts.size() != expected[k].contacts.size() || got.margin != expected[k].margin) {
            ++mismatches[static_cast<std::size_t>(t)];
          }
        }
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int m : mismatches) EXPECT_EQ(m, 0);
}

}  // namespace
}  // namespace cablecell::compute
