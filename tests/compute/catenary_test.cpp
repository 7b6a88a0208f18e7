// SPDX-License-Identifier: GPL-3.0-or-later
// The Irvine elastic catenary of one cable: closed form, limits, Jacobian, Newton solve.
#include "cablecell/compute/cable_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace cablecell::compute {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The method notes' formulas written the naive way, for comparison away from w → 0.
CatenaryEnd irvine_naive(double fx, double fz, double l0, double w, double ea) {
  const double x = fx * l0 / ea + (fx / w) * (std::asinh(fz / fx) - std::asinh((fz - w * l0) / fx));
  const double z = fz * l0 / ea - w * l0 * l0 / (2 * ea) +
                   (std::sqrt(fx * fx + fz * fz) - std::sqrt(fx * fx + (fz - w * l0) * (fz - w * l0))) / w;
  return {x, z};
}

bool all_finite(const CatenarySolution& s) {
  return std::isfinite(s.fx) && std::isfinite(s.fz) && std::isfinite(s.unstrained_length) &&
         std::isfinite(s.tension_platform) && std::isfinite(s.tension_exit) && std::isfinite(s.sag);
}

TEST(CatenaryEnd, MatchesIrvineClosedFormAtHandComputedPoints) {
  // fx = 1000 N, fz = -500 N, L0 = 10 m, w = 20 N/m, EA = 1e6 N:
  // x = 0.01 + 50 (asinh(-0.5) - asinh(-0.7)) = 0.01 + 50 (-0.4812118251 + 0.6526665661) = 8.5827370511
  // z = -0.005 - 0.001 + 0.05 (sqrt(1.25e6) - sqrt(1.49e6)) = -0.006 + 0.05 (1118.0339887 - 1220.6555616)
  const CatenaryEnd e = catenary_end(1000, -500, 10, 20, 1e6);
  EXPECT_NEAR(e.x, 8.582737051137613, 1e-12);
  EXPECT_NEAR(e.z, -5.13707864117377, 1e-12);
  // The low point in the middle: fz = +100 at B, fz - w L0 = -100 at A, so the ends are level
  // (the elastic terms cancel too: fz L0/EA = w L0²/(2 EA) = 1e-3).
  const CatenaryEnd level = catenary_end(1000, 100, 10, 20, 1e6);
  EXPECT_NEAR(level.x, 9.993407889920757, 1e-12);
  EXPECT_NEAR(level.z, 0.0, 1e-13);
}

TEST(CatenaryEnd, MatchesNaiveFormulasOverARangeOfForces) {
  for (double fx : {50.0, 900.0, 12000.0}) {
    for (double fz : {-20000.0, -3000.0, -10.0, 40.0, 600.0}) {
      for (double l0 : {0.5, 14.0, 40.0}) {
        const CatenaryEnd e = catenary_end(fx, fz, l0, 3.3955, 6.59e6);
        const CatenaryEnd n = irvine_naive(fx, fz, l0, 3.3955, 6.59e6);
        EXPECT_NEAR(e.x, n.x, 1e-9 * (1 + std::abs(n.x))) << fx << " " << fz << " " << l0;
        EXPECT_NEAR(e.z, n.z, 1e-9 * (1 + std::abs(n.z))) << fx << " " << fz << " " << l0;
      }
    }
  }
}

TEST(CatenaryEnd, WeightlessCableIsStraightAndElastic) {
  // w = 0: the cable is straight along (fx, fz) with length L0 (1 + T/EA).
  const double fx = 3000, fz = -4000, l0 = 10, ea = 1e6;  // T = 5000
  const CatenaryEnd e = catenary_end(fx, fz, l0, 0.0, ea);
  EXPECT_NEAR(e.x, 0.6 * l0 * (1 + 5000 / ea), 1e-13);
  EXPECT_NEAR(e.z, -0.8 * l0 * (1 + 5000 / ea), 1e-13);
  // And w = 1e-12 N/m is the same to rounding (the naive form loses ~all digits there).
  const CatenaryEnd tiny = catenary_end(fx, fz, l0, 1e-12, ea);
  EXPECT_NEAR(tiny.x, e.x, 1e-12);
  EXPECT_NEAR(tiny.z, e.z, 1e-12);
}

TEST(CatenaryJacobian, MatchesCentralDifferences) {
  struct Case {
    double fx, fz, l0, w, ea;
  };
  const Case cases[] = {{1000, -500, 10, 20, 1e6},           {1000, 100, 10, 20, 1e6},
                        {8000, -6000, 14.2, 3.3955, 6.59e6}, {5, -9000, 7, 3.3955, 6.59e6},
                        {3000, 9000, 12, 3.3955, 6.59e6},    {400, -200, 30, 50, kInf},
                        {2000, -1500, 9, 0.0, 2e6}};
  for (const Case& c : cases) {
    const Eigen::Matrix2d j = catenary_jacobian(c.fx, c.fz, c.l0, c.w, c.ea);
    const double hf = 1e-6 * (std::abs(c.fz) + c.fx), hl = 1e-6 * c.l0;
    const CatenaryEnd fp = catenary_end(c.fx, c.fz + hf, c.l0, c.w, c.ea);
    const CatenaryEnd fm = catenary_end(c.fx, c.fz - hf, c.l0, c.w, c.ea);
    const CatenaryEnd lp = catenary_end(c.fx, c.fz, c.l0 + hl, c.w, c.ea);
    const CatenaryEnd lm = catenary_end(c.fx, c.fz, c.l0 - hl, c.w, c.ea);
    Eigen::Matrix2d fd;
    fd << (fp.x - fm.x) / (2 * hf), (lp.x - lm.x) / (2 * hl), (fp.z - fm.z) / (2 * hf),
        (lp.z - lm.z) / (2 * hl);
    for (int r = 0; r < 2; ++r) {
      for (int k = 0; k < 2; ++k) {
        EXPECT_NEAR(j(r, k), fd(r, k), 1e-6 * std::abs(fd(r, k)) + 1e-10 * j.cwiseAbs().maxCoeff())
            << "fx " << c.fx << " fz " << c.fz << " entry " << r << k;
      }
    }
  }
}

TEST(SolveCatenary, InextensibleLimitIsTheClassicCatenary) {
  // Level supports 2b = 20 m apart, H = 500 N, w = 10 N/m: a = H/w = 50 m, y = a cosh(x/a).
  const double a = 50, b = 10, h = 500, w = 10;
  const CatenarySolution s = solve_catenary(2 * b, 0.0, h, w, kInf);
  ASSERT_TRUE(s.converged);
  EXPECT_FALSE(s.slack);
  EXPECT_NEAR(s.unstrained_length, 2 * a * std::sinh(b / a), 1e-10);
  EXPECT_NEAR(s.fz, h * std::sinh(b / a), 1e-8);
  EXPECT_NEAR(s.tension_platform, h * std::cosh(b / a), 1e-8);
  EXPECT_NEAR(s.tension_exit, h * std::cosh(b / a), 1e-8);
  EXPECT_NEAR(s.sag, a * (std::cosh(b / a) - 1), 1e-10);  // level chord: perpendicular = vertical
  for (const CatenaryEnd& p : catenary_points(s, w, kInf, 9)) {
    EXPECT_NEAR(p.z, a * std::cosh((p.x - b) / a) - a * std::cosh(b / a), 1e-10) << p.x;
  }
  // Unlevel supports: L = sqrt(z² + (2a sinh(x/2a))²).
  const double x = 13, z = -4.5;
  const CatenarySolution u = solve_catenary(x, z, h, w, kInf);
  ASSERT_TRUE(u.converged);
  EXPECT_NEAR(u.unstrained_length, std::hypot(z, 2 * a * std::sinh(x / (2 * a))), 1e-10);
}

TEST(SolveCatenary, ElasticSolutionSatisfiesIrvineAndStretchesBeyondTheInextensible) {
  const double x = 12.5, z = -5.4, h = 6000, w = 3.3955, ea = 150e9 * 4.3937e-5;
  const CatenarySolution s = solve_catenary(x, z, h, w, ea);
  ASSERT_TRUE(s.converged);
  EXPECT_LE(s.iterations, 5);
  const CatenaryEnd n = irvine_naive(h, s.fz, s.unstrained_length, w, ea);
  EXPECT_NEAR(n.x, x, 1e-9);
  EXPECT_NEAR(n.z, z, 1e-9);
  EXPECT_NEAR(s.tension_platform, std::hypot(h, s.fz), 1e-9);
  EXPECT_NEAR(s.tension_exit, std::hypot(h, s.fz - w * s.unstrained_length), 1e-9);
  // The inextensible cable through the same points is longer by about L·T/EA.
  const CatenarySolution rigid = solve_catenary(x, z, h, w, kInf);
  const double mean = 0.5 * (s.tension_platform + s.tension_exit);
  EXPECT_NEAR(rigid.unstrained_length - s.unstrained_length, s.unstrained_length * mean / ea, 1e-6);
  // Points: start at A, end at B.
  const auto points = catenary_points(s, w, ea, 17);
  ASSERT_EQ(points.size(), 17u);
  EXPECT_EQ(points.front().x, 0.0);
  EXPECT_EQ(points.front().z, 0.0);
  EXPECT_NEAR(points.back().x, x, 1e-9);
  EXPECT_NEAR(points.back().z, z, 1e-9);
  // The sag is the farthest point's distance from the chord.
  double farthest = 0;
  for (const CatenaryEnd& p : catenary_points(s, w, ea, 2001)) {
    farthest = std::max(farthest, (z * p.x - p.z * x) / std::hypot(x, z));
  }
  EXPECT_NEAR(s.sag, farthest, 1e-8);
  EXPECT_GT(s.sag, 1e-3);
}

TEST(SolveCatenary, TendsToTheStraightElasticCableAsWeightVanishes) {
  const double x = 9, z = -6.5, l = std::hypot(x, z), tension = 8000, ea = 6.59e6;
  for (double w : {0.0, 1e-12, 1e-6}) {
    const CatenarySolution s = solve_catenary_for_tension(x, z, tension, w, ea);
    ASSERT_TRUE(s.converged) << w;
    EXPECT_NEAR(s.unstrained_length, l / (1 + tension / ea), 1e-9 + 1e-3 * w) << w;
    EXPECT_NEAR(s.tension_platform, tension, 1e-7 + 10 * w * l) << w;
    EXPECT_NEAR(s.tension_exit, tension, 1e-7 + 10 * w * l) << w;
    EXPECT_NEAR(s.sag, 0.0, 1e-12 + w * l * l / tension) << w;
  }
}

TEST(SolveCatenary, WarmStartConvergesFasterToTheSameSolution) {
  const double w = 3.3955, ea = 6.59e6;
  const CatenarySolution cold = solve_catenary(12.5, -5.4, 6000, w, ea);
  const CatenarySolution near = solve_catenary(12.505, -5.396, 6010, w, ea);
  ASSERT_TRUE(cold.converged);
  ASSERT_TRUE(near.converged);
  const CatenarySolution warm = solve_catenary(12.5, -5.4, 6000, w, ea, &near);
  ASSERT_TRUE(warm.converged);
  // The cold start (inextensible closed form shrunk by the mean stretch) is already within
  // about 1e-8 of the solution; the warm start from a pose 5 mm away needs at most two steps.
  EXPECT_LE(cold.iterations, 3);
  EXPECT_LE(warm.iterations, 2);
  // The end point fixes L0 to ~1e-11 relative; fz is weakly tied to it (1e-13 m per 1e-8 N).
  EXPECT_NEAR(warm.fz, cold.fz, 1e-9 * std::abs(cold.fz));
  EXPECT_NEAR(warm.unstrained_length, cold.unstrained_length, 1e-10);
  // A useless guess (a different cable) still ends at the right solution.
  CatenarySolution bad = cold;
  bad.unstrained_length = 400;
  bad.fz = 9e5;
  const CatenarySolution recovered = solve_catenary(12.5, -5.4, 6000, w, ea, &bad);
  ASSERT_TRUE(recovered.converged);
  EXPECT_NEAR(recovered.unstrained_length, cold.unstrained_length, 1e-10);
}

TEST(SolveCatenary, VerticalChordIsTheStraightVerticalElasticCableUnderItsWeight) {
  const double l = 5.2, tension = 9000, w = 3.3955, ea = 6.59e6;
  const CatenarySolution s = solve_catenary_for_tension(0.0, -l, tension, w, ea);
  ASSERT_TRUE(s.converged);
  ASSERT_TRUE(all_finite(s));
  EXPECT_EQ(s.fx, 0.0);
  EXPECT_EQ(s.sag, 0.0);
  const double tb = s.tension_platform, ta = s.tension_exit, l0 = s.unstrained_length;
  EXPECT_NEAR(s.fz, -tb, 1e-9);
  EXPECT_NEAR(ta - tb, w * l0, 1e-9);
  // Stretch under the mean tension T_B + w L0/2: l = L0 (1 + (T_B + w L0/2)/EA).
  EXPECT_NEAR(l0 * (1 + (tb + w * l0 / 2) / ea), l, 1e-12);
  // The chord tension is the limit cos θ → 0 of fx / cos θ: τ = l / (L0/EA + ln(T_A/T_B)/w).
  EXPECT_NEAR(l / (l0 / ea + std::log(ta / tb) / w), tension, 1e-7);
  // Continuous with a chord slightly off vertical.
  const CatenarySolution tilted = solve_catenary_for_tension(1e-6 * l, -l, tension, w, ea);
  ASSERT_TRUE(tilted.converged);
  EXPECT_NEAR(tilted.tension_platform, tb, 1e-6);
  EXPECT_NEAR(tilted.unstrained_length, l0, 1e-10);
  // Rising vertical cable (B above A): V > 0 all along, tension largest at B.
  const CatenarySolution up = solve_catenary_for_tension(0.0, l, tension, w, ea);
  ASSERT_TRUE(up.converged);
  EXPECT_NEAR(up.tension_platform - up.tension_exit, w * up.unstrained_length, 1e-9);
  EXPECT_NEAR(up.unstrained_length * (1 + (up.tension_platform - w * up.unstrained_length / 2) / ea), l,
              1e-12);
  // With only fx, a vertical chord is not solvable: a clear non-converged result, no NaN.
  const CatenarySolution fx_only = solve_catenary(0.0, -l, 100.0, w, ea);
  EXPECT_FALSE(fx_only.converged);
  EXPECT_TRUE(all_finite(fx_only));
}

TEST(SolveCatenary, NearZeroTensionIsSlackWithoutNaN) {
  const double w = 3.3955, ea = 6.59e6;
  for (double tension : {0.0, -5.0, 1e-9, 1e-3}) {
    const CatenarySolution s = solve_catenary_for_tension(12, -5, tension, w, ea);
    EXPECT_TRUE(s.slack) << tension;
    EXPECT_FALSE(s.converged) << tension;
    EXPECT_TRUE(all_finite(s)) << tension;
  }
  const CatenarySolution zero_fx = solve_catenary(12, -5, 0.0, w, ea);
  EXPECT_TRUE(zero_fx.slack);
  EXPECT_TRUE(all_finite(zero_fx));
  // A loose but real cable (fx of a few newtons) is still solved: a deep loop, not slack.
  const CatenarySolution loose = solve_catenary(12, -5, 4.0, w, ea);
  ASSERT_TRUE(loose.converged);
  EXPECT_FALSE(loose.slack);
  EXPECT_GT(loose.unstrained_length, 14.0);
  EXPECT_GT(loose.sag, 1.0);
  const CatenaryEnd end = catenary_end(4.0, loose.fz, loose.unstrained_length, w, ea);
  EXPECT_NEAR(end.x, 12, 1e-9);
  EXPECT_NEAR(end.z, -5, 1e-9);
}

TEST(SolveCatenary, RejectsInvalidNumbersByName) {
  auto message = [](auto&& call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message([] { solve_catenary(-1, 0, 10, 1, 1e6); }).find("x = -1"), std::string::npos);
  EXPECT_NE(message([] { solve_catenary(1, std::nan(""), 10, 1, 1e6); }).find("z = nan"), std::string::npos);
  EXPECT_NE(message([] { solve_catenary(1, 0, 10, -2, 1e6); }).find("w = -2"), std::string::npos);
  EXPECT_NE(message([] { solve_catenary_for_tension(1, 0, 10, 1, 0); }).find("ea = 0"), std::string::npos);
  EXPECT_NE(message([] { catenary_end(0, 0, 1, 1, 1e6); }).find("fx = 0"), std::string::npos);
  EXPECT_NE(message([] { catenary_jacobian(1, 0, -1, 1, 1e6); }).find("l0 = -1"), std::string::npos);
  EXPECT_NE(message([] { catenary_points(CatenarySolution{}, 1, 1e6, 1); }).find("count = 1"),
            std::string::npos);
}

}  // namespace
}  // namespace cablecell::compute
