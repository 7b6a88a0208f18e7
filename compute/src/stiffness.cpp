// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/stiffness.hpp"

#include "cablecell/compute/rotation.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace cablecell::compute {
namespace {

// cable_state()'s slack test for the hefty cable: past w l / (2 τ) = 30 the parabola means nothing.
constexpr double kHeftySlackSpanRatio = 30.0;

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

Mat3 cross_matrix(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

// sinh(t)/t, exact at t = 0; t = w e is about w L0 / T, 0.005 on the paper cell.
double sinhc(double t) {
  if (std::abs(t) >= 0.1) return std::sinh(t) / t;
  const double t2 = t * t;
  return 1.0 + t2 * (1.0 / 6.0 + t2 * (1.0 / 120.0 + t2 * (1.0 / 5040.0 + t2 * (1.0 / 362880.0))));
}

// -∂F/∂B of one cable as α u uᵀ + β 1 + u pᵀ + q uᵀ + general (the straight and hefty cables
// need only the first four, whose J_iᵀ (.) J_i is a few rank-one terms; the catenary fills
// `general`), and F, the force on the platform at B.
struct CableTerm {
  double alpha = 0, beta = 0;
  Vec3 p = Vec3::Zero(), q = Vec3::Zero();
  bool has_general = false;
  Mat3 general = Mat3::Zero();
  Vec3 force = Vec3::Zero();
  [[nodiscard]] double along(const Vec3& u) const {
    return alpha + beta + u.dot(p) + q.dot(u) + (has_general ? u.dot(general * u) : 0.0);
  }
};

// Hefty cable at fixed L0: L0 (1 + τ/EA) = l (1 + (w l c)²/(24 τ²)), c = cos θ, defines τ(l, c).
// With D = L0/EA + (w c l)² l/(12 τ³) (the compliance, sag included):
//   ∂τ/∂l = (1 + (w c l)²/(8 τ²)) / D,   ∂τ/∂c = w² c l³ / (12 τ² D),
// dl = -u·δB, dc = -e_hᵀ (1 - u uᵀ) δB / l, and F = τ u - (w l/2) e_z, so
//   G = τ_l u uᵀ + (τ_c/l) u e_hᵀ (1 - u uᵀ) + (τ/l)(1 - u uᵀ) - (w/2) e_z uᵀ.
// w = 0 is the straight cable, G = (E A0/L0) u uᵀ + (τ/l)(1 - u uᵀ).
CableTerm hefty_term(const Vec3& u, double l, double tension, double ea, double w) {
  const double wl = w * l;
  const double horizontal2 = u.x() * u.x() + u.y() * u.y();       // c²
  const double s2 = wl * wl * horizontal2 / (tension * tension);  // (w l c / τ)²
  const double l0 = l * (1.0 + s2 / 24.0) / (1.0 + tension / ea);
  const double compliance = l0 / ea + s2 * l / (12.0 * tension);
  const double along = (1.0 + s2 / 8.0) / compliance;  // ∂τ/∂l
  CableTerm t;
  t.beta = tension / l;
  t.alpha = along - t.beta;
  t.force = tension * u;
  if (w > 0) {
    // τ_c e_h / l, across the chord (c e_h is u's horizontal part).
    const double turn = wl * wl / (12.0 * tension * tension * compliance);
    const Vec3 horizontal(u.x() * turn, u.y() * turn, 0.0);
    t.p = horizontal - horizontal.dot(u) * u;
    t.q = Vec3(0.0, 0.0, -0.5 * w);
    t.force.z() -= 0.5 * wl;
  }
  return t;
}

// Elastic catenary at fixed L0, in the plane of A and B (x along e_x, the horizontal from A to
// B, z up): the flexibility C = ∂(x_B, z_B)/∂(F_x, F_z) is symmetric, with
//   ∂x/∂F_x = L0/EA + e (1 - F_x² sinhc(w e)/(T_A T_B)),   e = x/F_x - L0/EA,
//   ∂x/∂F_z = ∂z/∂F_x and ∂z/∂F_z from catenary_jacobian().
// Across the plane the curve turns about the vertical through A: F_x/x. With P = [e_x e_z],
// G = P C⁻¹ Pᵀ + (F_x/x) e_y e_yᵀ, and the force on the platform is -(F_x e_x + F_z e_z).
bool catenary_term(const Vec3& exit, const Vec3& anchor, const CatenarySolution& s,
                   const CableProperties& cable, CableTerm& out) {
  const Vec3 d = anchor - exit;
  const double x = std::sqrt(d.x() * d.x() + d.y() * d.y());
  if (!(s.fx > 0) || !(x > kShortestChord)) return false;
  const double ea = cable.young_modulus * cable.area;
  const double w = cable.weight_per_length;
  const double h = s.fx, l0 = s.unstrained_length;
  const Eigen::Matrix2d j = catenary_jacobian(h, s.fz, l0, w, ea);
  const double e = x / h - l0 / ea;
  const double ta = s.tension_exit, tb = s.tension_platform;
  Eigen::Matrix2d flexibility;
  flexibility(0, 0) = l0 / ea + e * (1.0 - h * h * sinhc(w * e) / (ta * tb));
  flexibility(0, 1) = j(0, 0);
  flexibility(1, 0) = j(0, 0);
  flexibility(1, 1) = j(1, 0);
  const double det = flexibility.determinant();
  if (!(std::abs(det) > 0) || !std::isfinite(det)) return false;
  const Eigen::Matrix2d in_plane = flexibility.inverse();
  const Vec3 ex(d.x() / x, d.y() / x, 0.0);
  const Vec3 ey(-ex.y(), ex.x(), 0.0);
  const Vec3 ez = Vec3::UnitZ();
  Eigen::Matrix<double, 3, 2> p;
  p.col(0) = ex;
  p.col(1) = ez;
  out.has_general = true;
  out.general = p * in_plane * p.transpose() + (h / x) * (ey * ey.transpose());
  out.force = -(h * ex + s.fz * ez);
  return true;
}

}  // namespace

PlatformStiffness platform_stiffness(const CableChords& chords, std::span<const CableProperties> cables,
                                     const CableVector& tension, CableModel model,
                                     const std::array<CatenarySolution, kMaxCables>* catenary) {
  const auto m = static_cast<Eigen::Index>(cables.size());
  if (chords.lengths.size() != m || chords.directions.cols() != m || chords.relative_anchors.cols() != m ||
      chords.exit_points.cols() != m || chords.anchors.cols() != m || tension.size() != m) {
    throw std::invalid_argument("platform_stiffness: chords have " + std::to_string(chords.lengths.size()) +
                                " cables and tension " + std::to_string(tension.size()) + " values, for " +
                                std::to_string(m) + " cables");
  }
  PlatformStiffness out;
  out.axial_stiffness = CableVector::Zero(m);
  // Columns w_i = [u_i; r_i × u_i] (W's), v_p,i = [p_i; r_i × p_i] and v_q,i = [q_i; r_i × q_i]:
  // J_iᵀ (α u uᵀ + u pᵀ + q uᵀ) J_i = α w wᵀ + w v_pᵀ + v_q wᵀ, summed as matrix products.
  WrenchMatrix w = WrenchMatrix::Zero(6, m), vp = WrenchMatrix::Zero(6, m), vq = WrenchMatrix::Zero(6, m);
  CableVector along_minus_alpha = CableVector::Zero(m);
  // Σ β J_iᵀ J_i = [Σβ 1, -[Σβ r]×; [Σβ r]×, Σβ (|r|² 1 - r rᵀ)] and the anchors turning,
  // -[F]×[r]× = (F·r) 1 - r Fᵀ.
  double beta = 0, beta_r2 = 0, force_r = 0;
  Vec3 beta_r = Vec3::Zero();
  Mat3 beta_rr = Mat3::Zero(), r_force = Mat3::Zero();
  Mat6 general = Mat6::Zero();
  bool any_p = false, any_general = false;
  for (Eigen::Index i = 0; i < m; ++i) {
    const CableProperties& cable = cables[static_cast<std::size_t>(i)];
    const double t = tension[i];
    const double l = chords.lengths[i];
    const Vec3 u = chords.directions.col(i);
    const bool hefty_taut =
        model == CableModel::Straight || 0.5 * cable.weight_per_length * l / t <= kHeftySlackSpanRatio;
    if (!(t > 0) || !(l > kShortestChord) || !hefty_taut) {
      out.slack_mask |= 1u << i;
      continue;
    }
    CableTerm term;
    bool done = false;
    if (model == CableModel::Catenary) {
      CatenarySolution solved;
      const CatenarySolution* s = catenary != nullptr ? &(*catenary)[static_cast<std::size_t>(i)] : nullptr;
      if (s == nullptr) {
        const Vec3 d = chords.anchors.col(i) - chords.exit_points.col(i);
        // The horizontal span as cable_state() computes it, so the two solve the same problem.
        solved = solve_catenary_for_tension(std::sqrt(d.x() * d.x() + d.y() * d.y()), d.z(), t,
                                            cable.weight_per_length, cable.young_modulus * cable.area);
        s = &solved;
      }
      if (s->slack) {
        out.slack_mask |= 1u << i;
        continue;
      }
      if (!s->converged) out.converged = false;
      done = s->converged && catenary_term(chords.exit_points.col(i), chords.anchors.col(i), *s, cable, term);
    }
    if (!done) {
      term = hefty_term(u, l, t, cable.young_modulus * cable.area,
                        model == CableModel::Straight ? 0.0 : cable.weight_per_length);
    }
    const Vec3 r = chords.relative_anchors.col(i);
    w.col(i) << u, r.cross(u);
    const double k = term.along(u);
    out.axial_stiffness[i] = k;
    along_minus_alpha[i] = k - term.alpha;
    if (term.p != Vec3::Zero() || term.q != Vec3::Zero()) {
      any_p = true;
      vp.col(i) << term.p, r.cross(term.p);
      vq.col(i) << term.q, r.cross(term.q);
    }
    if (term.has_general) {
      any_general = true;
      const Mat3 rx = cross_matrix(r);
      const Mat3 g_rx = term.general * rx;
      general.topLeftCorner<3, 3>() += term.general;
      general.topRightCorner<3, 3>() -= g_rx;
      general.bottomLeftCorner<3, 3>() += rx * term.general;
      general.bottomRightCorner<3, 3>() -= rx * g_rx;
    }
    beta += term.beta;
    beta_r += term.beta * r;
    beta_rr.noalias() += (term.beta * r) * r.transpose();
    beta_r2 += term.beta * r.squaredNorm();
    force_r += term.force.dot(r);
    r_force.noalias() += r * term.force.transpose();
  }
  // Coefficient-wise products: at 6 x m x 6 the blocked matrix product only packs and unpacks.
  const WrenchMatrix wk = w * out.axial_stiffness.asDiagonal();
  out.elastic.noalias() = wk.lazyProduct(w.transpose());
  Mat6& g = out.geometric;
  const WrenchMatrix wa = w * (-along_minus_alpha).asDiagonal();
  g.noalias() = wa.lazyProduct(w.transpose());
  if (any_p) {
    g.noalias() += w.lazyProduct(vp.transpose());
    g.noalias() += vq.lazyProduct(w.transpose());
  }
  if (any_general) g += general;
  const Mat3 beta_rx = cross_matrix(beta_r);
  g.topLeftCorner<3, 3>().diagonal().array() += beta;
  g.topRightCorner<3, 3>() -= beta_rx;
  g.bottomLeftCorner<3, 3>() += beta_rx;
  g.bottomRightCorner<3, 3>() -= beta_rr + r_force;
  g.bottomRightCorner<3, 3>().diagonal().array() += beta_r2 + force_r;
  out.matrix = out.elastic + out.geometric;
  return out;
}

Mat6 weight_stiffness(const PlatformInertia& platform, const Mat3& rotation, double gravity) {
  const Vec3 weight(0.0, 0.0, -platform.mass * gravity);
  const Vec3 offset = rotation * platform.center_of_mass;
  Mat6 k = Mat6::Zero();
  k.bottomRightCorner<3, 3>() = -cross_matrix(weight) * cross_matrix(offset);
  return k;
}

PlatformStiffness platform_stiffness(const CellGeometry& geometry, const CableChords& chords,
                                     const Pose& pose, const CableVector& tension, CableModel model,
                                     const std::array<CatenarySolution, kMaxCables>* catenary,
                                     double gravity) {
  const int m = geometry.cable_count();
  if (m > kMaxCables) {
    throw std::invalid_argument("platform_stiffness: " + std::to_string(m) + " cables, at most " +
                                std::to_string(kMaxCables));
  }
  std::array<CableProperties, kMaxCables> cables{};
  for (int i = 0; i < m; ++i) cables[static_cast<std::size_t>(i)] = geometry.cable(i);
  PlatformStiffness out =
      platform_stiffness(chords, std::span<const CableProperties>(cables.data(), static_cast<std::size_t>(m)),
                         tension, model, catenary);
  // A centre of mass on O_p (the paper cell's) has no term and needs no rotation matrix.
  if (geometry.platform().center_of_mass != Vec3::Zero()) {
    out.load = weight_stiffness(geometry.platform(), rotation_matrix(pose.angles), gravity);
    out.matrix += out.load;
  }
  return out;
}

double characteristic_length(const CablePoints& anchors_platform) {
  const double largest = anchors_platform.cols() > 0 ? anchors_platform.colwise().norm().maxCoeff() : 0.0;
  return largest > 0 ? largest : 1.0;
}

ReferenceWrench reference_wrench(const Vec6& external_wrench) {
  ReferenceWrench reference;
  const double force = external_wrench.head<3>().norm();
  const double moment = external_wrench.tail<3>().norm();
  if (force > 0) reference.force = force;
  if (moment > 0) reference.moment = moment;
  return reference;
}

namespace {
// Largest singular value of a 3 x 3 block: sqrt of the largest eigenvalue of BᵀB (closed form).
double largest_singular_value(const Mat3& b) {
  Eigen::SelfAdjointEigenSolver<Mat3> es;
  es.computeDirect(b.transpose() * b, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(es.eigenvalues()[2], 0.0));
}
}  // namespace

StiffnessIndices stiffness_indices(const Mat6& stiffness, double characteristic_length,
                                   const ReferenceWrench& reference) {
  if (!(std::isfinite(characteristic_length) && characteristic_length > 0)) {
    throw std::invalid_argument("stiffness_indices: characteristic_length = " +
                                number(characteristic_length) + " (must be a finite length > 0, m)");
  }
  if (!(std::isfinite(reference.force) && reference.force >= 0)) {
    throw std::invalid_argument("stiffness_indices: reference force = " + number(reference.force) +
                                " (must be finite and >= 0, N)");
  }
  if (!(std::isfinite(reference.moment) && reference.moment >= 0)) {
    throw std::invalid_argument("stiffness_indices: reference moment = " + number(reference.moment) +
                                " (must be finite and >= 0, N m)");
  }
  StiffnessIndices out;
  if (!stiffness.allFinite()) {
    out.min_eigenvalue = out.max_eigenvalue = std::numeric_limits<double>::quiet_NaN();
    out.displacement = out.rotation = std::numeric_limits<double>::infinity();
    return out;
  }
  const double inv = 1.0 / characteristic_length;
  Mat6 scaled = stiffness;
  scaled.topRightCorner<3, 3>() *= inv;
  scaled.bottomLeftCorner<3, 3>() *= inv;
  scaled.bottomRightCorner<3, 3>() *= inv * inv;
  const Mat6 symmetric = 0.5 * (scaled + scaled.transpose());
  const Eigen::SelfAdjointEigenSolver<Mat6> es(symmetric);
  out.min_eigenvalue = es.eigenvalues()[0];
  out.max_eigenvalue = es.eigenvalues()[5];
  out.softest_direction = es.eigenvectors().col(0);
  out.stable = out.min_eigenvalue > 0;
  if (!out.stable) {
    out.displacement = out.rotation = std::numeric_limits<double>::infinity();
    return out;
  }
  const Mat6 compliance = stiffness.partialPivLu().inverse();
  out.displacement = reference.force * largest_singular_value(compliance.topLeftCorner<3, 3>());
  out.rotation = reference.moment * largest_singular_value(compliance.bottomRightCorner<3, 3>());
  return out;
}

}  // namespace cablecell::compute
