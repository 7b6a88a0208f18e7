// SPDX-License-Identifier: GPL-3.0-or-later
// The platform stiffness against an independent computation: the pose is perturbed by small
// translations and rotations, every cable's tension re-solved from its own elastic law at the
// unperturbed unstrained length L0 (straight: τ = E A0 (l - L0)/L0; hefty: its sagged length;
// catenary: Irvine's closed form for the end point), the cables' wrench summed again, and its
// change compared with -K δx (central differences). Also a cell where K has closed-form entries,
// the symmetry of K at static equilibrium, the indices against the loaded equilibrium, and no
// heap allocation on the hot path.
#include "cablecell/compute/stiffness.hpp"
#include "allocation_counter.hpp"
#include "cablecell/compute/feasibility.hpp"
#include "cablecell/compute/rotation.hpp"
#include "cablecell/model/names.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <stdexcept>
#include <vector>

namespace {

using namespace cablecell;
using namespace cablecell::compute;
using cablecell::testing::deg;

// ------------------------------------------------------------------ independent cable laws

// Straight elastic cable: the tension at chord l for unstrained L0.
double straight_tension(double l, double l0, double ea) { return ea * (l - l0) / l0; }

// Hefty cable: τ with l (1 + (w l c)²/(24 τ²)) = L0 (1 + τ/EA), by bisection on the branch where
// the left side minus the right falls with τ.
double hefty_tension(double l, double c, double l0, double w, double ea) {
  auto residual = [&](double t) {
    return l * (1.0 + (w * l * c) * (w * l * c) / (24.0 * t * t)) - l0 * (1.0 + t / ea);
  };
  double lo = 1e-3, hi = 1e7;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Elastic catenary: the force (F_x, F_z) on the cable at B that makes the curve of unstrained
// length L0 end at (x, z), by Newton on catenary_end() with a difference Jacobian.
Eigen::Vector2d catenary_forces(double x, double z, double l0, double w, double ea, Eigen::Vector2d f) {
  for (int k = 0; k < 60; ++k) {
    const CatenaryEnd e = catenary_end(f[0], f[1], l0, w, ea);
    const Eigen::Vector2d res(e.x - x, e.z - z);
    if (res.norm() < 1e-14 * std::hypot(x, z)) break;
    Eigen::Matrix2d j;
    const double step = 1e-6 * f.norm();
    for (int c = 0; c < 2; ++c) {
      Eigen::Vector2d fp = f, fm = f;
      fp[c] += step;
      fm[c] -= step;
      const CatenaryEnd ep = catenary_end(fp[0], fp[1], l0, w, ea);
      const CatenaryEnd em = catenary_end(fm[0], fm[1], l0, w, ea);
      j(0, c) = (ep.x - em.x) / (2 * step);
      j(1, c) = (ep.z - em.z) / (2 * step);
    }
    f -= j.partialPivLu().solve(res);
  }
  return f;
}

struct Cables {
  CablePoints exit_points;
  CablePoints anchors;  // platform frame
  std::vector<CableProperties> properties;
};

Cables paper_cables(const ParameterVector& r) {
  const CellGeometry g(cablecell::testing::paper_cell());
  Cables c;
  c.exit_points = g.exit_points(r);
  c.anchors = g.anchors();
  for (int i = 0; i < g.cable_count(); ++i) c.properties.push_back(g.cable(i));
  return c;
}

// The unperturbed state each law holds fixed: L0, and for the catenary the forces at B.
struct Unstrained {
  std::vector<double> length;
  std::vector<Eigen::Vector2d> forces;
};

Unstrained unstrained(const Cables& c, const CableChords& chords, const CableVector& tension,
                      CableModel model) {
  Unstrained u;
  for (Eigen::Index i = 0; i < tension.size(); ++i) {
    const CableProperties& p = c.properties[static_cast<std::size_t>(i)];
    const double ea = p.young_modulus * p.area, l = chords.lengths[i], t = tension[i];
    const Vec3 d = chords.anchors.col(i) - chords.exit_points.col(i);
    const double cosine = std::hypot(d.x(), d.y()) / l;
    if (model == CableModel::Straight) {
      u.length.push_back(l / (1 + t / ea));
      u.forces.emplace_back(0, 0);
    } else if (model == CableModel::Hefty) {
      const double ratio = p.weight_per_length * l * cosine / t;
      u.length.push_back(l * (1 + ratio * ratio / 24) / (1 + t / ea));
      u.forces.emplace_back(0, 0);
    } else {
      const CatenarySolution s =
          solve_catenary_for_tension(std::hypot(d.x(), d.y()), d.z(), t, p.weight_per_length, ea);
      u.length.push_back(s.unstrained_length);
      u.forces.emplace_back(s.fx, s.fz);
    }
  }
  return u;
}

// The wrench of the cables on the platform (moments about O_p) at position p and rotation R,
// every cable at its unstrained length.
Vec6 cable_wrench(const Cables& c, const Unstrained& u, const Vec3& p, const Mat3& rot, CableModel model) {
  Vec6 w = Vec6::Zero();
  for (Eigen::Index i = 0; i < c.exit_points.cols(); ++i) {
    const CableProperties& prop = c.properties[static_cast<std::size_t>(i)];
    const double ea = prop.young_modulus * prop.area, wpl = prop.weight_per_length;
    const double l0 = u.length[static_cast<std::size_t>(i)];
    const Vec3 r = rot * c.anchors.col(i);
    const Vec3 chord = c.exit_points.col(i) - (p + r);
    const double l = chord.norm();
    const Vec3 dir = chord / l;
    Vec3 force;
    if (model == CableModel::Straight) {
      force = straight_tension(l, l0, ea) * dir;
    } else if (model == CableModel::Hefty) {
      force = hefty_tension(l, std::hypot(dir.x(), dir.y()), l0, wpl, ea) * dir - Vec3(0, 0, 0.5 * wpl * l);
    } else {
      const Vec3 d = -chord;  // B - A
      const double x = std::hypot(d.x(), d.y());
      const Eigen::Vector2d f = catenary_forces(x, d.z(), l0, wpl, ea, u.forces[static_cast<std::size_t>(i)]);
      force = -(f[0] * Vec3(d.x() / x, d.y() / x, 0) + f[1] * Vec3::UnitZ());
    }
    w.head<3>() += force;
    w.tail<3>() += r.cross(force);
  }
  return w;
}

// -∂(cable wrench)/∂x by central differences: translations of O_p, rotations about world axes.
Mat6 central_difference(const Cables& c, const Unstrained& u, const Pose& pose, CableModel model, double h) {
  const Mat3 rot = rotation_matrix(pose.angles);
  Mat6 k;
  for (int j = 0; j < 6; ++j) {
    Vec3 dp = Vec3::Zero(), axis = Vec3::Zero();
    (j < 3 ? dp : axis)[j % 3] = 1.0;
    const Mat3 plus =
        Eigen::AngleAxisd(h * axis.norm(), j < 3 ? Vec3::UnitX() : axis).toRotationMatrix() * rot;
    const Mat3 minus =
        Eigen::AngleAxisd(-h * axis.norm(), j < 3 ? Vec3::UnitX() : axis).toRotationMatrix() * rot;
    const Vec6 wp = cable_wrench(c, u, pose.position + h * dp, plus, model);
    const Vec6 wm = cable_wrench(c, u, pose.position - h * dp, minus, model);
    k.col(j) = -(wp - wm) / (2 * h);
  }
  return k;
}

// Central differences at h and 2h combined (Richardson), so the error is O(h⁴): light cables sag
// so much that the O(h²) term of one central difference alone is 1e-6 of K at h = 10 µm.
Mat6 difference_stiffness(const Cables& c, const Unstrained& u, const Pose& pose, CableModel model,
                          double h) {
  return (4.0 * central_difference(c, u, pose, model, h) - central_difference(c, u, pose, model, 2 * h)) /
         3.0;
}

// Blockwise comparison: each 3 x 3 block within `relative` of the largest entry of that block
// kind in either matrix (translational N/m, coupling N, rotational N m).
void expect_blocks_near(const Mat6& a, const Mat6& b, double relative) {
  for (int br = 0; br < 2; ++br) {
    for (int bc = 0; bc < 2; ++bc) {
      const Mat3 x = a.block<3, 3>(3 * br, 3 * bc), y = b.block<3, 3>(3 * br, 3 * bc);
      const double scale = std::max(x.cwiseAbs().maxCoeff(), y.cwiseAbs().maxCoeff());
      EXPECT_LE((x - y).cwiseAbs().maxCoeff(), relative * scale + 1e-9)
          << "block (" << br << ", " << bc << ")\n"
          << x << "\nvs\n"
          << y;
    }
  }
}

const Pose kPose{Vec3(1.0, -1.5, 1.2), Vec3(0.0, deg(-5), deg(30))};

CableVector some_tensions(double scale) {
  CableVector t(8);
  t << 5000, 15000, 6500, 13500, 8000, 12000, 9500, 11000;
  return t * scale;
}

void check_against_differences(CableModel model, double tension_scale, double relative) {
  const ParameterVector r = ParameterVector::Constant(4, 4.0);
  const Cables c = paper_cables(r);
  const CableChords chords = cable_chords(c.exit_points, c.anchors, kPose);
  const CableVector tension = some_tensions(tension_scale);
  const PlatformStiffness k = platform_stiffness(chords, c.properties, tension, model);
  ASSERT_TRUE(k.all_taut());
  ASSERT_TRUE(k.converged);
  const Unstrained u = unstrained(c, chords, tension, model);
  // The laws give back the tensions at the unperturbed pose (the catenary its own end forces).
  if (model != CableModel::Catenary) {
    const Vec6 w0 = cable_wrench(c, u, kPose.position, rotation_matrix(kPose.angles), model);
    const WrenchMatrix wm = [&] {
      WrenchMatrix m(6, 8);
      for (int i = 0; i < 8; ++i)
        m.col(i) << chords.directions.col(i), chords.relative_anchors.col(i).cross(chords.directions.col(i));
      return m;
    }();
    Vec6 expected = wm * tension;
    if (model == CableModel::Hefty) {
      const CellGeometry g(cablecell::testing::paper_cell());
      expected += cable_loading(g, chords, model).weight_wrench;
    }
    EXPECT_LE((w0 - expected).norm(), 1e-6 * expected.norm());
  }
  const Mat6 fd = difference_stiffness(c, u, kPose, model, 1e-5);
  expect_blocks_near(k.elastic + k.geometric, fd, relative);
  EXPECT_EQ(k.matrix, k.elastic + k.geometric);  // no load without a platform
}

TEST(Stiffness, StraightCablesMatchFiniteDifferences) {
  check_against_differences(CableModel::Straight, 1.0, 1e-7);
}

TEST(Stiffness, HeftyCablesMatchFiniteDifferences) {
  check_against_differences(CableModel::Hefty, 1.0, 1e-7);
  // At light tensions the sag compliance and the turning half weights matter.
  check_against_differences(CableModel::Hefty, 0.03, 1e-7);
}

TEST(Stiffness, CatenaryCablesMatchFiniteDifferences) {
  check_against_differences(CableModel::Catenary, 1.0, 1e-6);
  check_against_differences(CableModel::Catenary, 0.03, 1e-6);
}

TEST(Stiffness, SagSoftensLightCablesAndAgreesBetweenHeftyAndCatenary) {
  const ParameterVector r = ParameterVector::Constant(4, 4.0);
  const Cables c = paper_cables(r);
  const CableChords chords = cable_chords(c.exit_points, c.anchors, kPose);
  for (const double scale : {1.0, 0.03}) {
    const CableVector t = some_tensions(scale);
    // The parabola is the catenary to within 1e-5 of K at 5-15 kN and 0.3 % at 150-450 N, where
    // w l/τ reaches 0.3.
    const double agreement = scale < 1 ? 3e-3 : 1e-5;
    const PlatformStiffness straight = platform_stiffness(chords, c.properties, t, CableModel::Straight);
    const PlatformStiffness hefty = platform_stiffness(chords, c.properties, t, CableModel::Hefty);
    const PlatformStiffness catenary = platform_stiffness(chords, c.properties, t, CableModel::Catenary);
    for (int i = 0; i < 8; ++i) {
      const CableProperties& p = c.properties[static_cast<std::size_t>(i)];
      const double ea = p.young_modulus * p.area;
      // The straight cable's axial stiffness is E A0 / L0.
      EXPECT_NEAR(straight.axial_stiffness[i], ea * (1 + t[i] / ea) / chords.lengths[i], 1e-9 * ea);
      EXPECT_LT(hefty.axial_stiffness[i], straight.axial_stiffness[i]) << i;
      EXPECT_NEAR(catenary.axial_stiffness[i], hefty.axial_stiffness[i], agreement * hefty.axial_stiffness[i])
          << i;
    }
    expect_blocks_near(catenary.matrix, hefty.matrix, agreement);
    // The sag softens the light cables by more than a test tolerance: the models differ.
    if (scale < 1) {
      EXPECT_GT((straight.elastic - hefty.elastic).norm(), 1e-2 * straight.elastic.norm());
    }
  }
}

// Six cables along ±x, ±y, ±z, anchored at distance a from O_p on their own lines, length l,
// tension t: K = diag(2k + 4t/l (x3), 4 t a (1 + a/l) (x3)), k = E A0/L0.
TEST(Stiffness, CrossOfSixCablesHasTheClosedForm) {
  const double a = 0.5, l = 4.0, t = 2000.0, ea = 6.6e6;
  CablePoints exits(3, 6), anchors(3, 6);
  for (int i = 0; i < 6; ++i) {
    Vec3 axis = Vec3::Zero();
    axis[i / 2] = (i % 2 == 0) ? 1.0 : -1.0;
    anchors.col(i) = a * axis;
    exits.col(i) = (a + l) * axis;
  }
  const Pose pose{};
  const CableChords chords = cable_chords(exits, anchors, pose);
  std::vector<CableProperties> cables(6);
  for (auto& p : cables) {
    p.young_modulus = ea;
    p.area = 1.0;
    p.weight_per_length = 3.0;  // ignored by the straight model
  }
  const CableVector tension = CableVector::Constant(6, t);
  const PlatformStiffness k = platform_stiffness(chords, cables, tension, CableModel::Straight);
  const double axial = ea * (1 + t / ea) / l;
  Vec6 expected;
  expected << Vec3::Constant(2 * axial + 4 * t / l), Vec3::Constant(4 * t * a * (1 + a / l));
  for (int r = 0; r < 6; ++r)
    for (int col = 0; col < 6; ++col)
      EXPECT_NEAR(k.matrix(r, col), r == col ? expected[r] : 0.0, 1e-9 * axial) << r << ", " << col;
  // The elastic part is W diag(k) Wᵀ: along the axes only, no rotation (every w_i has r × u = 0).
  EXPECT_NEAR(k.elastic(0, 0), 2 * axial, 1e-9 * axial);
  EXPECT_NEAR(k.elastic(3, 3), 0.0, 1e-9 * axial);
  EXPECT_NEAR(k.geometric(0, 0), 4 * t / l, 1e-9 * axial);

  // Indices with L_c = a: rotations scaled by 1/a²; a 1 kN force moves the platform by
  // F/(2k + 4t/l), a 1 kN m moment turns it by M/(4 t a (1 + a/l)).
  EXPECT_DOUBLE_EQ(characteristic_length(anchors), a);
  const StiffnessIndices s = stiffness_indices(k.matrix, a, ReferenceWrench{1000, 1000});
  EXPECT_TRUE(s.stable);
  EXPECT_NEAR(s.min_eigenvalue, 4 * t * (1 + a / l) / a, 1e-9 * axial);
  EXPECT_NEAR(s.max_eigenvalue, 2 * axial + 4 * t / l, 1e-9 * axial);
  EXPECT_NEAR(s.softest_direction.head<3>().norm(), 0.0, 1e-9);
  EXPECT_NEAR(s.displacement, 1000 / (2 * axial + 4 * t / l), 1e-12);
  EXPECT_NEAR(s.rotation, 1000 / (4 * t * a * (1 + a / l)), 1e-12);
}

// A centre of mass off O_p: the weight's term, checked by differences of the weight's moment, and
// the whole K is symmetric at static equilibrium (straight cables: a conservative system).
TEST(Stiffness, WeightTermAndSymmetryAtEquilibrium) {
  model::Cell cell = cablecell::testing::paper_cell();
  cell.platform.center_of_mass = model::Vec3(0.1, -0.05, 0.8);
  const CellGeometry g(cell);
  const ParameterVector r = ParameterVector::Constant(4, 4.0);
  const Pose pose{Vec3(0.5, -1.0, 1.0), Vec3(0.0, deg(-3), deg(20))};
  const PoseTensions solved = solve_pose(g, r, pose, Motion{}, CableModel::Straight);
  ASSERT_TRUE(solved.distribution.feasible());
  const PlatformStiffness k =
      platform_stiffness(g, solved.chords, pose, solved.distribution.tension, CableModel::Straight);

  const Mat3 rot = rotation_matrix(pose.angles);
  const Vec3 weight(0, 0, -g.platform().mass * model::kGravity);
  const double h = 1e-6;
  for (int j = 0; j < 3; ++j) {
    const Vec3 axis = Vec3::Unit(j);
    const Vec3 mp = (Eigen::AngleAxisd(h, axis) * rot * g.platform().center_of_mass).cross(weight);
    const Vec3 mm = (Eigen::AngleAxisd(-h, axis) * rot * g.platform().center_of_mass).cross(weight);
    const Vec3 column = -(mp - mm) / (2 * h);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(k.load(3 + i, 3 + j), column[i], 1e-6 * weight.norm());
  }
  EXPECT_GT(k.load.norm(), 1000.0);
  EXPECT_EQ(k.load.topRows<3>().norm(), 0.0);

  // Without the weight's term the cables alone are not symmetric (their moment balances the
  // weight's); with it they are.
  const Mat6 cables = k.elastic + k.geometric;
  EXPECT_GT((cables - cables.transpose()).norm(), 100.0);
  EXPECT_LE((k.matrix - k.matrix.transpose()).cwiseAbs().maxCoeff(), 1e-6 * k.matrix.cwiseAbs().maxCoeff());
}

// The indices end to end: the platform held by straight elastic cables at fixed L0 under its
// weight, then loaded by the reference force (moment) in the direction the index says is worst;
// the new equilibrium, found by Newton on the cables' own law until the wrenches balance, moves
// (turns) the platform by the index, to the first order in the load.
TEST(Stiffness, IndicesAreTheMotionToTheLoadedEquilibrium) {
  const model::Cell cell = cablecell::testing::paper_cell();
  const CellGeometry g(cell);
  const ParameterVector r = ParameterVector::Constant(4, 4.0);
  const Pose pose{Vec3(0.5, -1.0, 1.0), Vec3(0.0, deg(-3), deg(20))};
  const PoseTensions solved = solve_pose(g, r, pose, Motion{}, CableModel::Straight);
  ASSERT_TRUE(solved.distribution.feasible());
  const CableVector& tension = solved.distribution.tension;
  const PlatformStiffness k = platform_stiffness(g, solved.chords, pose, tension, CableModel::Straight);
  const double lc = characteristic_length(g.anchors());
  const StiffnessIndices s = stiffness_indices(k.matrix, lc, ReferenceWrench{1000, 1000});
  ASSERT_TRUE(s.stable);

  const Cables c = paper_cables(r);
  const Unstrained u = unstrained(c, solved.chords, tension, CableModel::Straight);
  Vec6 weight = Vec6::Zero();
  weight[2] = -g.platform().mass * model::kGravity;
  const Mat6 compliance = k.matrix.inverse();
  // The loaded equilibrium: cables + weight + load = 0.
  auto motion_under = [&](const Vec6& load) {
    Vec3 p = pose.position;
    Mat3 rot = rotation_matrix(pose.angles);
    for (int it = 0; it < 50; ++it) {
      const Vec6 residual = cable_wrench(c, u, p, rot, CableModel::Straight) + weight + load;
      if (residual.head<3>().norm() < 1e-9 && residual.tail<3>().norm() < 1e-9) break;
      const Vec6 step = compliance * residual;  // K as the iteration matrix; the root is the law's
      p += step.head<3>();
      const double angle = step.tail<3>().norm();
      if (angle > 0) rot = Eigen::AngleAxisd(angle, step.tail<3>() / angle).toRotationMatrix() * rot;
    }
    const Vec6 residual = cable_wrench(c, u, p, rot, CableModel::Straight) + weight + load;
    EXPECT_LT(residual.norm(), 1e-8);
    Vec6 moved;
    moved.head<3>() = p - pose.position;
    const Eigen::AngleAxisd turned(rot * rotation_matrix(pose.angles).transpose());
    moved.tail<3>() = turned.angle() * turned.axis();
    return moved;
  };
  // At the unloaded pose the cables hold the weight already.
  EXPECT_LT(motion_under(Vec6::Zero()).norm(), 1e-12);

  const Eigen::JacobiSVD<Mat3> translation(compliance.topLeftCorner<3, 3>(), Eigen::ComputeFullV);
  Vec6 force = Vec6::Zero();
  force.head<3>() = 1000.0 * translation.matrixV().col(0);
  const Vec6 pushed = motion_under(force);
  EXPECT_NEAR(pushed.head<3>().norm(), s.displacement, 1e-3 * s.displacement);
  EXPECT_GT(s.displacement, 1e-4);  // millimetres, so the load's second order is small

  const Eigen::JacobiSVD<Mat3> rotation(compliance.bottomRightCorner<3, 3>(), Eigen::ComputeFullV);
  Vec6 moment = Vec6::Zero();
  moment.tail<3>() = 1000.0 * rotation.matrixV().col(0);
  const Vec6 twisted = motion_under(moment);
  EXPECT_NEAR(twisted.tail<3>().norm(), s.rotation, 1e-4 * s.rotation);

  // No other force of 1 kN moves it farther (to the first order): the axes and a diagonal.
  for (const Vec3& direction :
       {Vec3(Vec3::UnitX()), Vec3(Vec3::UnitY()), Vec3(Vec3::UnitZ()), Vec3(Vec3(1, -1, 1).normalized())}) {
    Vec6 f = Vec6::Zero();
    f.head<3>() = 1000.0 * direction;
    EXPECT_LT(motion_under(f).head<3>().norm(), s.displacement * (1 + 2e-3));
  }
}

TEST(Stiffness, SlackCablesAddNothing) {
  const ParameterVector r = ParameterVector::Constant(4, 4.0);
  const Cables c = paper_cables(r);
  const CableChords chords = cable_chords(c.exit_points, c.anchors, kPose);
  CableVector t = some_tensions(1.0);
  const PlatformStiffness all = platform_stiffness(chords, c.properties, t, CableModel::Hefty);
  t[3] = 0.0;
  const PlatformStiffness without = platform_stiffness(chords, c.properties, t, CableModel::Hefty);
  EXPECT_EQ(without.slack_mask, 1u << 3);
  EXPECT_FALSE(without.all_taut());
  EXPECT_EQ(without.axial_stiffness[3], 0.0);
  EXPECT_GT((all.matrix - without.matrix).norm(), 1e5);
  EXPECT_THROW((void)platform_stiffness(chords, c.properties, CableVector::Ones(7), CableModel::Hefty),
               std::invalid_argument);
}

TEST(Stiffness, IndicesOfAnUnstableOrBadInput) {
  Mat6 k = Mat6::Identity() * 1e5;
  k(5, 5) = -10.0;
  const StiffnessIndices s = stiffness_indices(k, 2.0);
  EXPECT_FALSE(s.stable);
  EXPECT_DOUBLE_EQ(s.min_eigenvalue, -10.0 / 4.0);
  EXPECT_NEAR(std::abs(s.softest_direction[5]), 1.0, 1e-12);
  EXPECT_EQ(s.displacement, std::numeric_limits<double>::infinity());
  EXPECT_THROW((void)stiffness_indices(k, 0.0), std::invalid_argument);
  EXPECT_THROW((void)stiffness_indices(k, std::nan("")), std::invalid_argument);
  EXPECT_THROW((void)stiffness_indices(k, 1.0, ReferenceWrench{-1.0, 1.0}), std::invalid_argument);
  try {
    (void)stiffness_indices(k, -3.0);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("characteristic_length = -3"), std::string::npos) << e.what();
  }

  const ReferenceWrench defaults = reference_wrench(Vec6::Zero());
  EXPECT_EQ(defaults.force, 1000.0);
  EXPECT_EQ(defaults.moment, 1000.0);
  Vec6 w;
  w << 300, 0, -400, 0, 0, 0;
  const ReferenceWrench from_cell = reference_wrench(w);
  EXPECT_DOUBLE_EQ(from_cell.force, 500.0);
  EXPECT_EQ(from_cell.moment, 1000.0);
}

TEST(Stiffness, HotPathAllocatesNothing) {
  const CellGeometry g(cablecell::testing::paper_cell());
  const ParameterVector r = ParameterVector::Constant(4, 4.0);
  const CableChords chords = cable_chords(g, r, kPose);
  const CableVector t = some_tensions(1.0);
  const double lc = characteristic_length(g.anchors());
  for (const CableModel model : {CableModel::Straight, CableModel::Hefty, CableModel::Catenary}) {
    PlatformStiffness k;
    StiffnessIndices s;
    const long made = cablecell::testing::allocations_in([&] {
      k = platform_stiffness(g, chords, kPose, t, model);
      s = stiffness_indices(k.matrix, lc);
    });
    EXPECT_EQ(made, 0) << to_string(model);
    EXPECT_TRUE(s.stable);
    EXPECT_GT(s.min_eigenvalue, 0.0);
  }
}

}  // namespace
