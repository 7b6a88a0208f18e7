// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/model/cell_io.hpp"
#include "cablecell/model/names.hpp"

#include "cablecell/model/units.hpp"
#include "cablecell/model/validation.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <istream>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace cablecell::model {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

// ------------------------------------------------------------------------------- helpers

std::string escape_token(std::string_view token) {
  std::string out;
  for (const char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::string child(const std::string& pointer, std::string_view key) {
  return pointer + "/" + escape_token(key);
}
std::string child(const std::string& pointer, std::size_t i) { return pointer + "/" + std::to_string(i); }

std::string value_text(const json& v) {
  std::string text = v.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

std::string type_name(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

bool looks_like_non_finite(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) text.erase(0, 1);
  return text == "nan" || text == "inf" || text == "infinity";
}

enum class Need { Required, Optional };

// Collects the problems of one load.
struct Reader {
  Problems problems;
  // Objects and arrays that lost elements (not an object, no id): references into them cannot
  // be judged, so "unknown id" problems pointing there are not reported on top.
  std::vector<std::string> incomplete;
  void add(std::string pointer, std::string value, std::string message) {
    problems.push_back(Problem{std::move(pointer), std::move(value), std::move(message)});
  }
};

bool read_number(Reader& r, const json& j, const std::string& pointer, double& out) {
  if (j.is_number()) {
    const double v = j.get<double>();
    if (!std::isfinite(v)) {
      r.add(pointer, value_text(j), "must be a finite number");
      return false;
    }
    out = v;
    return true;
  }
  if (j.is_string() && looks_like_non_finite(j.get<std::string>())) {
    r.add(pointer, value_text(j), "must be a finite number (NaN and infinity are not allowed)");
  } else {
    r.add(pointer, value_text(j), "must be a number, not " + type_name(j));
  }
  return false;
}

bool read_integer(Reader& r, const json& j, const std::string& pointer, int& out) {
  double v = 0;
  if (!read_number(r, j, pointer, v)) return false;
  if (v != std::floor(v) || v < -2147483648.0 || v > 2147483647.0) {
    r.add(pointer, value_text(j), "must be a whole number");
    return false;
  }
  out = static_cast<int>(v);
  return true;
}

bool read_string(Reader& r, const json& j, const std::string& pointer, std::string& out) {
  if (!j.is_string()) {
    r.add(pointer, value_text(j), "must be a string, not " + type_name(j));
    return false;
  }
  out = j.get<std::string>();
  return true;
}

bool read_boolean(Reader& r, const json& j, const std::string& pointer, bool& out) {
  if (!j.is_boolean()) {
    r.add(pointer, value_text(j), "must be true or false, not " + type_name(j));
    return false;
  }
  out = j.get<bool>();
  return true;
}

// An array of exactly n numbers; elements at index >= first_angle are degrees in the file.
template <int N>
bool read_numbers(Reader& r, const json& j, const std::string& pointer, Eigen::Matrix<double, N, 1>& out,
                  int first_angle = N) {
  if (!j.is_array() || j.size() != static_cast<std::size_t>(N)) {
    r.add(pointer, value_text(j), "must be an array of " + std::to_string(N) + " numbers");
    return false;
  }
  bool ok = true;
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) {
    double x = 0;
    ok = read_number(r, j[static_cast<std::size_t>(i)], child(pointer, static_cast<std::size_t>(i)), x) && ok;
    v[i] = i >= first_angle ? radians_from_degrees(x) : x;
  }
  if (ok) out = v;
  return ok;
}

bool read_matrix(Reader& r, const json& j, const std::string& pointer, Mat3& out) {
  if (!j.is_array() || j.size() != 3) {
    r.add(pointer, value_text(j), "must be a 3x3 array of rows, e.g. [[1,0,0],[0,1,0],[0,0,1]]");
    return false;
  }
  bool ok = true;
  Mat3 m;
  for (std::size_t row = 0; row < 3; ++row) {
    Vec3 v = Vec3::Zero();
    ok = read_numbers<3>(r, j[row], child(pointer, row), v) && ok;
    m.row(static_cast<Eigen::Index>(row)) = v.transpose();
  }
  if (ok) out = m;
  return ok;
}

template <typename E>
bool read_enum(Reader& r, const json& j, const std::string& pointer, E& out,
               std::span<const EnumName<E>> names) {
  std::string expected;
  for (const auto& [name, value] : names) {
    if (j.is_string() && j.get<std::string>() == name) {
      out = value;
      return true;
    }
    expected += expected.empty() ? "" : ", ";
    expected += "\"" + std::string(name) + "\"";
  }
  r.add(pointer, value_text(j), "must be one of " + expected);
  return false;
}

// One JSON object: fields are read by name, the rest are reported as unknown (typos must not
// be silently ignored).
class Object {
 public:
  Object(Reader& reader, const json* j, std::string pointer)
      : reader_(reader), json_(j), pointer_(std::move(pointer)) {
    if (json_ != nullptr && !json_->is_object()) {
      reader_.add(pointer_, value_text(*json_), "must be an object, not " + type_name(*json_));
      json_ = nullptr;
    }
  }
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;
  ~Object() { report_unknown(); }

  [[nodiscard]] bool valid() const { return json_ != nullptr; }
  [[nodiscard]] const std::string& pointer() const { return pointer_; }
  [[nodiscard]] std::string at(std::string_view key) const { return child(pointer_, key); }

  const json* get(std::string_view key, Need need) {
    known_.emplace_back(key);
    if (json_ == nullptr) return nullptr;
    const auto it = json_->find(key);
    if (it == json_->end()) {
      if (need == Need::Required) reader_.add(at(key), "", "missing required field");
      return nullptr;
    }
    return &*it;
  }

  bool number(std::string_view key, double& out, Need need = Need::Required) {
    const json* j = get(key, need);
    return j != nullptr && read_number(reader_, *j, at(key), out);
  }
  bool angle(std::string_view key, double& out, Need need = Need::Required) {
    double degrees = 0;
    if (!number(key, degrees, need)) return false;
    out = radians_from_degrees(degrees);
    return true;
  }
  bool integer(std::string_view key, int& out, Need need = Need::Required) {
    const json* j = get(key, need);
    return j != nullptr && read_integer(reader_, *j, at(key), out);
  }
  bool string(std::string_view key, std::string& out, Need need = Need::Required) {
    const json* j = get(key, need);
    return j != nullptr && read_string(reader_, *j, at(key), out);
  }
  bool boolean(std::string_view key, bool& out, Need need = Need::Required) {
    const json* j = get(key, need);
    return j != nullptr && read_boolean(reader_, *j, at(key), out);
  }
  bool vec3(std::string_view key, Vec3& out, Need need = Need::Required, bool degrees = false) {
    const json* j = get(key, need);
    return j != nullptr && read_numbers<3>(reader_, *j, at(key), out, degrees ? 0 : 3);
  }
  bool vec6(std::string_view key, Vec6& out, Need need = Need::Required) {
    const json* j = get(key, need);
    return j != nullptr && read_numbers<6>(reader_, *j, at(key), out);
  }
  bool matrix(std::string_view key, Mat3& out, Need need = Need::Required) {
    const json* j = get(key, need);
    return j != nullptr && read_matrix(reader_, *j, at(key), out);
  }
  template <typename E>
  bool enumeration(std::string_view key, E& out, std::span<const EnumName<E>> names = enum_names<E>(),
                   Need need = Need::Required) {
    const json* j = get(key, need);
    return j != nullptr && read_enum(reader_, *j, at(key), out, names);
  }
  // Calls f(Object&) for a nested object.
  template <typename F>
  void object(std::string_view key, Need need, F&& f) {
    const json* j = get(key, need);
    if (j == nullptr) {
      if (need == Need::Required) reader_.incomplete.push_back(at(key));
      return;
    }
    Object nested(reader_, j, at(key));
    if (nested.valid()) {
      f(nested);
    } else {
      reader_.incomplete.push_back(at(key));
    }
  }
  // Calls f(Object&) for every element of an array of objects.
  template <typename F>
  void objects(std::string_view key, Need need, F&& f) {
    const json* j = get(key, need);
    if (j == nullptr) {
      if (need == Need::Required) reader_.incomplete.push_back(at(key));
      return;
    }
    if (!j->is_array()) {
      reader_.add(at(key), value_text(*j), "must be an array, not " + type_name(*j));
      reader_.incomplete.push_back(at(key));
      return;
    }
    for (std::size_t i = 0; i < j->size(); ++i) {
      const json& e = (*j)[i];
      if (!e.is_object() || !e.contains("id") || !e["id"].is_string()) reader_.incomplete.push_back(at(key));
      Object element(reader_, &e, child(at(key), i));
      if (element.valid()) f(element);
    }
  }
  // Calls f(element, pointer) for every element of an array.
  template <typename F>
  void elements(std::string_view key, Need need, F&& f) {
    const json* j = get(key, need);
    if (j == nullptr) return;
    if (!j->is_array()) {
      reader_.add(at(key), value_text(*j), "must be an array, not " + type_name(*j));
      return;
    }
    for (std::size_t i = 0; i < j->size(); ++i) f((*j)[i], child(at(key), i));
  }

  Reader& reader() { return reader_; }

 private:
  void report_unknown() {
    if (json_ == nullptr) return;
    for (const auto& [key, value] : json_->items()) {
      if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
      std::string message = "unknown field";
      std::string closest;
      std::size_t best = 3;
      for (const auto& k : known_) {
        const auto d = edit_distance(key, k);
        if (d < best) {
          best = d;
          closest = k;
        }
      }
      if (!closest.empty()) {
        message += "; did you mean \"" + closest + "\"?";
      } else {
        message += "; expected one of:";
        for (const auto& k : known_) message += " " + k;
      }
      reader_.add(at(key), value_text(value), message);
    }
  }

  Reader& reader_;
  const json* json_;
  std::string pointer_;
  std::vector<std::string> known_;
};

// ------------------------------------------------------------------------------- reading

Range read_range(Object& o, bool angle) {
  Range r;
  o.number("min", r.min);
  o.number("max", r.max);
  o.integer("samples", r.samples);
  if (angle) {
    r.min = radians_from_degrees(r.min);
    r.max = radians_from_degrees(r.max);
  }
  return r;
}

void range_field(Object& o, std::string_view key, Range& out, bool angle) {
  o.object(key, Need::Required, [&](Object& r) { out = read_range(r, angle); });
}

BoxShape read_box(Object& o) {
  BoxShape b;
  o.vec3("center", b.center);
  o.vec3("size", b.size);
  o.vec3("rotation", b.rotation, Need::Optional, true);
  return b;
}

CylinderShape read_cylinder(Object& o) {
  CylinderShape c;
  o.vec3("center", c.center);
  o.number("radius", c.radius);
  o.number("height", c.height);
  o.vec3("rotation", c.rotation, Need::Optional, true);
  return c;
}

MeshShape read_mesh_shape(Object& o) {
  MeshShape m;
  o.string("path", m.path);
  o.vec3("translation", m.translation, Need::Optional);
  o.vec3("rotation", m.rotation, Need::Optional, true);
  o.number("scale", m.scale, Need::Optional);
  return m;
}

// The platform's shape is a box or a mesh: the shape names without the cylinder.
constexpr std::array<EnumName<ShapeType>, 2> kPlatformShapeNames{
    {kShapeTypeNames[static_cast<std::size_t>(ShapeType::Box)],
     kShapeTypeNames[static_cast<std::size_t>(ShapeType::Mesh)]}};

template <typename ShapeVariant>
void read_shape(Object& o, ShapeVariant& out, bool cylinders_allowed) {
  ShapeType kind = ShapeType::Box;
  const bool known = cylinders_allowed ? o.enumeration("type", kind)
                                       : o.enumeration<ShapeType>("type", kind, kPlatformShapeNames);
  if (!known) {
    // Without a type the other fields cannot be judged; mark them known so they are not reported.
    for (const char* key :
         {"center", "size", "rotation", "radius", "height", "path", "translation", "scale"}) {
      o.get(key, Need::Optional);
    }
    return;
  }
  if (kind == ShapeType::Box) {
    out = read_box(o);
  } else if (kind == ShapeType::Mesh) {
    out = read_mesh_shape(o);
  } else if constexpr (std::is_same_v<ShapeVariant, Shape>) {
    out = read_cylinder(o);
  }
}

// Directions may be typed unnormalised ([1, 1, 0]); stored unit. Already-unit vectors are kept
// bit for bit so that a save/load round trip changes nothing.
// stableNorm() where the squares overflow (a direction of 1e300); norm() elsewhere, bit for bit.
void normalise(Vec3& v) {
  const double n = std::isfinite(v.norm()) ? v.norm() : v.stableNorm();
  if (std::isfinite(n) && n > 1e-9 && std::abs(n - 1.0) > 1e-12) v /= n;
}

void read_cell(Object& root, Cell& c) {
  root.string("id", c.id, Need::Optional);
  root.string("name", c.name, Need::Optional);
  root.string("description", c.description, Need::Optional);

  root.object("building", Need::Required, [&](Object& b) {
    b.vec3("min_corner", c.building.min_corner);
    b.vec3("size", c.building.size);
    b.objects("obstacles", Need::Optional, [&](Object& o) {
      Obstacle obstacle;
      o.string("id", obstacle.id);
      o.string("name", obstacle.name, Need::Optional);
      o.object("shape", Need::Required, [&](Object& s) { read_shape(s, obstacle.shape, true); });
      c.building.obstacles.push_back(std::move(obstacle));
    });
  });

  root.objects("cranes", Need::Required, [&](Object& o) {
    Crane crane;
    o.string("id", crane.id);
    o.string("name", crane.name, Need::Optional);
    o.vec3("bridge_origin", crane.bridge_origin);
    if (o.vec3("bridge_direction", crane.bridge_direction)) normalise(crane.bridge_direction);
    if (o.vec3("rail_direction", crane.rail_direction)) normalise(crane.rail_direction);
    o.number("bridge_length", crane.bridge_length);
    o.number("rail_position", crane.rail_position, Need::Optional);
    o.number("rail_min", crane.rail_min, Need::Optional);
    o.number("rail_max", crane.rail_max, Need::Optional);
    c.cranes.push_back(std::move(crane));
  });

  root.objects("bases", Need::Required, [&](Object& o) {
    MobileBase base;
    o.string("id", base.id);
    o.string("name", base.name, Need::Optional);
    o.string("crane", base.crane);
    o.number("travel_min", base.travel_min);
    o.number("travel_max", base.travel_max);
    base.position = base.travel_min;
    o.number("position", base.position, Need::Optional);
    o.objects("exit_points", Need::Required, [&](Object& e) {
      ExitPoint exit;
      e.string("id", exit.id);
      e.vec3("offset", exit.offset);
      base.exit_points.push_back(std::move(exit));
    });
    c.bases.push_back(std::move(base));
  });

  root.objects("parameters", Need::Optional, [&](Object& o) {
    Parameter p;
    o.string("id", p.id);
    o.string("name", p.name, Need::Optional);
    o.number("lower", p.lower);
    o.number("upper", p.upper);
    p.initial = p.lower;
    o.number("initial", p.initial, Need::Optional);
    o.string("coupling_group", p.coupling_group, Need::Optional);
    o.objects("drives", Need::Required, [&](Object& d) {
      Drive drive;
      d.enumeration("target", drive.target);
      d.string("target_id", drive.id);
      d.number("origin", drive.origin);
      d.number("direction", drive.direction);
      p.drives.push_back(std::move(drive));
    });
    c.parameters.push_back(std::move(p));
  });

  root.object("platform", Need::Required, [&](Object& o) {
    auto& p = c.platform;
    o.string("id", p.id, Need::Optional);
    o.string("name", p.name, Need::Optional);
    o.number("mass", p.mass);
    o.vec3("center_of_mass", p.center_of_mass, Need::Optional);
    o.matrix("inertia", p.inertia);
    o.objects("anchors", Need::Required, [&](Object& a) {
      Anchor anchor;
      a.string("id", anchor.id);
      a.vec3("position", anchor.position);
      p.anchors.push_back(std::move(anchor));
    });
    o.object("shape", Need::Required, [&](Object& s) { read_shape(s, p.shape, false); });
  });

  root.objects("cable_types", Need::Required, [&](Object& o) {
    CableType t;
    o.string("id", t.id);
    o.string("name", t.name, Need::Optional);
    o.number("young_modulus", t.young_modulus);
    o.number("area", t.area);
    o.number("weight_per_length", t.weight_per_length);
    o.number("diameter", t.diameter);
    o.number("tension_min", t.tension_min);
    o.number("tension_max", t.tension_max);
    c.cable_types.push_back(std::move(t));
  });

  root.objects("cables", Need::Required, [&](Object& o) {
    Cable cable;
    o.string("id", cable.id);
    o.string("exit_point", cable.exit_point);
    o.string("anchor", cable.anchor);
    o.string("type", cable.type);
    c.cables.push_back(std::move(cable));
  });

  root.object("performance", Need::Required, [&](Object& o) {
    auto& p = c.performance;
    range_field(o, "x", p.x, false);
    range_field(o, "y", p.y, false);
    range_field(o, "z", p.z, false);
    range_field(o, "theta_x", p.theta_x, true);
    range_field(o, "theta_y", p.theta_y, true);
    range_field(o, "theta_z", p.theta_z, true);
    range_field(o, "acc_x", p.acc_x, false);
    range_field(o, "acc_y", p.acc_y, false);
    range_field(o, "acc_z", p.acc_z, false);
    range_field(o, "alpha_x", p.alpha_x, false);
    range_field(o, "alpha_y", p.alpha_y, false);
    range_field(o, "alpha_z", p.alpha_z, false);
    o.vec3("angular_velocity", p.angular_velocity, Need::Optional);
    o.vec6("external_wrench", p.external_wrench, Need::Optional);
  });

  root.objects("trajectories", Need::Optional, [&](Object& o) {
    Trajectory t;
    o.string("id", t.id);
    o.string("name", t.name, Need::Optional);
    o.elements("via_points", Need::Required, [&](const json& v, const std::string& pointer) {
      ViaPoint via = ViaPoint::Zero();
      read_numbers<6>(o.reader(), v, pointer, via, 3);
      t.via_points.push_back(via);
    });
    o.vec6("max_acceleration", t.max_acceleration);
    o.number("time_to_max_velocity", t.time_to_max_velocity);
    o.number("smoothing_time", t.smoothing_time, Need::Optional);
    o.number("sample_time", t.sample_time);
    o.boolean("blend", t.blend, Need::Optional);
    c.trajectories.push_back(std::move(t));
  });

  root.object("analysis", Need::Optional, [&](Object& o) {
    auto& a = c.analysis;
    o.enumeration("cable_model", a.cable_model, enum_names<CableModel>(), Need::Optional);
    o.number("bound_step", a.bound_step, Need::Optional);
    o.number("bound_tolerance", a.bound_tolerance, Need::Optional);
    o.number("online_step", a.online_step, Need::Optional);
    o.integer("online_iterations", a.online_iterations, Need::Optional);
    o.integer("offline_max_evaluations", a.offline_max_evaluations, Need::Optional);
    o.number("cable_clearance", a.cable_clearance, Need::Optional);
    o.number("obstacle_clearance", a.obstacle_clearance, Need::Optional);
    o.integer("certification_samples", a.certification_samples, Need::Optional);
    o.enumeration("energy_mode", a.energy_mode, enum_names<EnergyMode>(), Need::Optional);
    o.enumeration("offline_criterion", a.offline_criterion, enum_names<OfflineCriterion>(), Need::Optional);
  });
}

// A first pass over the text finds syntax errors and duplicate keys (which a DOM silently
// collapses) and knows where in the document it was when it stopped.
class SyntaxCheck final : public nlohmann::json_sax<json> {
 public:
  explicit SyntaxCheck(std::size_t size) : size_(size) {}
  Problems problems;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    value();
    if (too_deep()) return false;
    frames_.push_back(Frame{false, 0, {}, {}, false});
    return true;
  }
  bool key(string_t& k) override {
    auto& frame = frames_.back();
    frame.key = k;
    frame.has_key = true;
    if (!frame.keys.insert(k).second) {
      problems.push_back(
          Problem{pointer(), json_quoted(k), "duplicate field: appears more than once in this object"});
    }
    return true;
  }
  bool end_object() override {
    frames_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    value();
    if (too_deep()) return false;
    frames_.push_back(Frame{true, 0, {}, {}, false});
    return true;
  }
  bool end_array() override {
    frames_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) override {
    std::string what = ex.what();
    if (const auto bracket = what.find("] ");
        what.rfind("[json.exception", 0) == 0 && bracket != std::string::npos) {
      what.erase(0, bracket + 2);
    }
    if (ex.id == 406) {
      // An out-of-range number (1e999) parses to infinity: name the field it belongs to.
      problems.push_back(Problem{pointer(true), last_token, "must be a finite number (" + what + ")"});
    } else {
      // nlohmann counts the characters read, the failing one included (and EOF as one more).
      const std::size_t byte = std::min(position > 0 ? position - 1 : 0, size_);
      const std::string where = pointer(true);
      problems.push_back(Problem{"", last_token,
                                 "not valid JSON at byte " + std::to_string(byte) +
                                     (where.empty() ? std::string() : " (inside " + where + ")") + ": " +
                                     what});
    }
    return false;
  }

 private:
  struct Frame {
    bool array;
    std::size_t count;  // elements started so far (arrays)
    std::string key;
    std::set<std::string> keys;
    bool has_key;
  };

  bool value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().count;
    return true;
  }

  // Stops the parse before the document is built: every later step (the reader, messages that
  // print a value) would otherwise recurse once per level.
  bool too_deep() {
    if (frames_.size() < kMaxJsonNesting) return false;
    problems.push_back(Problem{pointer(true), "",
                               "nested deeper than " + std::to_string(kMaxJsonNesting) +
                                   " levels of arrays and objects; a cell file needs fewer than 10"});
    return true;
  }

  // The pointer of the value being read. At a parse error the innermost array's failing
  // element has not been counted yet (its callback never ran).
  std::string pointer(bool failing = false) const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const auto& f = frames_[i];
      const bool innermost = i + 1 == frames_.size();
      if (f.array && failing && innermost) {
        p += "/" + std::to_string(f.count);
      } else if (f.array && f.count > 0) {
        p += "/" + std::to_string(f.count - 1);
      }
      if (!f.array && f.has_key) p += "/" + escape_token(f.key);
    }
    return p;
  }

  std::size_t size_;
  std::vector<Frame> frames_;
};

// ------------------------------------------------------------------------------- writing

ordered_json numbers(const Vec3& v) { return ordered_json::array({v.x(), v.y(), v.z()}); }
ordered_json degrees(const Vec3& v) {
  return ordered_json::array(
      {degrees_from_radians(v.x()), degrees_from_radians(v.y()), degrees_from_radians(v.z())});
}
ordered_json numbers(const Vec6& v) {
  ordered_json a = ordered_json::array();
  for (int i = 0; i < 6; ++i) a.push_back(v[i]);
  return a;
}
ordered_json range_json(const Range& r, bool angle) {
  ordered_json j;
  j["min"] = angle ? degrees_from_radians(r.min) : r.min;
  j["max"] = angle ? degrees_from_radians(r.max) : r.max;
  j["samples"] = r.samples;
  return j;
}

ordered_json box_json(const BoxShape& b) {
  return ordered_json{{"type", name_of(ShapeType::Box)},
                      {"center", numbers(b.center)},
                      {"size", numbers(b.size)},
                      {"rotation", degrees(b.rotation)}};
}
ordered_json mesh_json(const MeshShape& m) {
  return ordered_json{{"type", name_of(ShapeType::Mesh)},
                      {"path", m.path},
                      {"translation", numbers(m.translation)},
                      {"rotation", degrees(m.rotation)},
                      {"scale", m.scale}};
}
ordered_json shape_json(const Shape& s) {
  if (const auto* box = std::get_if<BoxShape>(&s)) return box_json(*box);
  if (const auto* mesh = std::get_if<MeshShape>(&s)) return mesh_json(*mesh);
  const auto& c = std::get<CylinderShape>(s);
  return ordered_json{{"type", name_of(ShapeType::Cylinder)},
                      {"center", numbers(c.center)},
                      {"radius", c.radius},
                      {"height", c.height},
                      {"rotation", degrees(c.rotation)}};
}

ordered_json to_ordered_json(const Cell& c) {
  ordered_json j;
  j["format"] = "cablecell";
  j["version"] = kFormatVersion;
  j["id"] = c.id;
  j["name"] = c.name;
  j["description"] = c.description;

  ordered_json obstacles = ordered_json::array();
  for (const auto& o : c.building.obstacles) {
    obstacles.push_back(ordered_json{{"id", o.id}, {"name", o.name}, {"shape", shape_json(o.shape)}});
  }
  j["building"] = ordered_json{{"min_corner", numbers(c.building.min_corner)},
                               {"size", numbers(c.building.size)},
                               {"obstacles", obstacles}};

  ordered_json cranes = ordered_json::array();
  for (const auto& k : c.cranes) {
    cranes.push_back(ordered_json{{"id", k.id},
                                  {"name", k.name},
                                  {"bridge_origin", numbers(k.bridge_origin)},
                                  {"bridge_direction", numbers(k.bridge_direction)},
                                  {"rail_direction", numbers(k.rail_direction)},
                                  {"bridge_length", k.bridge_length},
                                  {"rail_position", k.rail_position},
                                  {"rail_min", k.rail_min},
                                  {"rail_max", k.rail_max}});
  }
  j["cranes"] = cranes;

  ordered_json bases = ordered_json::array();
  for (const auto& b : c.bases) {
    ordered_json exits = ordered_json::array();
    for (const auto& e : b.exit_points)
      exits.push_back(ordered_json{{"id", e.id}, {"offset", numbers(e.offset)}});
    bases.push_back(ordered_json{{"id", b.id},
                                 {"name", b.name},
                                 {"crane", b.crane},
                                 {"position", b.position},
                                 {"travel_min", b.travel_min},
                                 {"travel_max", b.travel_max},
                                 {"exit_points", exits}});
  }
  j["bases"] = bases;

  ordered_json parameters = ordered_json::array();
  for (const auto& p : c.parameters) {
    ordered_json drives = ordered_json::array();
    for (const auto& d : p.drives) {
      drives.push_back(ordered_json{{"target", name_of(d.target)},
                                    {"target_id", d.id},
                                    {"origin", d.origin},
                                    {"direction", d.direction}});
    }
    parameters.push_back(ordered_json{{"id", p.id},
                                      {"name", p.name},
                                      {"lower", p.lower},
                                      {"upper", p.upper},
                                      {"initial", p.initial},
                                      {"coupling_group", p.coupling_group},
                                      {"drives", drives}});
  }
  j["parameters"] = parameters;

  const auto& pl = c.platform;
  ordered_json anchors = ordered_json::array();
  for (const auto& a : pl.anchors)
    anchors.push_back(ordered_json{{"id", a.id}, {"position", numbers(a.position)}});
  ordered_json inertia = ordered_json::array();
  for (int r = 0; r < 3; ++r) inertia.push_back(numbers(Vec3(pl.inertia.row(r).transpose())));
  j["platform"] = ordered_json{
      {"id", pl.id},
      {"name", pl.name},
      {"mass", pl.mass},
      {"center_of_mass", numbers(pl.center_of_mass)},
      {"inertia", inertia},
      {"anchors", anchors},
      {"shape", std::holds_alternative<BoxShape>(pl.shape) ? box_json(std::get<BoxShape>(pl.shape))
                                                           : mesh_json(std::get<MeshShape>(pl.shape))}};

  ordered_json types = ordered_json::array();
  for (const auto& t : c.cable_types) {
    types.push_back(ordered_json{{"id", t.id},
                                 {"name", t.name},
                                 {"young_modulus", t.young_modulus},
                                 {"area", t.area},
                                 {"weight_per_length", t.weight_per_length},
                                 {"diameter", t.diameter},
                                 {"tension_min", t.tension_min},
                                 {"tension_max", t.tension_max}});
  }
  j["cable_types"] = types;

  ordered_json cables = ordered_json::array();
  for (const auto& k : c.cables) {
    cables.push_back(
        ordered_json{{"id", k.id}, {"exit_point", k.exit_point}, {"anchor", k.anchor}, {"type", k.type}});
  }
  j["cables"] = cables;

  const auto& p = c.performance;
  j["performance"] = ordered_json{{"x", range_json(p.x, false)},
                                  {"y", range_json(p.y, false)},
                                  {"z", range_json(p.z, false)},
                                  {"theta_x", range_json(p.theta_x, true)},
                                  {"theta_y", range_json(p.theta_y, true)},
                                  {"theta_z", range_json(p.theta_z, true)},
                                  {"acc_x", range_json(p.acc_x, false)},
                                  {"acc_y", range_json(p.acc_y, false)},
                                  {"acc_z", range_json(p.acc_z, false)},
                                  {"alpha_x", range_json(p.alpha_x, false)},
                                  {"alpha_y", range_json(p.alpha_y, false)},
                                  {"alpha_z", range_json(p.alpha_z, false)},
                                  {"angular_velocity", numbers(p.angular_velocity)},
                                  {"external_wrench", numbers(p.external_wrench)}};

  ordered_json trajectories = ordered_json::array();
  for (const auto& t : c.trajectories) {
    ordered_json via = ordered_json::array();
    for (const auto& v : t.via_points) {
      via.push_back(ordered_json::array({v[0], v[1], v[2], degrees_from_radians(v[3]),
                                         degrees_from_radians(v[4]), degrees_from_radians(v[5])}));
    }
    trajectories.push_back(ordered_json{{"id", t.id},
                                        {"name", t.name},
                                        {"via_points", via},
                                        {"max_acceleration", numbers(t.max_acceleration)},
                                        {"time_to_max_velocity", t.time_to_max_velocity},
                                        {"smoothing_time", t.smoothing_time},
                                        {"sample_time", t.sample_time},
                                        {"blend", t.blend}});
  }
  j["trajectories"] = trajectories;

  const auto& a = c.analysis;
  j["analysis"] = ordered_json{{"cable_model", to_string(a.cable_model)},
                               {"bound_step", a.bound_step},
                               {"bound_tolerance", a.bound_tolerance},
                               {"online_step", a.online_step},
                               {"online_iterations", a.online_iterations},
                               {"offline_max_evaluations", a.offline_max_evaluations},
                               {"cable_clearance", a.cable_clearance},
                               {"obstacle_clearance", a.obstacle_clearance},
                               {"certification_samples", a.certification_samples},
                               {"energy_mode", to_string(a.energy_mode)},
                               {"offline_criterion", to_string(a.offline_criterion)}};
  return j;
}

void write_pretty(std::string& out, const ordered_json& j, int indent);

// Pretty printing with arrays of numbers on one line (vectors, matrix rows, via points), which
// nlohmann's dump(2) would spread over one line per number.
bool is_flat_array(const ordered_json& j) {
  return j.is_array() &&
         std::all_of(j.begin(), j.end(), [](const ordered_json& e) { return e.is_primitive(); });
}

// Small records (a range, an anchor, a cable) read best on one line.
std::string one_line_object(const ordered_json& j) {
  std::string line = "{";
  bool first = true;
  for (const auto& [key, value] : j.items()) {
    if (!value.is_primitive() && !is_flat_array(value)) return {};
    line += (first ? "" : ", ") + ordered_json(key).dump() + ": ";
    first = false;
    std::string text;
    write_pretty(text, value, 0);
    line += text;
  }
  return line + "}";
}

void write_pretty(std::string& out, const ordered_json& j, int indent) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  const std::string inner(static_cast<std::size_t>(indent + 2), ' ');
  if (j.is_object()) {
    if (j.empty()) {
      out += "{}";
      return;
    }
    if (const auto line = one_line_object(j);
        !line.empty() && line.size() + static_cast<std::size_t>(indent) <= 100) {
      out += line;
      return;
    }
    out += "{\n";
    bool first = true;
    for (const auto& [key, value] : j.items()) {
      if (!first) out += ",\n";
      first = false;
      out += inner + ordered_json(key).dump() + ": ";
      write_pretty(out, value, indent + 2);
    }
    out += "\n" + pad + "}";
  } else if (j.is_array()) {
    if (j.empty() || is_flat_array(j)) {
      out += "[";
      for (std::size_t i = 0; i < j.size(); ++i) out += (i == 0 ? "" : ", ") + j[i].dump();
      out += "]";
      return;
    }
    out += "[\n";
    for (std::size_t i = 0; i < j.size(); ++i) {
      out += inner;
      write_pretty(out, j[i], indent + 2);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out += pad + "]";
  } else {
    out += j.dump();
  }
}

}  // namespace

// ------------------------------------------------------------------------------- API

std::size_t json_nesting_depth(std::string_view text) {
  std::size_t depth = 0;
  std::size_t deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

Loaded<Cell> cell_from_json(const json& j, const std::filesystem::path& base_dir) {
  Reader reader;
  Loaded<Cell> result;
  if (!j.is_object()) {
    reader.add("", value_text(j), "must be a JSON object with \"format\": \"cablecell\"");
    result.problems = std::move(reader.problems);
    return result;
  }
  // A wrong format or version means the rest cannot be judged: stop there.
  const auto format = j.find("format");
  if (format == j.end()) {
    reader.add("/format", "", "missing required field; a cell file starts with \"format\": \"cablecell\"");
  } else if (!format->is_string() || format->get<std::string>() != "cablecell") {
    reader.add("/format", value_text(*format), "unknown format; expected \"cablecell\"");
  }
  const auto version = j.find("version");
  if (version == j.end()) {
    reader.add("/version", "", "missing required field; expected " + std::to_string(kFormatVersion));
  } else if (!version->is_number_integer() || version->get<long long>() != kFormatVersion) {
    reader.add("/version", value_text(*version),
               "unsupported version; this program reads version " + std::to_string(kFormatVersion));
  }
  if (!reader.problems.empty()) {
    result.problems = std::move(reader.problems);
    return result;
  }

  Cell cell;
  {
    Object root(reader, &j, "");
    root.get("format", Need::Required);
    root.get("version", Need::Required);
    read_cell(root, cell);
  }
  Problems parse_problems = std::move(reader.problems);
  // Semantic checks run even after parse problems so that one load reports everything; checks
  // on a field that already failed to parse, or references into a collection that lost
  // elements, would only repeat it.
  const auto within = [](const std::string& inner, const std::string& outer) {
    return inner == outer || inner.rfind(outer + "/", 0) == 0;
  };
  Problems semantic = validate(cell, base_dir);
  for (auto& p : semantic) {
    const bool repeats = std::any_of(parse_problems.begin(), parse_problems.end(),
                                     [&](const Problem& q) { return within(p.pointer, q.pointer); });
    // Reference problems say "must be the id of ... in /collection".
    const auto in = p.message.find(" in /");
    const std::string collection = in == std::string::npos ? std::string() : p.message.substr(in + 4);
    const bool unjudgeable =
        !collection.empty() &&
        std::any_of(reader.incomplete.begin(), reader.incomplete.end(),
                    [&](const std::string& i) { return within(i, collection) || within(collection, i); });
    if (!repeats && !unjudgeable) parse_problems.push_back(std::move(p));
  }
  result.problems = std::move(parse_problems);
  if (result.problems.empty()) result.value = std::move(cell);
  return result;
}

Loaded<Cell> cell_from_json_text(std::string_view text, const std::filesystem::path& base_dir) {
  // The JSON parser stops at a NUL byte as at the end of the input, so that whatever follows
  // it (the rest of a binary file, a second document) would go unread.
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    Loaded<Cell> result;
    result.problems.push_back({"", "",
                               "not valid JSON at byte " + std::to_string(nul) +
                                   ": a NUL byte, which JSON text cannot hold (is it a binary file?)"});
    return result;
  }
  SyntaxCheck syntax(text.size());
  const bool well_formed = json::sax_parse(text, &syntax);
  if (!well_formed) {
    Loaded<Cell> result;
    result.problems = std::move(syntax.problems);
    return result;
  }
  const json j = json::parse(text, nullptr, false);
  auto result = cell_from_json(j, base_dir);
  if (!syntax.problems.empty()) {
    result.problems.insert(result.problems.begin(), syntax.problems.begin(), syntax.problems.end());
    result.value.reset();
  }
  return result;
}

Loaded<Cell> load_cell(const std::filesystem::path& file) {
  Loaded<Cell> result;
  std::string text;
  std::string error;
  if (!read_regular_file(file, kMaxCellFileBytes, text, &error)) {
    result.problems.push_back(Problem{"", file.string(), "cannot read the cell file: " + error});
    return result;
  }
  return cell_from_json_text(text, file.parent_path());
}

Loaded<Cell> load_cell(std::istream& in, const std::filesystem::path& base_dir,
                       const std::string& source_name) {
  // Read in blocks up to one byte past the limit, so that an endless stream costs no more.
  std::string text;
  std::array<char, 65536> block{};
  while (in && text.size() <= kMaxCellFileBytes) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    text.append(block.data(), static_cast<std::size_t>(in.gcount()));
  }
  Loaded<Cell> result;
  if (text.size() > kMaxCellFileBytes) {
    result.problems.push_back(Problem{"", source_name,
                                      "cannot read the cell: it is larger than 16 MiB, the most Cablecell "
                                      "reads (docs/errors.md)"});
    return result;
  }
  if (in.bad()) {
    result.problems.push_back(Problem{"", source_name, "cannot read the cell: the stream failed"});
    return result;
  }
  return cell_from_json_text(text, base_dir);
}

json cell_to_json(const Cell& cell) { return json(to_ordered_json(cell)); }

std::string cell_to_json_text(const Cell& cell) {
  std::string out;
  write_pretty(out, to_ordered_json(cell), 0);
  out += "\n";
  return out;
}

bool save_cell(const Cell& cell, const std::filesystem::path& file, std::string* error) {
  return write_file_atomically(file, cell_to_json_text(cell), error);
}

std::filesystem::path with_cell_file_extension(const std::filesystem::path& path) {
  std::string name = path.filename().string();
  if (name.empty()) return path;
  const auto ends_with = [&](std::string_view end) {
    return name.size() > end.size() && name.compare(name.size() - end.size(), end.size(), end) == 0;
  };
  if (ends_with(kCellFileExtension)) return path;
  if (ends_with(".json")) {
    name.erase(name.size() - 5);
  } else if (ends_with(".cablecell")) {
    name.erase(name.size() - 10);
  }
  return path.parent_path() / (name + std::string(kCellFileExtension));
}

}  // namespace cablecell::model
