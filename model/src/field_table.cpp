// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/model/field_table.hpp"

#include "cablecell/model/names.hpp"

#include <stdexcept>

namespace cablecell::model {
namespace {

// The limits of the fields with a rule of their own.
constexpr FieldLimits kMassLimits{0.0, kMaxMass, true};
constexpr FieldLimits kInertiaLimits{0.0, kMaxInertia, true};  // a principal moment is > 0
// s is measured from the start of the bridge: the travel starts there at the earliest, and the
// base's fixed s and the travel's end lie at or after the travel's start.
constexpr FieldLimits kBridgeCoordinateLimits{0.0, kMaxLength};
constexpr FieldLimits kYoungModulusLimits{0.0, kMaxYoungModulus, true};
constexpr FieldLimits kCableAreaLimits{0.0, kMaxCableArea, true};
constexpr FieldLimits kWeightPerLengthLimits{0.0, kMaxWeightPerLength, true};
// The minimum must stay below the maximum tension, itself at most kMaxTension.
constexpr FieldLimits kTensionMinLimits{0.0, kMaxTension, false, true};
constexpr FieldLimits kTensionMaxLimits{0.0, kMaxTension, true};
constexpr FieldLimits kAccelerationLimits{-kMaxAcceleration, kMaxAcceleration};
// A sample count beyond the case limit makes the set too large whatever the other counts.
constexpr FieldLimits kSampleLimits{1.0, kMaxPerformanceCases};
constexpr FieldLimits kAngularVelocityLimits{-kMaxAngularVelocity, kMaxAngularVelocity};
constexpr FieldLimits kForceLimits{-kMaxForce, kMaxForce};
constexpr FieldLimits kMomentLimits{-kMaxMoment, kMaxMoment};
constexpr FieldLimits kBoundStepLimits{kMinBoundStep, kMaxLength};
constexpr FieldLimits kBoundToleranceLimits{kMinBoundTolerance, kMaxLength};
constexpr FieldLimits kOnlineStepLimits{kMinOnlineStep, kMaxLength};
constexpr FieldLimits kIterationLimits{1.0, kMaxIntegerField};
constexpr FieldLimits kCertificationLimits{0.0, kMaxCertificationSamples};

class Builder {
 public:
  explicit Builder(std::vector<FieldSpec>& out) : out_(out) {}

  Builder& group(FieldGroup g, std::string prefix) {
    group_ = g;
    prefix_ = std::move(prefix);
    return *this;
  }

  void number(std::string key, std::string label, std::string unit, std::string pointer, FieldLimits limits) {
    add(std::move(key), std::move(label), FieldType::Real, std::move(unit), std::move(pointer), limits);
  }

  void angle(std::string key, std::string label, std::string pointer) {
    add(std::move(key), std::move(label), FieldType::Real, "°", std::move(pointer), kAngleLimits);
    out_.back().degrees = true;
  }

  void integer(std::string key, std::string label, std::string pointer, FieldLimits limits) {
    add(std::move(key), std::move(label), FieldType::Integer, {}, std::move(pointer), limits);
  }

  void text(std::string key, std::string label, std::string pointer) {
    add(std::move(key), std::move(label), FieldType::Text, {}, std::move(pointer), {});
  }

  // A choice among ids of the cell (cranes, exit points, ...): the editor lists them.
  void reference(std::string key, std::string label, std::string pointer) {
    add(std::move(key), std::move(label), FieldType::Choice, {}, std::move(pointer), {});
  }

  template <class E>
  void enumeration(std::string key, std::string label, std::string pointer) {
    add(std::move(key), std::move(label), FieldType::Choice, {}, std::move(pointer), {});
    for (const auto name : names_of<E>()) out_.back().choices.emplace_back(name);
  }

  void boolean(std::string key, std::string label, std::string pointer) {
    add(std::move(key), std::move(label), FieldType::Bool, {}, std::move(pointer), {});
  }

  // Three fields "key.x", "key.y", "key.z" at pointer/0, /1, /2.
  void vec3(const std::string& key, const std::string& label, const std::string& unit,
            const std::string& pointer, FieldLimits limits, bool degrees = false) {
    static const char* const axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      const std::string axis = axes[k];
      const std::string at = pointer + "/" + std::to_string(k);
      if (degrees) {
        angle(key + "." + axis, label + " " + axis, at);
      } else {
        number(key + "." + axis, label + " " + axis, unit, at, limits);
      }
    }
  }

  // A performance range: "key.min", "key.max" and "key.samples".
  void range(const std::string& key, const std::string& label, const std::string& unit, bool degrees,
             FieldLimits limits) {
    const std::string pointer = "/" + key;
    if (degrees) {
      angle(key + ".min", label + " min", pointer + "/min");
      angle(key + ".max", label + " max", pointer + "/max");
    } else {
      number(key + ".min", label + " min", unit, pointer + "/min", limits);
      number(key + ".max", label + " max", unit, pointer + "/max", limits);
    }
    integer(key + ".samples", label + " samples", pointer + "/samples", kSampleLimits);
  }

 private:
  void add(std::string key, std::string label, FieldType type, std::string unit, std::string pointer,
           FieldLimits limits) {
    FieldSpec spec;
    spec.group = group_;
    spec.key = std::move(key);
    spec.label = std::move(label);
    spec.type = type;
    spec.unit = std::move(unit);
    spec.limits = limits;
    spec.pointer = prefix_ + pointer;
    out_.push_back(std::move(spec));
  }

  std::vector<FieldSpec>& out_;
  FieldGroup group_ = FieldGroup::Cell;
  std::string prefix_;
};

std::vector<FieldSpec> make_table() {
  std::vector<FieldSpec> table;
  Builder b(table);

  b.group(FieldGroup::Cell, "");
  b.text("name", "Name", "/name");
  b.text("description", "Description", "/description");

  b.group(FieldGroup::Building, "/building");
  b.vec3("min_corner", "Min corner", "m", "/min_corner", kCoordinateLimits);
  b.vec3("size", "Size", "m", "/size", kLengthLimits);

  b.group(FieldGroup::BoxObstacle, "/building/obstacles/%1");
  b.text("name", "Name", "/name");
  b.vec3("center", "Centre", "m", "/shape/center", kCoordinateLimits);
  b.vec3("size", "Size", "m", "/shape/size", kLengthLimits);
  b.vec3("rotation", "Rotation", "°", "/shape/rotation", kAngleLimits, true);

  b.group(FieldGroup::CylinderObstacle, "/building/obstacles/%1");
  b.text("name", "Name", "/name");
  b.vec3("center", "Centre", "m", "/shape/center", kCoordinateLimits);
  b.number("radius", "Radius", "m", "/shape/radius", kLengthLimits);
  b.number("height", "Height", "m", "/shape/height", kLengthLimits);
  b.vec3("rotation", "Rotation", "°", "/shape/rotation", kAngleLimits, true);

  b.group(FieldGroup::MeshObstacle, "/building/obstacles/%1");
  b.text("name", "Name", "/name");
  b.text("path", "Mesh file", "/shape/path");
  b.vec3("translation", "Translation", "m", "/shape/translation", kCoordinateLimits);
  b.vec3("rotation", "Rotation", "°", "/shape/rotation", kAngleLimits, true);
  b.number("scale", "Scale", "", "/shape/scale", kPositiveLimits);

  b.group(FieldGroup::Crane, "/cranes/%1");
  b.text("name", "Name", "/name");
  b.vec3("bridge_origin", "Bridge origin", "m", "/bridge_origin", kCoordinateLimits);
  b.number("bridge_length", "Bridge length", "m", "/bridge_length", kLengthLimits);
  b.number("rail_position", "Rail position", "m", "/rail_position", kCoordinateLimits);
  b.number("rail_min", "Rail min", "m", "/rail_min", kCoordinateLimits);
  b.number("rail_max", "Rail max", "m", "/rail_max", kCoordinateLimits);

  b.group(FieldGroup::Base, "/bases/%1");
  b.text("name", "Name", "/name");
  b.reference("crane", "Crane", "/crane");
  b.number("position", "Position s", "m", "/position", kBridgeCoordinateLimits);
  b.number("travel_min", "Travel min", "m", "/travel_min", kBridgeCoordinateLimits);
  b.number("travel_max", "Travel max", "m", "/travel_max", kBridgeCoordinateLimits);

  b.group(FieldGroup::ExitPoint, "/bases/%1/exit_points/%2");
  b.vec3("offset", "Offset (bridge, rail, up)", "m", "/offset", kCoordinateLimits);

  b.group(FieldGroup::Parameter, "/parameters/%1");
  b.text("name", "Name", "/name");
  b.number("initial", "Value r", "m", "/initial", kCoordinateLimits);
  b.number("lower", "Lower limit", "m", "/lower", kCoordinateLimits);
  b.number("upper", "Upper limit", "m", "/upper", kCoordinateLimits);
  b.text("coupling_group", "Coupling group", "/coupling_group");

  b.group(FieldGroup::Platform, "/platform");
  b.text("name", "Name", "/name");
  b.number("mass", "Mass", "kg", "/mass", kMassLimits);
  b.vec3("center_of_mass", "Centre of mass", "m", "/center_of_mass", kCoordinateLimits);
  for (int k = 0; k < 3; ++k) {
    const std::string axes[3] = {"xx", "yy", "zz"};
    const std::string i = std::to_string(k);
    b.number("inertia." + axes[k], "Inertia I" + axes[k], "kg m²", "/inertia/" + i + "/" + i, kInertiaLimits);
  }

  b.group(FieldGroup::PlatformBox, "/platform/shape");
  b.vec3("shape.center", "Shape centre", "m", "/center", kCoordinateLimits);
  b.vec3("shape.size", "Shape size", "m", "/size", kLengthLimits);

  b.group(FieldGroup::Anchor, "/platform/anchors/%1");
  b.vec3("position", "Position (platform frame)", "m", "/position", kCoordinateLimits);

  b.group(FieldGroup::CableType, "/cable_types/%1");
  b.text("name", "Name", "/name");
  b.number("young_modulus", "Young's modulus E", "Pa", "/young_modulus", kYoungModulusLimits);
  b.number("area", "Section A0", "m²", "/area", kCableAreaLimits);
  b.number("weight_per_length", "Weight per length w", "N/m", "/weight_per_length", kWeightPerLengthLimits);
  b.number("diameter", "Diameter", "m", "/diameter", kLengthLimits);
  b.number("tension_min", "Minimum tension", "N", "/tension_min", kTensionMinLimits);
  b.number("tension_max", "Maximum tension", "N", "/tension_max", kTensionMaxLimits);

  b.group(FieldGroup::Cable, "/cables/%1");
  b.reference("exit_point", "Exit point", "/exit_point");
  b.reference("anchor", "Anchor", "/anchor");
  b.reference("type", "Cable type", "/type");

  b.group(FieldGroup::Performance, "/performance");
  b.range("x", "x", "m", false, kCoordinateLimits);
  b.range("y", "y", "m", false, kCoordinateLimits);
  b.range("z", "z", "m", false, kCoordinateLimits);
  b.range("theta_x", "θx", "", true, kAngleLimits);
  b.range("theta_y", "θy", "", true, kAngleLimits);
  b.range("theta_z", "θz", "", true, kAngleLimits);
  b.range("acc_x", "Acceleration x", "m/s²", false, kAccelerationLimits);
  b.range("acc_y", "Acceleration y", "m/s²", false, kAccelerationLimits);
  b.range("acc_z", "Acceleration z", "m/s²", false, kAccelerationLimits);
  b.range("alpha_x", "Angular acc. x", "rad/s²", false, kAccelerationLimits);
  b.range("alpha_y", "Angular acc. y", "rad/s²", false, kAccelerationLimits);
  b.range("alpha_z", "Angular acc. z", "rad/s²", false, kAccelerationLimits);
  b.vec3("angular_velocity", "Angular velocity", "rad/s", "/angular_velocity", kAngularVelocityLimits);
  static const char* const wrench[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  for (int k = 0; k < 6; ++k) {
    const std::string i = std::to_string(k);
    b.number("external_wrench." + i, std::string("External ") + wrench[k], k < 3 ? "N" : "N m",
             "/external_wrench/" + i, k < 3 ? kForceLimits : kMomentLimits);
  }

  b.group(FieldGroup::Trajectory, "/trajectories/%1");
  b.text("name", "Name", "/name");
  b.number("time_to_max_velocity", "Time to max velocity", "s", "/time_to_max_velocity",
           kTrajectoryTimeLimits);
  b.number("smoothing_time", "Smoothing time", "s", "/smoothing_time", FieldLimits{0.0, kMaxTrajectoryTime});
  b.number("sample_time", "Sample time", "s", "/sample_time", kTrajectoryTimeLimits);
  b.boolean("blend", "Blend via points", "/blend");

  b.group(FieldGroup::Analysis, "/analysis");
  b.enumeration<CableModel>("cable_model", "Cable model", "/cable_model");
  b.number("bound_step", "Bound step dr", "m", "/bound_step", kBoundStepLimits);
  b.number("bound_tolerance", "Bound tolerance", "m", "/bound_tolerance", kBoundToleranceLimits);
  b.number("online_step", "Online step Δr", "m", "/online_step", kOnlineStepLimits);
  b.integer("online_iterations", "Online iterations", "/online_iterations", kIterationLimits);
  b.integer("offline_max_evaluations", "Offline max evaluations", "/offline_max_evaluations",
            kIterationLimits);
  b.number("cable_clearance", "Cable clearance", "m", "/cable_clearance", kClearanceLimits);
  b.number("obstacle_clearance", "Obstacle clearance", "m", "/obstacle_clearance", kClearanceLimits);
  b.integer("certification_samples", "Certification samples", "/certification_samples", kCertificationLimits);
  b.enumeration<EnergyMode>("energy_mode", "Energy mode", "/energy_mode");
  b.enumeration<OfflineCriterion>("offline_criterion", "Offline criterion", "/offline_criterion");
  return table;
}

}  // namespace

const std::vector<FieldSpec>& field_table() {
  static const std::vector<FieldSpec> table = make_table();
  return table;
}

const FieldSpec* find_field(FieldGroup group, std::string_view key) {
  for (const auto& field : field_table()) {
    if (field.group == group && field.key == key) return &field;
  }
  return nullptr;
}

const FieldSpec& field_spec(FieldGroup group, std::string_view key) {
  if (const FieldSpec* field = find_field(group, key)) return *field;
  throw std::logic_error("the field table has no field \"" + std::string(key) + "\" in group " +
                         std::to_string(static_cast<int>(group)));
}

std::string field_pointer(const FieldSpec& field, std::size_t index, std::size_t sub) {
  std::string out;
  const std::string& p = field.pointer;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] == '%' && i + 1 < p.size() && (p[i + 1] == '1' || p[i + 1] == '2')) {
      out += std::to_string(p[i + 1] == '1' ? index : sub);
      ++i;
    } else {
      out += p[i];
    }
  }
  return out;
}

}  // namespace cablecell::model
