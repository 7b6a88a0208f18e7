// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/model/validation.hpp"

#include "cablecell/model/drive_rule.hpp"
#include "cablecell/model/field_table.hpp"
#include "cablecell/model/units.hpp"

#include "cablecell/model/mesh.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

namespace cablecell::model {
namespace {

std::string number_text(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

std::string vector_text(const Vec3& v) {
  return "[" + number_text(v.x()) + ", " + number_text(v.y()) + ", " + number_text(v.z()) + "]";
}

std::string index(std::size_t i) { return "/" + std::to_string(i); }

bool id_text_ok(const std::string& id) {
  const auto plain = [](unsigned char c) { return std::isalnum(c) != 0 && c < 0x80; };
  if (id.size() > kMaxIdLength || !plain(static_cast<unsigned char>(id.front()))) return false;
  return std::all_of(id.begin(), id.end(), [&](char c) {
    const auto u = static_cast<unsigned char>(c);
    return plain(u) || c == '.' || c == '_' || c == '-';
  });
}

// Accumulates problems; every check names the field as the file names it.
class Checker {
 public:
  explicit Checker(Problems& out) : out_(out) {}

  void add(std::string pointer, std::string value, std::string message) {
    out_.push_back(Problem{std::move(pointer), std::move(value), std::move(message)});
  }

  bool finite(const std::string& pointer, double v, const char* display_unit = "") {
    if (std::isfinite(v)) return true;
    add(pointer, number_text(v), std::string("must be a finite number") + display_unit);
    return false;
  }

  // A coordinate or signed length: finite and not absurdly large.
  bool coordinate(const std::string& pointer, double v) {
    if (!finite(pointer, v)) return false;
    if (std::abs(v) > kMaxLength) {
      add(pointer, number_text(v),
          "must be at most " + number_text(kMaxLength) + " m in size (lengths are in metres)");
      return false;
    }
    return true;
  }

  void coordinates(const std::string& pointer, const Vec3& v) {
    for (int i = 0; i < 3; ++i) coordinate(pointer + index(static_cast<std::size_t>(i)), v[i]);
  }

  // A length that must be > 0 (or >= 0 when zero_allowed).
  bool length(const std::string& pointer, double v, bool zero_allowed = false) {
    if (!coordinate(pointer, v)) return false;
    if (zero_allowed ? v < 0 : v <= 0) {
      add(pointer, number_text(v), zero_allowed ? "must be >= 0 m" : "must be > 0 m (a length)");
      return false;
    }
    return true;
  }

  // Any other strictly positive physical quantity.
  bool positive(const std::string& pointer, double v, const std::string& what) {
    if (!finite(pointer, v)) return false;
    if (v <= 0) {
      add(pointer, number_text(v), "must be > 0 (" + what + ")");
      return false;
    }
    return true;
  }

  // A finite value of at most `max` in size; `what` names the quantity and its unit.
  bool bounded(const std::string& pointer, double v, double max, const std::string& what) {
    if (!finite(pointer, v)) return false;
    if (std::abs(v) > max) {
      add(pointer, number_text(v), "must be at most " + number_text(max) + " in size (" + what + ")");
      return false;
    }
    return true;
  }

  bool non_negative(const std::string& pointer, double v, const std::string& what) {
    if (!finite(pointer, v)) return false;
    if (v < 0) {
      add(pointer, number_text(v), "must be >= 0 (" + what + ")");
      return false;
    }
    return true;
  }

  bool within(const std::string& pointer, double v, double min, double max, const char* unit) {
    if (v >= min && v <= max) return true;
    add(pointer, number_text(v),
        "must be between " + number_text(min) + " and " + number_text(max) + " " + unit);
    return false;
  }

  // Angles are radians in memory and degrees in the file: show what the file shows.
  bool angle(const std::string& pointer, double radians) {
    if (!finite(pointer, radians, " (degrees)")) return false;
    const double degrees = degrees_from_radians(radians);
    if (std::abs(degrees) > kMaxAngleDegrees) {
      add(pointer, number_text(degrees),
          "must be at most " + number_text(kMaxAngleDegrees) + " degrees in size (angles are in degrees)");
      return false;
    }
    return true;
  }
  void angles(const std::string& pointer, const Vec3& radians) {
    for (int i = 0; i < 3; ++i) angle(pointer + index(static_cast<std::size_t>(i)), radians[i]);
  }

  void id(const std::string& pointer, const std::string& value) {
    if (value.empty()) {
      add(pointer, "\"\"", "must be a non-empty id");
      return;
    }
    if (!id_text_ok(value)) {
      add(pointer, json_quoted(value.size() > 60 ? value.substr(0, 57) + "..." : value),
          "must be 1 to " + std::to_string(kMaxIdLength) +
              " letters, digits, '.', '_' or '-', starting with a letter or digit (ids name columns of "
              "setpoints.csv and joints of ROS 2 files)");
      return;
    }
    const auto [it, inserted] = ids_.emplace(value, pointer);
    if (!inserted) {
      add(pointer, json_quoted(value),
          "duplicate id: already used by " + it->second + " (ids are unique across the cell)");
    }
  }

  // The 3x3 inertia about the centre of mass must be symmetric positive definite.
  void inertia(const std::string& pointer, const Mat3& m) {
    // The table limits the diagonal the editor offers; every entry has the same bound.
    const double max = field_spec(FieldGroup::Platform, "inertia.xx").limits.max;
    bool ok = true;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        ok = bounded(pointer + index(static_cast<std::size_t>(r)) + index(static_cast<std::size_t>(c)),
                     m(r, c), max, "an inertia in kg m²") &&
             ok;
      }
    }
    if (!ok) return;
    const double scale = std::max(m.cwiseAbs().maxCoeff(), 1e-300);
    if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
      add(pointer, "", "must be symmetric (kg m², about the centre of mass)");
      return;
    }
    const Eigen::SelfAdjointEigenSolver<Mat3> solver(m, Eigen::EigenvaluesOnly);
    if (solver.eigenvalues().minCoeff() <= 0) {
      add(pointer, "smallest principal moment " + number_text(solver.eigenvalues().minCoeff()),
          "must be positive definite (every principal moment > 0 kg m²)");
    }
  }

  void range(const std::string& pointer, const Range& r, bool angle, bool is_length) {
    const auto show = [&](double v) { return number_text(angle ? degrees_from_radians(v) : v); };
    bool ok = angle ? this->angle(pointer + "/min", r.min) : finite(pointer + "/min", r.min);
    ok = (angle ? this->angle(pointer + "/max", r.max) : finite(pointer + "/max", r.max)) && ok;
    if (ok && is_length) {
      ok = coordinate(pointer + "/min", r.min) && ok;
      ok = coordinate(pointer + "/max", r.max) && ok;
    }
    if (r.samples < 1) {
      add(pointer + "/samples", std::to_string(r.samples), "must be >= 1");
    } else if (ok && r.samples == 1 && r.min != r.max) {
      add(pointer + "/samples", "1",
          "one sample needs min == max (here min " + show(r.min) + ", max " + show(r.max) +
              "); use samples >= 2 to sample the interval");
    }
    if (ok && r.min > r.max) {
      add(pointer + "/min", show(r.min), "must be <= max (" + show(r.max) + ")");
    }
  }

 private:
  Problems& out_;
  std::map<std::string, std::string, std::less<>> ids_;  // id -> pointer of its first use
};

std::filesystem::path resolve(const std::string& path, const std::filesystem::path& base_dir) {
  const std::filesystem::path p(path);
  return p.is_relative() && !base_dir.empty() ? base_dir / p : p;
}

// A mesh file read once for validation: why it cannot be used, or the box its vertices span
// (in the file's coordinates; none from the fallback reader, which only checks the file).
struct MeshInspection {
  std::optional<std::string> problem;
  std::optional<std::array<Vec3, 2>> bounds;  // lowest and highest vertex coordinates
};

MeshInspection inspect_mesh(const std::string& path, const std::filesystem::path& base_dir) {
  const auto file = resolve(path, base_dir);
  const auto mesh = read_mesh(file);
  if (mesh.ok()) {
    Vec3 low = Vec3::Constant(std::numeric_limits<double>::infinity()), high = -low;
    for (const auto& v : mesh.value->vertices) low = low.cwiseMin(v), high = high.cwiseMax(v);
    return {std::nullopt, std::array<Vec3, 2>{low, high}};
  }
  if (mesh.problems.empty()) return {"'" + file.string() + "' could not be read", std::nullopt};
  std::string why;
  for (const auto& p : mesh.problems) {
    if (!why.empty()) why += "; ";
    why += p.message;  // names the file (and line) already
  }
  return {why, std::nullopt};
}

// R = Rz·Ry·Rx, the cell's Euler angles (radians).
Mat3 euler_rotation(const Vec3& a) {
  return Mat3(Eigen::AngleAxisd(a.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(a.y(), Vec3::UnitY()) *
              Eigen::AngleAxisd(a.x(), Vec3::UnitX()));
}

// The axis-aligned world box around a placed shape: centre and half-extent.
struct WorldBox {
  Vec3 center, half;
};

// The world box of a shape whose own box (half-extents `half`) is turned by R and centred at
// `center`: |R| maps the half-extents onto the world axes.
WorldBox turned_box(const Vec3& center, const Mat3& r, const Vec3& half) {
  return {center, r.cwiseAbs() * half};
}

// Also the world box of the mesh's vertices, when the file and the placement are usable.
std::optional<WorldBox> check_mesh(Checker& check, const std::string& pointer, const MeshShape& mesh,
                                   const std::filesystem::path& base_dir) {
  std::optional<std::array<Vec3, 2>> bounds;
  if (mesh.path.empty()) {
    check.add(pointer + "/path", "\"\"", "must name an STL or OBJ file");
  } else {
    MeshInspection seen = inspect_mesh(mesh.path, base_dir);
    if (seen.problem) {
      check.add(pointer + "/path", json_quoted(mesh.path), "unreadable mesh: " + *seen.problem);
    } else {
      bounds = seen.bounds;
    }
  }
  check.coordinates(pointer + "/translation", mesh.translation);
  check.angles(pointer + "/rotation", mesh.rotation);
  check.positive(pointer + "/scale", mesh.scale, "a scale factor");
  if (!bounds || !mesh.translation.allFinite() || !mesh.rotation.allFinite() || !std::isfinite(mesh.scale) ||
      !(mesh.scale > 0))
    return std::nullopt;
  const Mat3 r = euler_rotation(mesh.rotation);  // world = R·(scale·v) + t
  const Vec3 middle = 0.5 * mesh.scale * ((*bounds)[0] + (*bounds)[1]);
  const Vec3 half = 0.5 * mesh.scale * ((*bounds)[1] - (*bounds)[0]);
  return turned_box(r * middle + mesh.translation, r, half);
}

void check_box(Checker& check, const std::string& pointer, const BoxShape& box) {
  check.coordinates(pointer + "/center", box.center);
  for (int i = 0; i < 3; ++i)
    check.length(pointer + "/size" + index(static_cast<std::size_t>(i)), box.size[i]);
  check.angles(pointer + "/rotation", box.rotation);
}

// Six digits for the walls and extents a reader compares (min_corner + size is rarely round).
std::string approx(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string approx(const Vec3& v) {
  return "[" + approx(v.x()) + ", " + approx(v.y()) + ", " + approx(v.z()) + "]";
}

// The building's volume, when its fields are usable (else they are reported on their own).
std::optional<std::array<Vec3, 2>> building_volume(const Building& b) {
  const Vec3 low = b.min_corner, high = b.max_corner();
  if (!low.allFinite() || !high.allFinite() || (b.size.array() <= 0).any()) return std::nullopt;
  return std::array<Vec3, 2>{low, high};
}

// Every obstacle must reach into the building: one wholly outside is a unit or sign slip
// (millimetres typed for metres), one that runs into a wall or the floor is a fair model. Judged
// by the shape's axis-aligned world box, which can only make it look larger.
void check_obstacle_placement(Checker& check, const Building& b, const std::string& pointer,
                              const std::string& value, const WorldBox& box) {
  const auto volume = building_volume(b);
  if (!volume || !box.center.allFinite() || !box.half.allFinite() || (box.half.array() < 0).any()) return;
  const Vec3 from = box.center - box.half, to = box.center + box.half;
  const Vec3 low = (*volume)[0], high = (*volume)[1];
  if ((to.array() < low.array()).any() || (from.array() > high.array()).any()) {
    check.add(pointer, value,
              "puts the obstacle wholly outside the building (from " + approx(low) + " to " + approx(high) +
                  " m; it reaches from " + approx(from) + " to " + approx(to) + " m)");
  }
}

void check_building(Checker& check, const Cell& cell, const std::filesystem::path& base_dir) {
  const auto& b = cell.building;
  check.coordinates("/building/min_corner", b.min_corner);
  for (int i = 0; i < 3; ++i) check.length("/building/size" + index(static_cast<std::size_t>(i)), b.size[i]);
  for (std::size_t k = 0; k < b.obstacles.size(); ++k) {
    const auto& o = b.obstacles[k];
    const std::string pointer = "/building/obstacles" + index(k);
    check.id(pointer + "/id", o.id);
    const std::string shape = pointer + "/shape";
    if (const auto* box = std::get_if<BoxShape>(&o.shape)) {
      check_box(check, shape, *box);
      check_obstacle_placement(check, b, shape + "/center", vector_text(box->center),
                               turned_box(box->center, euler_rotation(box->rotation), 0.5 * box->size));
    } else if (const auto* cylinder = std::get_if<CylinderShape>(&o.shape)) {
      check.coordinates(shape + "/center", cylinder->center);
      check.length(shape + "/radius", cylinder->radius);
      check.length(shape + "/height", cylinder->height);
      check.angles(shape + "/rotation", cylinder->rotation);
      // The box around the cylinder (its axis is +z before the rotation).
      const Vec3 half(cylinder->radius, cylinder->radius, 0.5 * cylinder->height);
      check_obstacle_placement(check, b, shape + "/center", vector_text(cylinder->center),
                               turned_box(cylinder->center, euler_rotation(cylinder->rotation), half));
    } else {
      const auto& mesh = std::get<MeshShape>(o.shape);
      if (const auto placed = check_mesh(check, shape, mesh, base_dir)) {
        check_obstacle_placement(check, b, shape + "/translation", vector_text(mesh.translation), *placed);
      }
    }
  }
}

// The platform's reference point over the whole performance set and at every via point: it
// cannot be outside the walls.
void check_workspace_inside_building(Checker& check, const Cell& cell) {
  const auto volume = building_volume(cell.building);
  if (!volume) return;
  const Vec3 low = (*volume)[0], high = (*volume)[1];  // not a structured binding: the lambda reads them
  constexpr double kSlack = 1e-9;  // m: a range that ends on a wall, after the degree round trip
  const char* axis[3] = {"x", "y", "z"};
  auto walls = [&](int i) {
    return std::string(axis[i]) + " from " + approx(low[i]) + " to " + approx(high[i]) + " m";
  };
  const std::array<const Range*, 3> ranges{&cell.performance.x, &cell.performance.y, &cell.performance.z};
  for (int i = 0; i < 3; ++i) {
    const Range& r = *ranges[static_cast<std::size_t>(i)];
    if (!std::isfinite(r.min) || !std::isfinite(r.max)) continue;
    if (r.min < low[i] - kSlack || r.max > high[i] + kSlack) {
      check.add(std::string("/performance/") + axis[i],
                "[" + number_text(r.min) + ", " + number_text(r.max) + "] m",
                "must lie inside the building (" + walls(i) + ")");
    }
  }
  for (std::size_t k = 0; k < cell.trajectories.size(); ++k) {
    const auto& t = cell.trajectories[k];
    for (std::size_t v = 0; v < t.via_points.size(); ++v) {
      for (int i = 0; i < 3; ++i) {
        const double x = t.via_points[v][i];
        if (std::isfinite(x) && (x < low[i] - kSlack || x > high[i] + kSlack)) {
          check.add(
              "/trajectories" + index(k) + "/via_points" + index(v) + index(static_cast<std::size_t>(i)),
              number_text(x) + " m", "must lie inside the building (" + walls(i) + ")");
        }
      }
    }
  }
}

// Directions are stored unit; a zero or non-unit vector is an editing mistake. A direction of
// 1e300 has a length (stableNorm()), not inf.
bool check_direction(Checker& check, const std::string& pointer, const Vec3& v) {
  bool ok = true;
  for (int i = 0; i < 3; ++i) ok = check.finite(pointer + index(static_cast<std::size_t>(i)), v[i]) && ok;
  if (!ok) return false;
  const double n = std::isfinite(v.norm()) ? v.norm() : v.stableNorm();
  if (n < 1e-9) {
    check.add(pointer, vector_text(v), "must be a non-zero direction");
    return false;
  }
  if (std::abs(n - 1.0) > 1e-9) {
    check.add(pointer, vector_text(v), "must be a unit vector (length " + number_text(n) + ")");
    return false;
  }
  return true;
}

void check_cranes(Checker& check, const Cell& cell) {
  for (std::size_t k = 0; k < cell.cranes.size(); ++k) {
    const auto& c = cell.cranes[k];
    const std::string pointer = "/cranes" + index(k);
    check.id(pointer + "/id", c.id);
    check.coordinates(pointer + "/bridge_origin", c.bridge_origin);
    const bool along = check_direction(check, pointer + "/bridge_direction", c.bridge_direction);
    const bool rail = check_direction(check, pointer + "/rail_direction", c.rail_direction);
    if (along && rail && std::abs(c.bridge_direction.dot(c.rail_direction)) > 1e-6) {
      check.add(pointer + "/rail_direction", vector_text(c.rail_direction),
                "must be orthogonal to bridge_direction " + vector_text(c.bridge_direction) +
                    " (dot product " + number_text(c.bridge_direction.dot(c.rail_direction)) + ")");
    }
    check.length(pointer + "/bridge_length", c.bridge_length);
    const bool stops = check.coordinate(pointer + "/rail_min", c.rail_min) &
                       check.coordinate(pointer + "/rail_max", c.rail_max);
    if (stops && c.rail_min > c.rail_max) {
      check.add(pointer + "/rail_min", number_text(c.rail_min),
                "must be <= rail_max (" + number_text(c.rail_max) + ")");
    } else if (stops && check.coordinate(pointer + "/rail_position", c.rail_position) &&
               (c.rail_position < c.rail_min || c.rail_position > c.rail_max)) {
      check.add(pointer + "/rail_position", number_text(c.rail_position),
                "must lie within the rail end stops [" + number_text(c.rail_min) + ", " +
                    number_text(c.rail_max) + "] m");
    }
  }
}

void check_bases(Checker& check, const Cell& cell) {
  for (std::size_t k = 0; k < cell.bases.size(); ++k) {
    const auto& b = cell.bases[k];
    const std::string pointer = "/bases" + index(k);
    check.id(pointer + "/id", b.id);
    const Crane* crane = cell.find_crane(b.crane);
    if (crane == nullptr)
      check.add(pointer + "/crane", json_quoted(b.crane), "must be the id of a crane in /cranes");
    const bool stops = check.coordinate(pointer + "/travel_min", b.travel_min) &
                       check.coordinate(pointer + "/travel_max", b.travel_max);
    if (stops && b.travel_min > b.travel_max) {
      check.add(pointer + "/travel_min", number_text(b.travel_min),
                "must be <= travel_max (" + number_text(b.travel_max) + ")");
    } else if (stops) {
      if (check.coordinate(pointer + "/position", b.position) &&
          (b.position < b.travel_min || b.position > b.travel_max)) {
        check.add(pointer + "/position", number_text(b.position),
                  "must lie within the travel [" + number_text(b.travel_min) + ", " +
                      number_text(b.travel_max) + "] m");
      }
      // An invalid bridge length is reported on the crane; comparing with it would repeat that.
      if (crane != nullptr && crane->bridge_length > 0 && crane->bridge_length <= kMaxLength) {
        constexpr double slack = 1e-9;
        if (b.travel_min < -slack) {
          check.add(pointer + "/travel_min", number_text(b.travel_min),
                    "must be >= 0 (the start of the bridge)");
        }
        if (b.travel_max > crane->bridge_length + slack) {
          check.add(pointer + "/travel_max", number_text(b.travel_max),
                    "must be <= the bridge length of " + crane->id + " (" +
                        number_text(crane->bridge_length) + " m)");
        }
      }
    }
    for (std::size_t e = 0; e < b.exit_points.size(); ++e) {
      const std::string exit = pointer + "/exit_points" + index(e);
      check.id(exit + "/id", b.exit_points[e].id);
      check.coordinates(exit + "/offset", b.exit_points[e].offset);
    }
  }
}

void check_parameters(Checker& check, const Cell& cell) {
  if (cell.parameters.size() > static_cast<std::size_t>(kMaxCellParameters)) {
    check.add("/parameters", std::to_string(cell.parameters.size()) + " parameters",
              "must hold at most " + std::to_string(kMaxCellParameters) + " parameters");
  }
  std::map<std::string, std::string, std::less<>> driven;  // "base:id" -> pointer of the drive
  for (std::size_t k = 0; k < cell.parameters.size(); ++k) {
    const auto& p = cell.parameters[k];
    const std::string pointer = "/parameters" + index(k);
    check.id(pointer + "/id", p.id);
    const bool limits =
        check.coordinate(pointer + "/lower", p.lower) & check.coordinate(pointer + "/upper", p.upper);
    const bool ordered = limits && p.lower <= p.upper;
    if (limits && !ordered) {
      check.add(pointer + "/lower", number_text(p.lower), "must be <= upper (" + number_text(p.upper) + ")");
    }
    if (check.coordinate(pointer + "/initial", p.initial) && ordered &&
        (p.initial < p.lower || p.initial > p.upper)) {
      check.add(
          pointer + "/initial", number_text(p.initial),
          "must lie within [lower, upper] = [" + number_text(p.lower) + ", " + number_text(p.upper) + "]");
    }
    if (p.drives.empty())
      check.add(pointer + "/drives", "[]", "must hold at least one drive (a base or crane it moves)");
    for (std::size_t d = 0; d < p.drives.size(); ++d) {
      const auto& drive = p.drives[d];
      const std::string dp = pointer + "/drives" + index(d);
      const bool is_base = drive.target == Drive::Target::Base;
      const bool origin = check.coordinate(dp + "/origin", drive.origin);
      const bool direction = check.finite(dp + "/direction", drive.direction);
      if (direction && drive.direction != 1.0 && drive.direction != -1.0) {
        check.add(dp + "/direction", number_text(drive.direction), "must be 1 or -1");
      }
      double stop_min = 0;
      double stop_max = 0;
      const char* interval = "";
      if (is_base) {
        const MobileBase* base = cell.find_base(drive.id);
        if (base == nullptr) {
          check.add(dp + "/target_id", json_quoted(drive.id), "must be the id of a base in /bases");
          continue;
        }
        stop_min = base->travel_min;
        stop_max = base->travel_max;
        interval = "its travel interval";
      } else {
        const Crane* crane = cell.find_crane(drive.id);
        if (crane == nullptr) {
          check.add(dp + "/target_id", json_quoted(drive.id), "must be the id of a crane in /cranes");
          continue;
        }
        stop_min = crane->rail_min;
        stop_max = crane->rail_max;
        interval = "its rail interval";
      }
      const std::string key = (is_base ? "base:" : "crane:") + drive.id;
      const auto [it, inserted] = driven.emplace(key, dp);
      if (!inserted) {
        check.add(dp + "/target_id", json_quoted(drive.id),
                  std::string(is_base ? "base" : "crane") + " is already driven by " + it->second +
                      "; a base or crane follows one parameter only");
      }
      if (!(origin && direction && ordered)) continue;
      // The coordinate is affine in r: checking both limits covers the whole interval.
      constexpr double slack = 1e-9;
      for (const auto& [field, r] :
           {std::pair<const char*, double>{"/lower", p.lower}, {"/upper", p.upper}}) {
        const double coordinate = drive_coordinate(drive, r);
        if (coordinate < stop_min - slack || coordinate > stop_max + slack) {
          check.add(pointer + field, number_text(r),
                    "moves " + drive.id + " to " + number_text(coordinate) + " m, outside " + interval +
                        " [" + number_text(stop_min) + ", " + number_text(stop_max) + "] m");
        }
      }
    }
  }
}

void check_platform(Checker& check, const Cell& cell, const std::filesystem::path& base_dir) {
  const auto& p = cell.platform;
  check.id("/platform/id", p.id);
  if (check.positive("/platform/mass", p.mass, "a mass in kg") &&
      p.mass > field_spec(FieldGroup::Platform, "mass").limits.max) {
    check.add("/platform/mass", number_text(p.mass), "must be at most 1e7 kg (a mass in kg, not g)");
  }
  check.coordinates("/platform/center_of_mass", p.center_of_mass);
  check.inertia("/platform/inertia", p.inertia);
  if (p.anchors.empty()) check.add("/platform/anchors", "[]", "must hold at least one anchor point");
  for (std::size_t k = 0; k < p.anchors.size(); ++k) {
    const std::string pointer = "/platform/anchors" + index(k);
    check.id(pointer + "/id", p.anchors[k].id);
    check.coordinates(pointer + "/position", p.anchors[k].position);
  }
  if (const auto* box = std::get_if<BoxShape>(&p.shape)) {
    check_box(check, "/platform/shape", *box);
  } else {
    check_mesh(check, "/platform/shape", std::get<MeshShape>(p.shape), base_dir);
  }
}

void check_cables(Checker& check, const Cell& cell) {
  for (std::size_t k = 0; k < cell.cable_types.size(); ++k) {
    const auto& t = cell.cable_types[k];
    const std::string pointer = "/cable_types" + index(k);
    check.id(pointer + "/id", t.id);
    const auto max = [](const char* key) { return field_spec(FieldGroup::CableType, key).limits.max; };
    if (check.positive(pointer + "/young_modulus", t.young_modulus, "Young's modulus in Pa")) {
      check.bounded(pointer + "/young_modulus", t.young_modulus, max("young_modulus"),
                    "Young's modulus in Pa");
    }
    if (check.positive(pointer + "/area", t.area, "a cross-section in m²"))
      check.bounded(pointer + "/area", t.area, max("area"), "a cross-section in m²");
    if (check.positive(pointer + "/weight_per_length", t.weight_per_length, "a weight per length in N/m")) {
      check.bounded(pointer + "/weight_per_length", t.weight_per_length, max("weight_per_length"),
                    "a weight per length in N/m");
    }
    check.length(pointer + "/diameter", t.diameter);
    // The minimum's limit is exclusive only because it must stay below the maximum's.
    const bool low =
        check.non_negative(pointer + "/tension_min", t.tension_min, "a tension in N") &&
        check.bounded(pointer + "/tension_min", t.tension_min, max("tension_min"), "a tension in N");
    const bool high =
        check.positive(pointer + "/tension_max", t.tension_max, "a tension in N") &&
        check.bounded(pointer + "/tension_max", t.tension_max, max("tension_max"), "a tension in N");
    if (low && high && t.tension_min >= t.tension_max) {
      check.add(pointer + "/tension_min", number_text(t.tension_min),
                "must be < tension_max (" + number_text(t.tension_max) + " N)");
    }
  }
  const auto count = cell.cables.size();
  if (count < 1 || count > static_cast<std::size_t>(kMaxCellCables)) {
    check.add("/cables", std::to_string(count) + " cables",
              "must hold 1 to " + std::to_string(kMaxCellCables) + " cables");
  }
  std::map<std::string, std::string, std::less<>> used_exit_points;
  for (std::size_t k = 0; k < count; ++k) {
    const auto& c = cell.cables[k];
    const std::string pointer = "/cables" + index(k);
    check.id(pointer + "/id", c.id);
    if (cell.find_exit_point(c.exit_point).second == nullptr) {
      check.add(pointer + "/exit_point", json_quoted(c.exit_point),
                "must be the id of an exit point of a base in /bases");
    } else if (const auto [it, inserted] = used_exit_points.emplace(c.exit_point, pointer); !inserted) {
      check.add(pointer + "/exit_point", json_quoted(c.exit_point), "is already used by " + it->second);
    }
    if (cell.find_anchor(c.anchor) == nullptr) {
      check.add(pointer + "/anchor", json_quoted(c.anchor),
                "must be the id of an anchor in /platform/anchors");
    }
    if (cell.find_cable_type(c.type) == nullptr) {
      check.add(pointer + "/type", json_quoted(c.type), "must be the id of a cable type in /cable_types");
    }
  }
}

// A feasibility check visits every pose (chords, W, interference) and every case (a tension
// distribution); its time and memory grow with both. The check's cost per pose and per case on
// one core is measured by analysis_benchmark (BM_FeasibilityYesNoPerPose, ...PerCase).
void check_performance_size(Checker& check, double poses, double motions) {
  const auto count_text = [](double n) {
    std::ostringstream s;
    s.precision(15);
    s << n;
    return s.str();
  };
  const double cases = poses * motions;
  std::string value;
  if (cases > kMaxPerformanceCases) {
    value = count_text(cases) + " cases";
  } else if (poses > kMaxPerformancePoses) {
    value = count_text(poses) + " poses";
  } else if (motions > kMaxPerformanceMotions) {
    value = count_text(motions) + " motions";
  } else {
    return;
  }
  const double seconds = poses * kCheckSecondsPerPose + cases * kCheckSecondsPerCase;
  std::ostringstream why;
  why.setf(std::ios::fixed);
  why.precision(0);
  why << "is too large: at most 5e7 cases (the product of all samples), 1e6 poses (of the position and"
      << " orientation samples) and 1e6 motions (of the acceleration samples) can be analysed; this set"
      << " has " << count_text(poses) << " poses x " << count_text(motions)
      << " motions and would take about ";
  if (seconds >= 120) {
    why << seconds / 60 << " min";
  } else if (seconds >= 1) {
    why << seconds << " s";
  } else {
    why.precision(2);
    why << seconds << " s";
  }
  why << " per feasibility check (about 2 µs a pose and 40 ns a case on one core) and a bounds search"
      << " makes hundreds of checks; use fewer samples";
  check.add("/performance", value, why.str());
}

void check_performance(Checker& check, const Cell& cell) {
  const auto& p = cell.performance;
  struct Named {
    const char* name;
    const Range* range;
    bool angle;
    bool length;
  };
  const std::array<Named, 12> ranges{{{"x", &p.x, false, true},
                                      {"y", &p.y, false, true},
                                      {"z", &p.z, false, true},
                                      {"theta_x", &p.theta_x, true, false},
                                      {"theta_y", &p.theta_y, true, false},
                                      {"theta_z", &p.theta_z, true, false},
                                      {"acc_x", &p.acc_x, false, false},
                                      {"acc_y", &p.acc_y, false, false},
                                      {"acc_z", &p.acc_z, false, false},
                                      {"alpha_x", &p.alpha_x, false, false},
                                      {"alpha_y", &p.alpha_y, false, false},
                                      {"alpha_z", &p.alpha_z, false, false}}};
  bool counted = true;
  double poses = 1, motions = 1;
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    const auto& r = ranges[k];
    const std::string pointer = std::string("/performance/") + r.name;
    check.range(pointer, *r.range, r.angle, r.length);
    if (!r.angle && !r.length) {
      const char* what = r.name[0] == 'a' && r.name[1] == 'c' ? "an acceleration in m/s²"
                                                              : "an angular acceleration in rad/s²";
      check.bounded(pointer + "/min", r.range->min, kMaxAcceleration, what);
      check.bounded(pointer + "/max", r.range->max, kMaxAcceleration, what);
    }
    if (r.range->samples < 1) counted = false;
    (k < 6 ? poses : motions) *= static_cast<double>(r.range->samples);
  }
  if (counted) check_performance_size(check, poses, motions);
  for (int i = 0; i < 3; ++i) {
    check.bounded("/performance/angular_velocity" + index(static_cast<std::size_t>(i)), p.angular_velocity[i],
                  kMaxAngularVelocity, "an angular velocity in rad/s");
  }
  for (int i = 0; i < 6; ++i) {
    check.bounded("/performance/external_wrench" + index(static_cast<std::size_t>(i)), p.external_wrench[i],
                  i < 3 ? kMaxForce : kMaxMoment, i < 3 ? "a force in N" : "a moment in N m");
  }
}

// Cables hang down from their exit points: an exit point below the platform's highest anchor
// at the top of the workspace would pull the platform upwards into the bridge.
void check_exit_point_heights(Checker& check, const Cell& cell) {
  const auto& anchors = cell.platform.anchors;
  if (anchors.empty() || !std::isfinite(cell.performance.z.max)) return;
  const Anchor* highest = &anchors.front();
  for (const auto& a : anchors) {
    if (a.position.z() > highest->position.z()) highest = &a;
  }
  const double top = cell.performance.z.max + highest->position.z();
  if (!std::isfinite(top)) return;
  for (std::size_t k = 0; k < cell.bases.size(); ++k) {
    const auto& b = cell.bases[k];
    const Crane* crane = cell.find_crane(b.crane);
    if (crane == nullptr) continue;
    for (std::size_t e = 0; e < b.exit_points.size(); ++e) {
      const Vec3& offset = b.exit_points[e].offset;
      // Heights are affine in s and p: the lowest is at one of the end stops.
      double lowest = INFINITY;
      for (double s : {b.travel_min, b.travel_max, b.position}) {
        for (double rail : {crane->rail_min, crane->rail_max, crane->rail_position}) {
          const double z = bridge_point(*crane, s, rail, offset).z();
          lowest = std::min(lowest, z);
        }
      }
      if (std::isfinite(lowest) && lowest <= top) {
        check.add("/bases" + index(k) + "/exit_points" + index(e) + "/offset",
                  "z = " + number_text(lowest) + " m",
                  "exit point must be above the highest platform position: performance z max " +
                      number_text(cell.performance.z.max) + " m + anchor " + highest->id + " at " +
                      number_text(highest->position.z()) + " m = " + number_text(top) + " m");
      }
    }
  }
}

// Everything but the id: what planning needs, so compute::plan_trajectory refuses with it too.
void check_trajectory_motion(Checker& check, const Trajectory& t, const std::string& pointer) {
  if (t.via_points.size() < 2) {
    check.add(pointer + "/via_points", std::to_string(t.via_points.size()) + " via points",
              "must hold at least 2 via points");
  }
  for (std::size_t v = 0; v < t.via_points.size(); ++v) {
    const std::string vp = pointer + "/via_points" + index(v);
    for (int i = 0; i < 3; ++i) check.coordinate(vp + index(static_cast<std::size_t>(i)), t.via_points[v][i]);
    for (int i = 3; i < 6; ++i) check.angle(vp + index(static_cast<std::size_t>(i)), t.via_points[v][i]);
  }
  for (int i = 0; i < 6; ++i) {
    const std::string at = pointer + "/max_acceleration" + index(static_cast<std::size_t>(i));
    const char* what = i < 3 ? "an acceleration in m/s²" : "an angular acceleration in rad/s²";
    if (check.positive(at, t.max_acceleration[i], what))
      check.bounded(at, t.max_acceleration[i], kMaxAcceleration, what);
  }
  // A move shorter than a drive's resolution would be planned in no time (a / d beyond the
  // largest double): equal coordinates are meant, and the file should say so.
  for (std::size_t v = 1; v < t.via_points.size(); ++v) {
    for (int i = 0; i < 6; ++i) {
      const double d = std::abs(t.via_points[v][i] - t.via_points[v - 1][i]);
      const double least = least_trajectory_move(i);
      if (d > 0 && d < least) {
        const double to_display = i < 3 ? 1.0 : 180.0 / std::numbers::pi;
        const char* unit = i < 3 ? " m" : " degrees";
        std::array<char, 64> move{}, minimum{};
        std::snprintf(move.data(), move.size(), "%.3g", d * to_display);
        std::snprintf(minimum.data(), minimum.size(), "%.3g", least * to_display);
        check.add(pointer + "/via_points" + index(v) + index(static_cast<std::size_t>(i)),
                  number_text(t.via_points[v][i] * to_display),
                  std::string("moves ") + move.data() + unit + " from via point " + std::to_string(v - 1) +
                      ": a move must be 0 or at least " + minimum.data() + unit +
                      " (make the two coordinates equal)");
      }
    }
  }
  const bool t_vmax_ok =
      check.positive(pointer + "/time_to_max_velocity", t.time_to_max_velocity, "a time in s") &&
      check.within(pointer + "/time_to_max_velocity", t.time_to_max_velocity, kMinTrajectoryTime,
                   kMaxTrajectoryTime, "s");
  if (check.non_negative(pointer + "/smoothing_time", t.smoothing_time, "a time in s") && t_vmax_ok &&
      t.smoothing_time > t.time_to_max_velocity) {
    check.add(pointer + "/smoothing_time", number_text(t.smoothing_time),
              "must not exceed the time to maximum velocity (" + number_text(t.time_to_max_velocity) +
                  " s), or the smoothed profile no longer keeps the trapezoid's phases");
  }
  if (check.positive(pointer + "/sample_time", t.sample_time, "a time in s"))
    check.within(pointer + "/sample_time", t.sample_time, kMinTrajectoryTime, kMaxTrajectoryTime, "s");
}

void check_trajectories(Checker& check, const Cell& cell) {
  for (std::size_t k = 0; k < cell.trajectories.size(); ++k) {
    const std::string pointer = "/trajectories" + index(k);
    check.id(pointer + "/id", cell.trajectories[k].id);
    check_trajectory_motion(check, cell.trajectories[k], pointer);
  }
}

void check_analysis(Checker& check, const Cell& cell) {
  const auto& a = cell.analysis;
  const auto at_least = [&](const char* pointer, double v, double min, const char* why) {
    if (check.length(pointer, v) && v < min)
      check.add(pointer, number_text(v), "must be at least " + number_text(min) + " m: " + why);
  };
  const auto limits = [](const char* key) { return field_spec(FieldGroup::Analysis, key).limits; };
  const double min_bound_step = limits("bound_step").min;
  at_least("/analysis/bound_step", a.bound_step, min_bound_step,
           "a finer step is below what any drive can position");
  at_least("/analysis/bound_tolerance", a.bound_tolerance, limits("bound_tolerance").min,
           "a finer tolerance is below what any drive can position");
  at_least("/analysis/online_step", a.online_step, limits("online_step").min,
           "a finer step is below what any drive can position");
  if (std::isfinite(a.bound_step) && a.bound_step >= min_bound_step) {
    for (std::size_t k = 0; k < cell.parameters.size(); ++k) {
      const auto& p = cell.parameters[k];
      const double steps = (p.upper - p.lower) / a.bound_step;
      if (std::isfinite(steps) && steps > kMaxBoundSteps) {
        check.add("/analysis/bound_step", number_text(a.bound_step),
                  "walks /parameters" + index(k) + " (" + number_text(p.upper - p.lower) + " m) in " +
                      number_text(std::ceil(steps)) + " steps; at most " + number_text(kMaxBoundSteps) +
                      " are searched (each step checks the whole performance set): use a larger step");
        break;
      }
    }
  }
  if (!limits("online_iterations").admits(a.online_iterations))
    check.add("/analysis/online_iterations", std::to_string(a.online_iterations), "must be >= 1");
  if (!limits("offline_max_evaluations").admits(a.offline_max_evaluations)) {
    check.add("/analysis/offline_max_evaluations", std::to_string(a.offline_max_evaluations), "must be >= 1");
  }
  check.length("/analysis/cable_clearance", a.cable_clearance, true);
  check.length("/analysis/obstacle_clearance", a.obstacle_clearance, true);
  const FieldLimits certification = limits("certification_samples");
  if (!certification.admits(a.certification_samples)) {
    check.add("/analysis/certification_samples", std::to_string(a.certification_samples),
              "must be " + std::to_string(static_cast<int>(certification.min)) + " to " +
                  std::to_string(static_cast<int>(certification.max)) +
                  " (each sample checks the whole performance set at every step of the box's bisection)");
  }
}

}  // namespace

std::optional<std::string> mesh_problem(const std::string& path, const std::filesystem::path& base_dir) {
  return inspect_mesh(path, base_dir).problem;
}

Problems trajectory_problems(const Trajectory& trajectory, const std::string& pointer) {
  Problems problems;
  Checker check(problems);
  check_trajectory_motion(check, trajectory, pointer);
  return problems;
}

Problems validate(const Cell& cell, const std::filesystem::path& base_dir) {
  Problems problems;
  Checker check(problems);
  check_building(check, cell, base_dir);
  check_cranes(check, cell);
  check_bases(check, cell);
  check_parameters(check, cell);
  check_platform(check, cell, base_dir);
  check_cables(check, cell);
  check_performance(check, cell);
  check_exit_point_heights(check, cell);
  check_trajectories(check, cell);
  check_workspace_inside_building(check, cell);
  check_analysis(check, cell);
  return problems;
}

}  // namespace cablecell::model
