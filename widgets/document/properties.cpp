// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/document/properties.hpp"

#include "cablecell/model/field_table.hpp"
#include "cablecell/model/names.hpp"
#include "cablecell/model/units.hpp"

#include <cmath>
#include <functional>
#include <numbers>

namespace cablecell::widgets {

namespace {

using model::Cell;
using model::FieldGroup;

struct Field {
  PropertyInfo info;
  std::function<QVariant(Cell&)> get;
  std::function<void(Cell&, const QVariant&)> set;
};

using Fields = std::vector<Field>;
template <class T>
using Accessor = std::function<T&(Cell&)>;

QString utf8(const std::string& text) {
  return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

PropertyType property_type(model::FieldType type) {
  switch (type) {
    case model::FieldType::Real:
      return PropertyType::Number;
    case model::FieldType::Integer:
      return PropertyType::Integer;
    case model::FieldType::Text:
      return PropertyType::Text;
    case model::FieldType::Choice:
      return PropertyType::Choice;
    case model::FieldType::Bool:
      return PropertyType::Bool;
  }
  return PropertyType::Text;
}

// The field as model/field_table.hpp describes it, for the element at `index` (and `sub`).
PropertyInfo info_of(FieldGroup group, std::string_view key, std::size_t index = 0, std::size_t sub = 0) {
  const model::FieldSpec& spec = model::field_spec(group, key);
  PropertyInfo info;
  info.key = QString::fromStdString(spec.key);
  info.label = utf8(spec.label);
  info.type = property_type(spec.type);
  info.unit = utf8(spec.unit);
  info.degrees = spec.degrees;
  info.min = spec.limits.min;
  info.max = spec.limits.max;
  info.min_exclusive = spec.limits.min_exclusive;
  info.max_exclusive = spec.limits.max_exclusive;
  for (const auto& choice : spec.choices) info.choices << utf8(choice);
  info.pointer = QString::fromStdString(model::field_pointer(spec, index, sub));
  return info;
}

void number(Fields& out, PropertyInfo info, Accessor<double> at) {
  out.push_back({std::move(info), [at](Cell& c) { return QVariant(at(c)); },
                 [at](Cell& c, const QVariant& v) { at(c) = v.toDouble(); }});
}

void integer(Fields& out, PropertyInfo info, Accessor<int> at) {
  out.push_back({std::move(info), [at](Cell& c) { return QVariant(at(c)); },
                 [at](Cell& c, const QVariant& v) { at(c) = v.toInt(); }});
}

void text(Fields& out, PropertyInfo info, Accessor<std::string> at) {
  out.push_back({std::move(info), [at](Cell& c) { return QVariant(QString::fromStdString(at(c))); },
                 [at](Cell& c, const QVariant& v) { at(c) = v.toString().toStdString(); }});
}

// A choice among ids of the cell.
void choice(Fields& out, PropertyInfo info, QStringList choices, Accessor<std::string> at) {
  info.choices = std::move(choices);
  text(out, std::move(info), std::move(at));
}

// An enum shown as a choice of its names (model/names.hpp).
template <class E>
void enum_choice(Fields& out, PropertyInfo info, Accessor<E> at) {
  out.push_back({std::move(info),
                 [at](Cell& c) {
                   const std::string_view name = model::name_of(at(c));
                   return QVariant(QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size())));
                 },
                 [at](Cell& c, const QVariant& v) {
                   if (const auto value = model::value_of<E>(v.toString().toStdString())) at(c) = *value;
                 }});
}

void boolean(Fields& out, PropertyInfo info, Accessor<bool> at) {
  out.push_back({std::move(info), [at](Cell& c) { return QVariant(at(c)); },
                 [at](Cell& c, const QVariant& v) { at(c) = v.toBool(); }});
}

// The three fields "key.x", "key.y", "key.z" of a vector.
void vec3(Fields& out, FieldGroup group, const std::string& key, std::size_t index, Accessor<model::Vec3> at,
          std::size_t sub = 0) {
  static const char* const axes[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    number(out, info_of(group, key + "." + axes[k], index, sub),
           [at, k](Cell& c) -> double& { return at(c)[k]; });
  }
}

template <class T>
int index_of(const std::vector<T>& items, const std::string& id) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

std::pair<int, int> exit_point_index(const Cell& cell, const std::string& id) {
  for (std::size_t b = 0; b < cell.bases.size(); ++b) {
    const auto& points = cell.bases[b].exit_points;
    for (std::size_t e = 0; e < points.size(); ++e) {
      if (points[e].id == id) return {static_cast<int>(b), static_cast<int>(e)};
    }
  }
  return {-1, -1};
}

QStringList ids_of(const auto& items) {
  QStringList out;
  for (const auto& item : items) out << QString::fromStdString(item.id);
  return out;
}

void range_fields(Fields& out, const std::string& key, Accessor<model::Range> at) {
  number(out, info_of(FieldGroup::Performance, key + ".min"), [at](Cell& c) -> double& { return at(c).min; });
  number(out, info_of(FieldGroup::Performance, key + ".max"), [at](Cell& c) -> double& { return at(c).max; });
  integer(out, info_of(FieldGroup::Performance, key + ".samples"),
          [at](Cell& c) -> int& { return at(c).samples; });
}

Fields fields_of(const Cell& cell, const ElementRef& ref) {
  Fields f;
  switch (ref.kind) {
    case ElementKind::None:
      break;
    case ElementKind::Cell:
      text(f, info_of(FieldGroup::Cell, "name"), [](Cell& c) -> std::string& { return c.name; });
      text(f, info_of(FieldGroup::Cell, "description"),
           [](Cell& c) -> std::string& { return c.description; });
      break;
    case ElementKind::Building:
      vec3(f, FieldGroup::Building, "min_corner", 0,
           [](Cell& c) -> model::Vec3& { return c.building.min_corner; });
      vec3(f, FieldGroup::Building, "size", 0, [](Cell& c) -> model::Vec3& { return c.building.size; });
      break;
    case ElementKind::Obstacle: {
      const int i = index_of(cell.building.obstacles, ref.id);
      if (i < 0) break;
      const auto u = static_cast<std::size_t>(i);
      auto obstacle = [u](Cell& c) -> model::Obstacle& { return c.building.obstacles[u]; };
      const auto& shape = cell.building.obstacles[u].shape;
      if (std::holds_alternative<model::BoxShape>(shape)) {
        const FieldGroup g = FieldGroup::BoxObstacle;
        auto box = [obstacle](Cell& c) -> model::BoxShape& {
          return std::get<model::BoxShape>(obstacle(c).shape);
        };
        text(f, info_of(g, "name", u), [obstacle](Cell& c) -> std::string& { return obstacle(c).name; });
        vec3(f, g, "center", u, [box](Cell& c) -> model::Vec3& { return box(c).center; });
        vec3(f, g, "size", u, [box](Cell& c) -> model::Vec3& { return box(c).size; });
        vec3(f, g, "rotation", u, [box](Cell& c) -> model::Vec3& { return box(c).rotation; });
      } else if (std::holds_alternative<model::CylinderShape>(shape)) {
        const FieldGroup g = FieldGroup::CylinderObstacle;
        auto cyl = [obstacle](Cell& c) -> model::CylinderShape& {
          return std::get<model::CylinderShape>(obstacle(c).shape);
        };
        text(f, info_of(g, "name", u), [obstacle](Cell& c) -> std::string& { return obstacle(c).name; });
        vec3(f, g, "center", u, [cyl](Cell& c) -> model::Vec3& { return cyl(c).center; });
        number(f, info_of(g, "radius", u), [cyl](Cell& c) -> double& { return cyl(c).radius; });
        number(f, info_of(g, "height", u), [cyl](Cell& c) -> double& { return cyl(c).height; });
        vec3(f, g, "rotation", u, [cyl](Cell& c) -> model::Vec3& { return cyl(c).rotation; });
      } else {
        const FieldGroup g = FieldGroup::MeshObstacle;
        auto mesh = [obstacle](Cell& c) -> model::MeshShape& {
          return std::get<model::MeshShape>(obstacle(c).shape);
        };
        text(f, info_of(g, "name", u), [obstacle](Cell& c) -> std::string& { return obstacle(c).name; });
        text(f, info_of(g, "path", u), [mesh](Cell& c) -> std::string& { return mesh(c).path; });
        vec3(f, g, "translation", u, [mesh](Cell& c) -> model::Vec3& { return mesh(c).translation; });
        vec3(f, g, "rotation", u, [mesh](Cell& c) -> model::Vec3& { return mesh(c).rotation; });
        number(f, info_of(g, "scale", u), [mesh](Cell& c) -> double& { return mesh(c).scale; });
      }
      break;
    }
    case ElementKind::Crane: {
      const int i = index_of(cell.cranes, ref.id);
      if (i < 0) break;
      const auto u = static_cast<std::size_t>(i);
      const FieldGroup g = FieldGroup::Crane;
      auto crane = [u](Cell& c) -> model::Crane& { return c.cranes[u]; };
      text(f, info_of(g, "name", u), [crane](Cell& c) -> std::string& { return crane(c).name; });
      vec3(f, g, "bridge_origin", u, [crane](Cell& c) -> model::Vec3& { return crane(c).bridge_origin; });
      number(f, info_of(g, "bridge_length", u),
             [crane](Cell& c) -> double& { return crane(c).bridge_length; });
      number(f, info_of(g, "rail_position", u),
             [crane](Cell& c) -> double& { return crane(c).rail_position; });
      number(f, info_of(g, "rail_min", u), [crane](Cell& c) -> double& { return crane(c).rail_min; });
      number(f, info_of(g, "rail_max", u), [crane](Cell& c) -> double& { return crane(c).rail_max; });
      break;
    }
    case ElementKind::Base: {
      const int i = index_of(cell.bases, ref.id);
      if (i < 0) break;
      const auto u = static_cast<std::size_t>(i);
      const FieldGroup g = FieldGroup::Base;
      auto base = [u](Cell& c) -> model::MobileBase& { return c.bases[u]; };
      text(f, info_of(g, "name", u), [base](Cell& c) -> std::string& { return base(c).name; });
      choice(f, info_of(g, "crane", u), ids_of(cell.cranes),
             [base](Cell& c) -> std::string& { return base(c).crane; });
      number(f, info_of(g, "position", u), [base](Cell& c) -> double& { return base(c).position; });
      number(f, info_of(g, "travel_min", u), [base](Cell& c) -> double& { return base(c).travel_min; });
      number(f, info_of(g, "travel_max", u), [base](Cell& c) -> double& { return base(c).travel_max; });
      break;
    }
    case ElementKind::ExitPoint: {
      const auto [b, e] = exit_point_index(cell, ref.id);
      if (b < 0) break;
      const auto ub = static_cast<std::size_t>(b);
      const auto ue = static_cast<std::size_t>(e);
      vec3(
          f, FieldGroup::ExitPoint, "offset", ub,
          [ub, ue](Cell& c) -> model::Vec3& { return c.bases[ub].exit_points[ue].offset; }, ue);
      break;
    }
    case ElementKind::Parameter: {
      const int i = index_of(cell.parameters, ref.id);
      if (i < 0) break;
      const auto u = static_cast<std::size_t>(i);
      const FieldGroup g = FieldGroup::Parameter;
      auto par = [u](Cell& c) -> model::Parameter& { return c.parameters[u]; };
      text(f, info_of(g, "name", u), [par](Cell& c) -> std::string& { return par(c).name; });
      number(f, info_of(g, "initial", u), [par](Cell& c) -> double& { return par(c).initial; });
      number(f, info_of(g, "lower", u), [par](Cell& c) -> double& { return par(c).lower; });
      number(f, info_of(g, "upper", u), [par](Cell& c) -> double& { return par(c).upper; });
      text(f, info_of(g, "coupling_group", u),
           [par](Cell& c) -> std::string& { return par(c).coupling_group; });
      break;
    }
    case ElementKind::Platform: {
      const FieldGroup g = FieldGroup::Platform;
      auto pl = [](Cell& c) -> model::Platform& { return c.platform; };
      text(f, info_of(g, "name"), [pl](Cell& c) -> std::string& { return pl(c).name; });
      number(f, info_of(g, "mass"), [pl](Cell& c) -> double& { return pl(c).mass; });
      vec3(f, g, "center_of_mass", 0, [pl](Cell& c) -> model::Vec3& { return pl(c).center_of_mass; });
      static const char* const names[3] = {"xx", "yy", "zz"};
      for (int k = 0; k < 3; ++k) {
        number(f, info_of(g, std::string("inertia.") + names[k]),
               [k](Cell& c) -> double& { return c.platform.inertia(k, k); });
      }
      if (std::holds_alternative<model::BoxShape>(cell.platform.shape)) {
        auto box = [](Cell& c) -> model::BoxShape& { return std::get<model::BoxShape>(c.platform.shape); };
        vec3(f, FieldGroup::PlatformBox, "shape.center", 0,
             [box](Cell& c) -> model::Vec3& { return box(c).center; });
        vec3(f, FieldGroup::PlatformBox, "shape.size", 0,
             [box](Cell& c) -> model::Vec3& { return box(c).size; });
      }
      break;
    }
    case ElementKind::Anchor: {
      const int i = index_of(cell.platform.anchors, ref.id);
      if (i < 0) break;
      const auto u = static_cast<std::size_t>(i);
      vec3(f, FieldGroup::Anchor, "position", u,
           [u](Cell& c) -> model::Vec3& { return c.platform.anchors[u].position; });
      break;
    }
    case ElementKind::CableType: {
      const int i = index_of(cell.cable_types, ref.id);
      if (i < 0) break;
      const auto u = static_cast<std::size_t>(i);
      const FieldGroup g = FieldGroup::CableType;
      auto t = [u](Cell& c) -> model::CableType& { return c.cable_types[u]; };
      text(f, info_of(g, "name", u), [t](Cell& c) -> std::string& { return t(c).name; });
      number(f, info_of(g, "young_modulus", u), [t](Cell& c) -> double& { return t(c).young_modulus; });
      number(f, info_of(g, "area", u), [t](Cell& c) -> double& { return t(c).area; });
      number(f, info_of(g, "weight_per_length", u),
             [t](Cell& c) -> double& { return t(c).weight_per_length; });
      number(f, info_of(g, "diameter", u), [t](Cell& c) -> double& { return t(c).diameter; });
      number(f, info_of(g, "tension_min", u), [t](Cell& c) -> double& { return t(c).tension_min; });
      number(f, info_of(g, "tension_max", u), [t](Cell& c) -> double& { return t(c).tension_max; });
      break;
    }
    case ElementKind::Cable: {
      const int i = index_of(cell.cables, ref.id);
      if (i < 0) break;
      const auto u = static_cast<std::size_t>(i);
      const FieldGroup g = FieldGroup::Cable;
      QStringList exits;
      for (const auto& b : cell.bases) exits << ids_of(b.exit_points);
      choice(f, info_of(g, "exit_point", u), exits,
             [u](Cell& c) -> std::string& { return c.cables[u].exit_point; });
      choice(f, info_of(g, "anchor", u), ids_of(cell.platform.anchors),
             [u](Cell& c) -> std::string& { return c.cables[u].anchor; });
      choice(f, info_of(g, "type", u), ids_of(cell.cable_types),
             [u](Cell& c) -> std::string& { return c.cables[u].type; });
      break;
    }
    case ElementKind::Performance: {
      auto perf = [](Cell& c) -> model::PerformanceSet& { return c.performance; };
      using Member = model::Range model::PerformanceSet::*;
      static const std::pair<const char*, Member> ranges[12] = {{"x", &model::PerformanceSet::x},
                                                                {"y", &model::PerformanceSet::y},
                                                                {"z", &model::PerformanceSet::z},
                                                                {"theta_x", &model::PerformanceSet::theta_x},
                                                                {"theta_y", &model::PerformanceSet::theta_y},
                                                                {"theta_z", &model::PerformanceSet::theta_z},
                                                                {"acc_x", &model::PerformanceSet::acc_x},
                                                                {"acc_y", &model::PerformanceSet::acc_y},
                                                                {"acc_z", &model::PerformanceSet::acc_z},
                                                                {"alpha_x", &model::PerformanceSet::alpha_x},
                                                                {"alpha_y", &model::PerformanceSet::alpha_y},
                                                                {"alpha_z", &model::PerformanceSet::alpha_z}};
      for (const auto& [key, member] : ranges) {
        range_fields(f, key, [perf, member](Cell& c) -> model::Range& { return perf(c).*member; });
      }
      vec3(f, FieldGroup::Performance, "angular_velocity", 0,
           [perf](Cell& c) -> model::Vec3& { return perf(c).angular_velocity; });
      for (int k = 0; k < 6; ++k) {
        number(f, info_of(FieldGroup::Performance, "external_wrench." + std::to_string(k)),
               [k](Cell& c) -> double& { return c.performance.external_wrench[k]; });
      }
      break;
    }
    case ElementKind::Trajectory: {
      const int i = index_of(cell.trajectories, ref.id);
      if (i < 0) break;
      const auto u = static_cast<std::size_t>(i);
      const FieldGroup g = FieldGroup::Trajectory;
      auto t = [u](Cell& c) -> model::Trajectory& { return c.trajectories[u]; };
      text(f, info_of(g, "name", u), [t](Cell& c) -> std::string& { return t(c).name; });
      number(f, info_of(g, "time_to_max_velocity", u),
             [t](Cell& c) -> double& { return t(c).time_to_max_velocity; });
      number(f, info_of(g, "smoothing_time", u), [t](Cell& c) -> double& { return t(c).smoothing_time; });
      number(f, info_of(g, "sample_time", u), [t](Cell& c) -> double& { return t(c).sample_time; });
      boolean(f, info_of(g, "blend", u), [t](Cell& c) -> bool& { return t(c).blend; });
      break;
    }
    case ElementKind::Analysis: {
      const FieldGroup g = FieldGroup::Analysis;
      auto a = [](Cell& c) -> model::AnalysisSettings& { return c.analysis; };
      enum_choice<model::CableModel>(f, info_of(g, "cable_model"),
                                     [a](Cell& c) -> model::CableModel& { return a(c).cable_model; });
      number(f, info_of(g, "bound_step"), [a](Cell& c) -> double& { return a(c).bound_step; });
      number(f, info_of(g, "bound_tolerance"), [a](Cell& c) -> double& { return a(c).bound_tolerance; });
      number(f, info_of(g, "online_step"), [a](Cell& c) -> double& { return a(c).online_step; });
      integer(f, info_of(g, "online_iterations"), [a](Cell& c) -> int& { return a(c).online_iterations; });
      integer(f, info_of(g, "offline_max_evaluations"),
              [a](Cell& c) -> int& { return a(c).offline_max_evaluations; });
      number(f, info_of(g, "cable_clearance"), [a](Cell& c) -> double& { return a(c).cable_clearance; });
      number(f, info_of(g, "obstacle_clearance"),
             [a](Cell& c) -> double& { return a(c).obstacle_clearance; });
      integer(f, info_of(g, "certification_samples"),
              [a](Cell& c) -> int& { return a(c).certification_samples; });
      enum_choice<model::EnergyMode>(f, info_of(g, "energy_mode"),
                                     [a](Cell& c) -> model::EnergyMode& { return a(c).energy_mode; });
      enum_choice<model::OfflineCriterion>(
          f, info_of(g, "offline_criterion"),
          [a](Cell& c) -> model::OfflineCriterion& { return a(c).offline_criterion; });
      break;
    }
  }
  return f;
}

const Field* find_field(const Fields& fields, const QString& key) {
  for (const auto& field : fields) {
    if (field.info.key == key) return &field;
  }
  return nullptr;
}

QString format_number(double v) { return QString::number(v, 'g', 10); }

// The limit written in the unit the user sees.
QString shown(const PropertyInfo& info, double si) {
  const double v = info.degrees ? model::degrees_from_radians(si) : si;
  return info.unit.isEmpty() ? format_number(v) : format_number(v) + " " + info.unit;
}

}  // namespace

QString describe(const ElementRef& ref) {
  if (ref.id.empty()) return QString::fromLatin1(kind_name(ref.kind));
  return QString::fromLatin1(kind_name(ref.kind)) + " " + QString::fromStdString(ref.id);
}

const char* kind_name(ElementKind kind) {
  switch (kind) {
    case ElementKind::None:
      return "nothing";
    case ElementKind::Cell:
      return "cell";
    case ElementKind::Building:
      return "building";
    case ElementKind::Obstacle:
      return "obstacle";
    case ElementKind::Crane:
      return "crane";
    case ElementKind::Base:
      return "base";
    case ElementKind::ExitPoint:
      return "exit point";
    case ElementKind::Parameter:
      return "parameter";
    case ElementKind::Platform:
      return "platform";
    case ElementKind::Anchor:
      return "anchor";
    case ElementKind::CableType:
      return "cable type";
    case ElementKind::Cable:
      return "cable";
    case ElementKind::Performance:
      return "performance set";
    case ElementKind::Trajectory:
      return "trajectory";
    case ElementKind::Analysis:
      return "analysis settings";
  }
  return "?";
}

bool element_exists(const Cell& cell, const ElementRef& ref) {
  switch (ref.kind) {
    case ElementKind::None:
      return false;
    case ElementKind::Obstacle:
      return index_of(cell.building.obstacles, ref.id) >= 0;
    case ElementKind::Crane:
      return index_of(cell.cranes, ref.id) >= 0;
    case ElementKind::Base:
      return index_of(cell.bases, ref.id) >= 0;
    case ElementKind::ExitPoint:
      return exit_point_index(cell, ref.id).first >= 0;
    case ElementKind::Parameter:
      return index_of(cell.parameters, ref.id) >= 0;
    case ElementKind::Anchor:
      return index_of(cell.platform.anchors, ref.id) >= 0;
    case ElementKind::CableType:
      return index_of(cell.cable_types, ref.id) >= 0;
    case ElementKind::Cable:
      return index_of(cell.cables, ref.id) >= 0;
    case ElementKind::Trajectory:
      return index_of(cell.trajectories, ref.id) >= 0;
    default:
      return true;
  }
}

std::vector<PropertyInfo> element_properties(const Cell& cell, const ElementRef& ref) {
  std::vector<PropertyInfo> out;
  for (const auto& field : fields_of(cell, ref)) out.push_back(field.info);
  return out;
}

std::optional<PropertyInfo> property_info(const Cell& cell, const ElementRef& ref, const QString& key) {
  const Fields fields = fields_of(cell, ref);
  if (const Field* field = find_field(fields, key)) return field->info;
  return std::nullopt;
}

std::optional<QVariant> property_value(const Cell& cell, const ElementRef& ref, const QString& key) {
  const Fields fields = fields_of(cell, ref);
  const Field* field = find_field(fields, key);
  if (!field) return std::nullopt;
  // The accessors are shared with the setters; reading through them does not modify the cell.
  return field->get(const_cast<Cell&>(cell));
}

bool set_property_value(Cell& cell, const ElementRef& ref, const QString& key, const QVariant& value,
                        QString* error) {
  auto fail = [error](const QString& message) {
    if (error) *error = message;
    return false;
  };
  const Fields fields = fields_of(cell, ref);
  const Field* field = find_field(fields, key);
  if (!field) return fail(QString("%1 has no property \"%2\"").arg(describe(ref), key));
  const PropertyInfo& info = field->info;
  const QString where = QString("%1 (%2)").arg(info.label, info.pointer);
  switch (info.type) {
    case PropertyType::Number:
    case PropertyType::Integer: {
      bool ok = false;
      const double v = value.toDouble(&ok);
      if (!ok || !std::isfinite(v))
        return fail(QString("%1: \"%2\" is not a number").arg(where, value.toString()));
      if (info.type == PropertyType::Integer && std::floor(v) != v) {
        return fail(QString("%1: %2 must be a whole number").arg(where, format_number(v)));
      }
      if (info.min_exclusive ? !(v > info.min) : !(v >= info.min)) {
        return fail(QString("%1: %2 must be %3 %4")
                        .arg(where, shown(info, v), QString::fromLatin1(info.min_exclusive ? ">" : ">="),
                             shown(info, info.min)));
      }
      if (info.max_exclusive ? !(v < info.max) : !(v <= info.max)) {
        return fail(QString("%1: %2 must be %3 %4")
                        .arg(where, shown(info, v), QString::fromLatin1(info.max_exclusive ? "<" : "<="),
                             shown(info, info.max)));
      }
      field->set(cell, info.type == PropertyType::Integer ? QVariant(static_cast<int>(v)) : QVariant(v));
      return true;
    }
    case PropertyType::Choice: {
      const QString v = value.toString();
      if (!info.choices.contains(v)) {
        return fail(QString("%1: \"%2\" is not one of %3").arg(where, v, info.choices.join(", ")));
      }
      field->set(cell, v);
      return true;
    }
    case PropertyType::Text:
      field->set(cell, value.toString());
      return true;
    case PropertyType::Bool:
      field->set(cell, value.toBool());
      return true;
  }
  return fail(where + ": unsupported property type");
}

QString element_label(const Cell& cell, const ElementRef& ref) {
  auto named = [](const std::string& name, const std::string& id) {
    const QString qid = QString::fromStdString(id);
    return name.empty() ? qid : QString::fromStdString(name) + " (" + qid + ")";
  };
  switch (ref.kind) {
    case ElementKind::Cell:
      return cell.name.empty() ? QString::fromStdString(cell.id) : QString::fromStdString(cell.name);
    case ElementKind::Building:
      return QStringLiteral("Building");
    case ElementKind::Platform:
      return cell.platform.name.empty() ? QStringLiteral("Platform")
                                        : "Platform: " + QString::fromStdString(cell.platform.name);
    case ElementKind::Performance:
      return QStringLiteral("Performance set");
    case ElementKind::Analysis:
      return QStringLiteral("Analysis settings");
    case ElementKind::Obstacle: {
      const int i = index_of(cell.building.obstacles, ref.id);
      return i < 0 ? QString() : named(cell.building.obstacles[static_cast<std::size_t>(i)].name, ref.id);
    }
    case ElementKind::Crane: {
      const int i = index_of(cell.cranes, ref.id);
      return i < 0 ? QString() : named(cell.cranes[static_cast<std::size_t>(i)].name, ref.id);
    }
    case ElementKind::Base: {
      const int i = index_of(cell.bases, ref.id);
      return i < 0 ? QString() : named(cell.bases[static_cast<std::size_t>(i)].name, ref.id);
    }
    case ElementKind::Parameter: {
      const int i = index_of(cell.parameters, ref.id);
      return i < 0 ? QString() : named(cell.parameters[static_cast<std::size_t>(i)].name, ref.id);
    }
    case ElementKind::CableType: {
      const int i = index_of(cell.cable_types, ref.id);
      return i < 0 ? QString() : named(cell.cable_types[static_cast<std::size_t>(i)].name, ref.id);
    }
    case ElementKind::Trajectory: {
      const int i = index_of(cell.trajectories, ref.id);
      return i < 0 ? QString() : named(cell.trajectories[static_cast<std::size_t>(i)].name, ref.id);
    }
    case ElementKind::Cable: {
      const int i = index_of(cell.cables, ref.id);
      if (i < 0) return {};
      const auto& c = cell.cables[static_cast<std::size_t>(i)];
      return QString("%1: %2 → %3")
          .arg(QString::fromStdString(c.id), QString::fromStdString(c.exit_point),
               QString::fromStdString(c.anchor));
    }
    default:
      return QString::fromStdString(ref.id);
  }
}

}  // namespace cablecell::widgets
