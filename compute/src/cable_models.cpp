// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/cable_models.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace cablecell::compute {
namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

[[noreturn]] void fail(const char* function, const char* name, double value, const char* requirement) {
  throw std::invalid_argument(std::string(function) + ": " + name + " = " + number(value) + " (" +
                              requirement + ")");
}

void require_finite(const char* function, const char* name, double value) {
  if (!std::isfinite(value)) fail(function, name, value, "must be a finite number");
}

void require_properties(const char* function, double w, double ea) {
  if (!(std::isfinite(w) && w >= 0)) fail(function, "w", w, "weight per length must be finite and >= 0");
  if (!(ea > 0)) fail(function, "ea", ea, "axial stiffness E·A0 must be > 0");
}

// Newton stops when the end point is within this relative distance of B...
constexpr double kResidualTolerance = 1e-11;
// ...or when a full step is this small (relative): convergence is quadratic, so the point after
// it is far closer than kResidualTolerance and evaluating it again would only cost time.
constexpr double kStepTolerance = 1e-6;
constexpr int kMaxIterations = 50;
// w x / (2 fx) above this is a loop sinh(30)/30 ~ 1e11 times longer than its span: slack, and
// the closed form would overflow a little further on.
constexpr double kSlackSpanRatio = 30.0;
// A chord closer to vertical than this cosine is solved at this cosine: the equations depend on
// cos θ only through O(cos² θ) terms, so the result is the vertical limit to machine precision,
// and products like fx² stay clear of underflow.
constexpr double kVerticalCosine = 1e-100;

// sinh(t)/t, exact at t = 0. The series (to t⁸, error < t¹⁰/4e7 ≈ 3e-18 for |t| < 0.1) also
// spares the exp inside sinh on the hot path, where t = w L0 / T is about 0.005.
double sinhc(double t) {
  if (std::abs(t) >= 0.1) return std::sinh(t) / t;
  const double t2 = t * t;
  return 1.0 + t2 * (1.0 / 6.0 + t2 * (1.0 / 120.0 + t2 * (1.0 / 5040.0 + t2 * (1.0 / 362880.0))));
}
// log(1 + y)/y, exact at y = 0.
double log1p_ratio(double y) { return y == 0.0 ? 1.0 : std::log1p(y) / y; }

// (asinh(v1/h) - asinh(v0/h)) / w along a piece of unstrained length s, where v1 = v0 + w s.
// When v0 and v1 have the same sign the difference is written as a log1p of a quantity
// proportional to w s, so it keeps full precision as w → 0 (and w = 0 gives s/T, the straight
// cable); with opposite signs both asinh terms add and nothing cancels.
double asinh_difference_per_weight(double h, double v0, double v1, double t0, double t1, double s, double w) {
  const double mean_ratio = (v1 + v0) / (t1 + t0);
  double q = 0;
  if (v0 >= 0) {
    q = (1.0 + mean_ratio) / (v0 + t0);
  } else if (v1 <= 0) {
    q = (1.0 - mean_ratio) / (t1 - v1);
  } else {
    return (std::asinh(v1 / h) - std::asinh(v0 / h)) / w;  // v1 > v0, so w > 0 here
  }
  return s * q * log1p_ratio(w * s * q);
}

// Position, relative to A, of the point at unstrained arc length s from A. h = fx, va = vertical
// component of the tension at A (fz - w L0). (T1 - T0)/w is written as s (v1 + v0)/(T1 + T0).
CatenaryEnd point_at(double h, double va, double s, double w, double ea) {
  const double vs = va + w * s;
  const double ta = std::sqrt(h * h + va * va);
  const double ts = std::sqrt(h * h + vs * vs);
  const double sum = ts + ta;
  CatenaryEnd p;
  p.z = s * ((va + vs) / (2.0 * ea) + (sum > 0 ? (vs + va) / sum : 0.0));
  p.x = h > 0 ? h * (s / ea + asinh_difference_per_weight(h, va, vs, ta, ts, s, w)) : 0.0;
  return p;
}

struct Evaluation {
  double x = 0, z = 0;
  Eigen::Matrix2d jacobian = Eigen::Matrix2d::Zero();  // d(x, z)/d(fz, l0)
  double tension_platform = 0, tension_exit = 0;
};

Evaluation evaluate(double h, double fz, double l0, double w, double ea) {
  const double vb = fz;
  const double va = fz - w * l0;
  const double tb = std::sqrt(h * h + vb * vb);
  const double ta = std::sqrt(h * h + va * va);
  const double mean_ratio = (vb + va) / (tb + ta);
  const double e = asinh_difference_per_weight(h, va, vb, ta, tb, l0, w);
  const double compliance = 1.0 / ea;
  const double inv_ta = 1.0 / ta;
  const double inv_tatb = inv_ta / tb;
  Evaluation r;
  r.x = h * (l0 * compliance + e);
  r.z = l0 * (0.5 * (va + vb) * compliance + mean_ratio);
  r.tension_platform = tb;
  r.tension_exit = ta;
  // (1/w)(1/Tb - 1/Ta) = -L0 (vb + va) / ((Tb + Ta) Ta Tb); (1/w)(vb/Tb - va/Ta) = h² sinh(w e)/(w Ta Tb).
  r.jacobian(0, 0) = -h * l0 * mean_ratio * inv_tatb;
  r.jacobian(0, 1) = h * (compliance + inv_ta);
  r.jacobian(1, 0) = l0 * compliance + h * h * e * sinhc(w * e) * inv_tatb;
  r.jacobian(1, 1) = va * (compliance + inv_ta);
  return r;
}

// Largest distance of the curve from the chord AB, perpendicular to it. The farthest point is
// where the curve's slope dz/dx = v/h equals the chord's, so v(s*) = h z_B / x_B.
double catenary_sag(double h, double fz, double l0, double w, double ea, double x, double z, double chord) {
  if (w <= 0 || x <= 0 || chord <= 0 || h <= 0) return 0.0;
  const double va = fz - w * l0;
  const double s_star = std::clamp((h * z / x - va) / w, 0.0, l0);
  const CatenaryEnd p = point_at(h, va, s_star, w, ea);
  return std::max(0.0, (z * p.x - p.z * x) / chord);
}

bool usable_guess(const CatenarySolution* guess) {
  return guess != nullptr && guess->converged && std::isfinite(guess->fz) &&
         std::isfinite(guess->unstrained_length) && guess->unstrained_length > 0;
}

// The general case, x > 0 and h > 0 (inputs already validated).
CatenarySolution solve_taut(double x, double z, double h, double w, double ea,
                            const CatenarySolution* guess) {
  CatenarySolution out;
  out.fx = h;
  const double span_ratio = w * x / (2.0 * h);
  if (!(span_ratio <= kSlackSpanRatio)) {
    out.slack = true;
    return out;
  }
  const double chord = std::sqrt(x * x + z * z);

  double fz = 0, l0 = 0;
  if (usable_guess(guess)) {
    fz = guess->fz;
    l0 = guess->unstrained_length;
  } else {
    // Inextensible catenary through A and B: z = K sinh m, L = K cosh m with
    // K = (2h/w) sinh(w x / 2h); the slopes at the ends are sinh(m ± w x / 2h).
    const double k = x * sinhc(span_ratio);
    const double m = std::asinh(z / k);
    const double vb = h * std::sinh(m + span_ratio);
    const double va = h * std::sinh(m - span_ratio);
    const double mean_tension = 0.5 * (std::sqrt(h * h + vb * vb) + std::sqrt(h * h + va * va));
    fz = vb;
    l0 = std::sqrt(z * z + k * k) / (1.0 + mean_tension / ea);
  }

  const double inv_x = 1.0 / x, inv_chord = 1.0 / chord;
  auto scaled_norm = [&](const Evaluation& e) {
    const double rx = (e.x - x) * inv_x;
    const double rz = (e.z - z) * inv_chord;
    return rx * rx + rz * rz;
  };
  auto close_enough = [&](const Evaluation& e) {
    return std::abs(e.x - x) <= kResidualTolerance * x && std::abs(e.z - z) <= kResidualTolerance * chord;
  };

  Evaluation e = evaluate(h, fz, l0, w, ea);
  double norm = scaled_norm(e);
  int iterations = 0;
  bool converged = false;
  for (; iterations < kMaxIterations; ++iterations) {
    if (!std::isfinite(norm)) break;
    if (close_enough(e)) {
      converged = true;
      break;
    }
    const Eigen::Matrix2d& j = e.jacobian;
    const double det = j(0, 0) * j(1, 1) - j(0, 1) * j(1, 0);
    if (!(std::abs(det) > 0) || !std::isfinite(det)) break;
    const double rx = e.x - x, rz = e.z - z;
    const double dfz = -(j(1, 1) * rx - j(0, 1) * rz) / det;
    const double dl0 = -(-j(1, 0) * rx + j(0, 0) * rz) / det;
    const double force_scale = std::max(e.tension_platform, e.tension_exit);
    if (std::abs(dfz) <= kStepTolerance * force_scale && std::abs(dl0) <= kStepTolerance * l0 &&
        l0 + dl0 > 0) {
      fz += dfz;
      l0 += dl0;
      const double va = fz - w * l0;
      e.tension_platform = std::sqrt(h * h + fz * fz);
      e.tension_exit = std::sqrt(h * h + va * va);
      ++iterations;
      converged = true;
      break;
    }
    // Backtrack until the residual shrinks; L0 must stay positive.
    double step = 1.0;
    Evaluation trial;
    double trial_norm = std::numeric_limits<double>::infinity();
    for (int halvings = 0; halvings < 30; ++halvings, step *= 0.5) {
      if (l0 + step * dl0 <= 0) continue;
      trial = evaluate(h, fz + step * dfz, l0 + step * dl0, w, ea);
      trial_norm = scaled_norm(trial);
      if (trial_norm < norm) break;
    }
    if (!std::isfinite(trial_norm)) break;
    fz += step * dfz;
    l0 += step * dl0;
    e = trial;
    norm = trial_norm;
  }

  if (!converged && usable_guess(guess)) return solve_taut(x, z, h, w, ea, nullptr);  // a bad warm start
  out.iterations = iterations;
  out.converged = converged;
  if (std::isfinite(fz) && std::isfinite(l0) && std::isfinite(e.tension_platform) &&
      std::isfinite(e.tension_exit)) {
    out.fz = fz;
    out.unstrained_length = l0;
    out.tension_platform = e.tension_platform;
    out.tension_exit = e.tension_exit;
    if (converged) out.sag = catenary_sag(h, fz, l0, w, ea, x, z, chord);
  } else {
    out.converged = false;
  }
  return out;
}

}  // namespace

// ------------------------------------------------------------------------------ catenary

CatenaryEnd catenary_end(double fx, double fz, double l0, double w, double ea) {
  constexpr const char* f = "catenary_end";
  require_finite(f, "fz", fz);
  if (!(std::isfinite(fx) && fx > 0)) fail(f, "fx", fx, "horizontal force must be finite and > 0");
  if (!(std::isfinite(l0) && l0 >= 0)) fail(f, "l0", l0, "unstrained length must be finite and >= 0");
  require_properties(f, w, ea);
  const Evaluation e = evaluate(fx, fz, l0, w, ea);
  return {e.x, e.z};
}

Eigen::Matrix2d catenary_jacobian(double fx, double fz, double l0, double w, double ea) {
  constexpr const char* f = "catenary_jacobian";
  require_finite(f, "fz", fz);
  if (!(std::isfinite(fx) && fx > 0)) fail(f, "fx", fx, "horizontal force must be finite and > 0");
  if (!(std::isfinite(l0) && l0 >= 0)) fail(f, "l0", l0, "unstrained length must be finite and >= 0");
  require_properties(f, w, ea);
  return evaluate(fx, fz, l0, w, ea).jacobian;
}

CatenarySolution solve_catenary(double x, double z, double fx, double w, double ea,
                                const CatenarySolution* guess) {
  constexpr const char* f = "solve_catenary";
  if (!(std::isfinite(x) && x >= 0))
    fail(f, "x", x, "horizontal distance from A to B must be finite and >= 0");
  require_finite(f, "z", z);
  require_finite(f, "fx", fx);
  require_properties(f, w, ea);
  if (fx <= 0) {
    CatenarySolution out;
    out.fx = fx;
    out.slack = true;
    return out;
  }
  if (x == 0) {
    // Every taut curve with fx > 0 moves away from A horizontally: no solution, and a vertical
    // chord needs the tension (solve_catenary_for_tension).
    CatenarySolution out;
    out.fx = fx;
    return out;
  }
  return solve_taut(x, z, fx, w, ea, guess);
}

CatenarySolution solve_catenary_for_tension(double x, double z, double chord_tension, double w, double ea,
                                            const CatenarySolution* guess) {
  constexpr const char* f = "solve_catenary_for_tension";
  if (!(std::isfinite(x) && x >= 0))
    fail(f, "x", x, "horizontal distance from A to B must be finite and >= 0");
  require_finite(f, "z", z);
  require_finite(f, "chord_tension", chord_tension);
  require_properties(f, w, ea);
  const double chord = std::sqrt(x * x + z * z);
  CatenarySolution out;
  if (chord_tension <= 0) {
    out.slack = true;
    return out;
  }
  if (chord == 0) return out;  // A on B: no cable to solve
  const double cosine = x / chord;
  if (cosine >= kVerticalCosine) return solve_taut(x, z, chord_tension * cosine, w, ea, guess);
  out = solve_taut(chord * kVerticalCosine, z, chord_tension * kVerticalCosine, w, ea, guess);
  out.fx = 0;  // the vertical limit: the curve is the vertical segment
  out.sag = 0;
  return out;
}

std::vector<CatenaryEnd> catenary_points(const CatenarySolution& s, double w, double ea, int count) {
  constexpr const char* f = "catenary_points";
  if (count < 2) fail(f, "count", count, "at least 2 points");
  require_properties(f, w, ea);
  require_finite(f, "fx", s.fx);
  require_finite(f, "fz", s.fz);
  if (!(std::isfinite(s.unstrained_length) && s.unstrained_length >= 0)) {
    fail(f, "unstrained_length", s.unstrained_length, "must be finite and >= 0");
  }
  const double h = std::max(s.fx, 0.0);
  const double va = s.fz - w * s.unstrained_length;
  std::vector<CatenaryEnd> points(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    const double arc = s.unstrained_length * static_cast<double>(k) / static_cast<double>(count - 1);
    points[static_cast<std::size_t>(k)] = point_at(h, va, arc, w, ea);
  }
  return points;
}

// ------------------------------------------------------------------------------ cell level

namespace {

void require_cables(const char* function, const CellGeometry& geometry, const CableChords& chords) {
  const int m = geometry.cable_count();
  if (chords.lengths.size() != m || chords.directions.cols() != m || chords.relative_anchors.cols() != m ||
      chords.exit_points.cols() != m || chords.anchors.cols() != m) {
    throw std::invalid_argument(std::string(function) + ": chords have " +
                                std::to_string(chords.lengths.size()) + " cables, the cell has " +
                                std::to_string(m));
  }
}

// Horizontal part of the unit chord vector u (cos θ) and its vertical part u_z (sin θ).
struct ChordAngles {
  double cosine, sine;
};
ChordAngles chord_angles(const CableChords& chords, Eigen::Index i) {
  const auto u = chords.directions.col(i);
  return {std::sqrt(u.x() * u.x() + u.y() * u.y()), u.z()};
}

// Hefty end tensions: τ_B = |τ u - (w l/2) e_z|, τ_A = |τ u + (w l/2) e_z|.
void hefty_end_tensions(double tension, double half_weight, ChordAngles a, double& platform, double& exit) {
  const double horizontal = tension * a.cosine;
  const double vertical = tension * a.sine;
  platform = std::sqrt(horizontal * horizontal + (vertical - half_weight) * (vertical - half_weight));
  exit = std::sqrt(horizontal * horizontal + (vertical + half_weight) * (vertical + half_weight));
}

}  // namespace

CableLoading cable_loading(const CellGeometry& geometry, const CableChords& chords, CableModel model) {
  require_cables("cable_loading", geometry, chords);
  const int m = geometry.cable_count();
  CableLoading loading;
  loading.chord_min.resize(m);
  loading.chord_max.resize(m);
  for (int i = 0; i < m; ++i) {
    const CableProperties& cable = geometry.cable(i);
    if (model == CableModel::Straight) {
      loading.chord_min[i] = cable.tension_min;
      loading.chord_max[i] = cable.tension_max;
      continue;
    }
    // Hefty (the catenary runs its tension distribution with the hefty loading too).
    const double h = 0.5 * cable.weight_per_length * chords.lengths[i];
    const Vec3 load(0.0, 0.0, -h);
    loading.weight_wrench.head<3>() += load;
    loading.weight_wrench.tail<3>() += chords.relative_anchors.col(i).cross(load);

    const ChordAngles a = chord_angles(chords, i);
    const double hc2 = (h * a.cosine) * (h * a.cosine);
    // τ_B² = τ² - 2 τ h sinθ + h² >= τ_min²: the larger root (rising branch of τ_B).
    const double platform_root =
        h * a.sine + std::sqrt(std::max(cable.tension_min * cable.tension_min - hc2, 0.0));
    // τ_A² = τ² + 2 τ h sinθ + h² <= τ_max²: between the roots -h sinθ ± sqrt(τ_max² - h² cos²θ).
    const double exit_discriminant = cable.tension_max * cable.tension_max - hc2;
    if (exit_discriminant >= 0) {
      const double root = std::sqrt(exit_discriminant);
      loading.chord_min[i] = std::max({0.0, platform_root, -h * a.sine - root});
      loading.chord_max[i] = -h * a.sine + root;
    } else {
      loading.chord_min[i] = std::max(0.0, platform_root);
      loading.chord_max[i] = -1.0;  // empty: the cable cannot even carry its own weight within τ_max
    }
  }
  return loading;
}

CableState cable_state(const CellGeometry& geometry, const CableChords& chords, const CableVector& tension,
                       CableModel model) {
  return cable_state(geometry, chords, tension, model, nullptr);
}

CableState cable_state(const CellGeometry& geometry, const CableChords& chords, const CableVector& tension,
                       CableModel model, std::array<CatenarySolution, kMaxCables>* catenary) {
  require_cables("cable_state", geometry, chords);
  const int m = geometry.cable_count();
  if (tension.size() != m) {
    throw std::invalid_argument("cable_state: tension has " + std::to_string(tension.size()) +
                                " values, the cell has " + std::to_string(m) + " cables");
  }
  CableState state;
  state.tension_platform.resize(m);
  state.tension_exit.resize(m);
  state.chord_length = chords.lengths;
  state.unstrained_length.resize(m);
  state.sag.resize(m);
  for (int i = 0; i < m; ++i) {
    const CableProperties& cable = geometry.cable(i);
    const double t = tension[i];
    const double l = chords.lengths[i];
    const double ea = cable.young_modulus * cable.area;
    const double w = cable.weight_per_length;
    const ChordAngles a = chord_angles(chords, i);
    const bool taut = t > 0;
    if (!taut) state.slack_mask |= 1u << i;

    if (model == CableModel::Straight) {
      state.tension_platform[i] = t;
      state.tension_exit[i] = t;
      state.unstrained_length[i] = taut ? l / (1.0 + t / ea) : l;
      state.sag[i] = 0;
      continue;
    }
    const double h = 0.5 * w * l;
    if (model == CableModel::Hefty) {
      hefty_end_tensions(t, h, a, state.tension_platform[i], state.tension_exit[i]);
      // The catenary's slack test, w x / (2 fx) = w l / (2 τ) past kSlackSpanRatio: beyond it the
      // parabola's length and sag mean nothing (and overflow as τ → 0).
      const bool hefty_taut = taut && 0.5 * w * l / t <= kSlackSpanRatio;
      if (taut && !hefty_taut) state.slack_mask |= 1u << i;
      if (hefty_taut) {
        const double ratio = w * l * a.cosine / t;
        state.unstrained_length[i] = l * (1.0 + ratio * ratio / 24.0) / (1.0 + t / ea);
        state.sag[i] = ratio * l / 8.0;
      } else {
        state.unstrained_length[i] = l;
        state.sag[i] = 0;
      }
      continue;
    }

    // Catenary, in the vertical plane through A and B.
    const Vec3 d = chords.anchors.col(i) - chords.exit_points.col(i);
    const double x = std::sqrt(d.x() * d.x() + d.y() * d.y());
    const CatenarySolution* guess = catenary != nullptr ? &(*catenary)[static_cast<std::size_t>(i)] : nullptr;
    CatenarySolution s;
    if (taut) {
      s = solve_catenary_for_tension(x, d.z(), t, w, ea, guess);
    } else {
      s.slack = true;
    }
    if (catenary != nullptr) (*catenary)[static_cast<std::size_t>(i)] = s;
    if (s.slack) state.slack_mask |= 1u << i;
    if (s.converged && !s.slack) {
      state.tension_platform[i] = s.tension_platform;
      state.tension_exit[i] = s.tension_exit;
      state.unstrained_length[i] = s.unstrained_length;
      state.sag[i] = s.sag;
    } else {
      state.converged = false;
      // The hefty end tensions: finite, and the best estimate left.
      hefty_end_tensions(t, h, a, state.tension_platform[i], state.tension_exit[i]);
      state.unstrained_length[i] = l;
      state.sag[i] = 0;
    }
  }
  return state;
}

}  // namespace cablecell::compute
