#include "widgets/document/properties.hpp"

#include "cablecell/model/units.hpp"

#include <cmath>
#include <functional>
#include <numbers>

namespace cablecell::widgets {

namespace {

using model::Cell;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Limits {
  double min = -kInf;
  double max = kInf;
  bool min_exclusive = false;
};
constexpr Limits kAny{};
constexpr Limits kPositive{0.0, kInf, true};
constexpr Limits kNonNegative{0.0, kInf, false};

struct Field {
  PropertyInfo info;
  std::function<QVariant(Cell&)> get;
  std::function<void(Cell&, const QVariant&)> set;
};

using Fields = std::vector<Field>;
template <class T>
using Accessor = std::function<T&(Cell&)>;

PropertyInfo make_info(QString key, QString label, PropertyType type, QString unit, QString pointer,
                       Limits limits = kAny) {
  PropertyInfo info;
  info.key = std::move(key);
  info.label = std::move(label);
  info.type = type;
  info.unit = std::move(unit);
  info.pointer = std::move(pointer);
  info.min = limits.min;
  info.max = limits.max;
  info.min_exclusive = limits.min_exclusive;
  return info;
}

void number(Fields& out, QString key, QString label, QString unit, QString pointer, Accessor<double> at,
            Limits limits = kAny) {
  out.push_back({make_info(std::move(key), std::move(label), PropertyType::Number, std::move(unit),
                           std::move(pointer), limits),
                 [at](Cell& c) { return QVariant(at(c)); },
                 [at](Cell& c, const QVariant& v) { at(c) = v.toDouble(); }});
}

void angle(Fields& out, QString key, QString label, QString pointer, Accessor<double> at,
           Limits limits = kAny) {
  number(out, std::move(key), std::move(label), QStringLiteral("°"), std::move(pointer), std::move(at),
         limits);
  out.back().info.degrees = true;
}

void integer(Fields& out, QString key, QString label, QString pointer, Accessor<int> at, Limits limits) {
  out.push_back(
      {make_info(std::move(key), std::move(label), PropertyType::Integer, {}, std::move(pointer), limits),
       [at](Cell& c) { return QVariant(at(c)); }, [at](Cell& c, const QVariant& v) { at(c) = v.toInt(); }});
}

void text(Fields& out, QString key, QString label, QString pointer, Accessor<std::string> at) {
  out.push_back({make_info(std::move(key), std::move(label), PropertyType::Text, {}, std::move(pointer)),
                 [at](Cell& c) { return QVariant(QString::fromStdString(at(c))); },
                 [at](Cell& c, const QVariant& v) { at(c) = v.toString().toStdString(); }});
}

void choice(Fields& out, QString key, QString label, QString pointer, QStringList choices,
            Accessor<std::string> at) {
  PropertyInfo info =
      make_info(std::move(key), std::move(label), PropertyType::Choice, {}, std::move(pointer));
  info.choices = std::move(choices);
  out.push_back({info, [at](Cell& c) { return QVariant(QString::fromStdString(at(c))); },
                 [at](Cell& c, const QVariant& v) { at(c) = v.toString().toStdString(); }});
}

// An enum shown as a choice of words.
template <class E>
void enum_choice(Fields& out, QString key, QString label, QString pointer, QStringList words,
                 Accessor<E> at) {
  PropertyInfo info =
      make_info(std::move(key), std::move(label), PropertyType::Choice, {}, std::move(pointer));
  info.choices = words;
  out.push_back({info, [at, words](Cell& c) { return QVariant(words.value(static_cast<int>(at(c)))); },
                 [at, words](Cell& c, const QVariant& v) {
                   const auto index = words.indexOf(v.toString());
                   if (index >= 0) at(c) = static_cast<E>(index);
                 }});
}

void boolean(Fields& out, QString key, QString label, QString pointer, Accessor<bool> at) {
  out.push_back({make_info(std::move(key), std::move(label), PropertyType::Bool, {}, std::move(pointer)),
                 [at](Cell& c) { return QVariant(at(c)); },
                 [at](Cell& c, const QVariant& v) { at(c) = v.toBool(); }});
}

void vec3(Fields& out, const QString& key, const QString& label, const QString& unit, const QString& pointer,
          Accessor<model::Vec3> at, Limits limits = kAny, bool degrees = false) {
  static const char* const axes[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    const QString axis = QString::fromLatin1(axes[k]);
    auto component = [at, k](Cell& c) -> double& { return at(c)[k]; };
    if (degrees) {
      angle(out, key + "." + axis, label + " " + axis, pointer + "/" + QString::number(k), component, limits);
    } else {
      number(out, key + "." + axis, label + " " + axis, unit, pointer + "/" + QString::number(k), component,
             limits);
    }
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

void range_fields(Fields& out, const QString& key, const QString& label, const QString& unit, bool degrees,
                  Accessor<model::Range> at) {
  const QString pointer = "/performance/" + key;
  auto min = [at](Cell& c) -> double& { return at(c).min; };
  auto max = [at](Cell& c) -> double& { return at(c).max; };
  if (degrees) {
    angle(out, key + ".min", label + " min", pointer + "/min", min);
    angle(out, key + ".max", label + " max", pointer + "/max", max);
  } else {
    number(out, key + ".min", label + " min", unit, pointer + "/min", min);
    number(out, key + ".max", label + " max", unit, pointer + "/max", max);
  }
  integer(
      out, key + ".samples", label + " samples", pointer + "/samples",
      [at](Cell& c) -> int& { return at(c).samples; }, Limits{1.0, 1000.0, false});
}

Fields fields_of(const Cell& cell, const ElementRef& ref) {
  Fields f;
  switch (ref.kind) {
    case ElementKind::None:
      break;
    case ElementKind::Cell:
      text(f, "name", "Name", "/name", [](Cell& c) -> std::string& { return c.name; });
      text(f, "description", "Description", "/description",
           [](Cell& c) -> std::string& { return c.description; });
      break;
    case ElementKind::Building:
      vec3(f, "min_corner", "Min corner", "m", "/building/min_corner",
           [](Cell& c) -> model::Vec3& { return c.building.min_corner; });
      vec3(
          f, "size", "Size", "m", "/building/size", [](Cell& c) -> model::Vec3& { return c.building.size; },
          kPositive);
      break;
    case ElementKind::Obstacle: {
      const int i = index_of(cell.building.obstacles, ref.id);
      if (i < 0) break;
      const auto u = static_cast<std::size_t>(i);
      const QString p = QString("/building/obstacles/%1").arg(i);
      auto obstacle = [u](Cell& c) -> model::Obstacle& { return c.building.obstacles[u]; };
      text(f, "name", "Name", p + "/name", [obstacle](Cell& c) -> std::string& { return obstacle(c).name; });
      const auto& shape = cell.building.obstacles[u].shape;
      if (std::holds_alternative<model::BoxShape>(shape)) {
        auto box = [obstacle](Cell& c) -> model::BoxShape& {
          return std::get<model::BoxShape>(obstacle(c).shape);
        };
        vec3(f, "center", "Centre", "m", p + "/shape/center",
             [box](Cell& c) -> model::Vec3& { return box(c).center; });
        vec3(
            f, "size", "Size", "m", p + "/shape/size", [box](Cell& c) -> model::Vec3& { return box(c).size; },
            kPositive);
        vec3(
            f, "rotation", "Rotation", "°", p + "/shape/rotation",
            [box](Cell& c) -> model::Vec3& { return box(c).rotation; }, kAny, true);
      } else if (std::holds_alternative<model::CylinderShape>(shape)) {
        auto cyl = [obstacle](Cell& c) -> model::CylinderShape& {
          return std::get<model::CylinderShape>(obstacle(c).shape);
        };
        vec3(f, "center", "Centre", "m", p + "/shape/center",
             [cyl](Cell& c) -> model::Vec3& { return cyl(c).center; });
        number(
            f, "radius", "Radius", "m", p + "/shape/radius",
            [cyl](Cell& c) -> double& { return cyl(c).radius; }, kPositive);
        number(
            f, "height", "Height", "m", p + "/shape/height",
            [cyl](Cell& c) -> double& { return cyl(c).height; }, kPositive);
        vec3(
            f, "rotation", "Rotation", "°", p + "/shape/rotation",
            [cyl](Cell& c) -> model::Vec3& { return cyl(c).rotation; }, kAny, true);
      } else {
        auto mesh = [obstacle](Cell& c) -> model::MeshShape& {
          return std::get<model::MeshShape>(obstacle(c).shape);
        };
        text(f, "path", "Mesh file", p + "/shape/path",
             [mesh](Cell& c) -> std::string& { return mesh(c).path; });
        vec3(f, "translation", "Translation", "m", p + "/shape/translation",
             [mesh](Cell& c) -> model::Vec3& { return mesh(c).translation; });
        vec3(
            f, "rotation", "Rotation", "°", p + "/shape/rotation",
            [mesh](Cell& c) -> model::Vec3& { return mesh(c).rotation; }, kAny, true);
        number(
            f, "scale", "Scale", "", p + "/shape/scale", [mesh](Cell& c) -> double& { return mesh(c).scale; },
            kPositive);
      }
      break;
    }
    case ElementKind::Crane: {
      const int i = index_of(cell.cranes, ref.id);
      if (i < 0) break;
      const auto u = static_cast<std::size_t>(i);
      const QString p = QString("/cranes/%1").arg(i);
      auto crane = [u](Cell& c) -> model::Crane& { return c.cranes[u]; };
      text(f, "name", "Name", p + "/name", [crane](Cell& c) -> std::string& { return crane(c).name; });
      vec3(f, "bridge_origin", "Bridge origin", "m", p + "/bridge_origin",
           [crane](Cell& c) -> model::Vec3& { return crane(c).bridge_origin; });
      number(
          f, "bridge_length", "Bridge length", "m", p + "/bridge_length",
          [crane](Cell& c) -> double& { return crane(c).bridge_length; }, kPositive);
      number(f, "rail_position", "Rail position", "m", p + "/rail_position",
             [crane](Cell& c) -> double& { return crane(c).rail_position; });
      number(f, "rail_min", "Rail min", "m", p + "/rail_min",
             [crane](Cell& c) -> double& { return crane(c).rail_min; });
      number(f, "rail_max", "Rail max", "m", p + "/rail_max",
             [crane](Cell& c) -> double& { return crane(c).rail_max; });
      break;
    }
    case ElementKind::Base: {
      const int i = index_of(cell.bases, ref.id);
      if (i < 0) break;
      const auto u = static_cast<std::size_t>(i);
      const QString p = QString("/bases/%1").arg(i);
      auto base = [u](Cell& c) -> model::MobileBase& { return c.bases[u]; };
      text(f, "name", "Name", p + "/name", [base](Cell& c) -> std::string& { return base(c).name; });
      choice(f, "crane", "Crane", p + "/crane", ids_of(cell.cranes),
             [base](Cell& c) -> std::string& { return base(c).crane; });
      number(f, "position", "Position s", "m", p + "/position",
             [base](Cell& c) -> double& { return base(c).position; });
      number(f, "travel_min", "Travel min", "m", p + "/travel_min",
             [base](Cell& c) -> double& { return base(c).travel_min; });
      number(f, "travel_max", "Travel max", "m", p + "/travel_max",
             [base](Cell& c) -> double& { return base(c).travel_max; });
      break;
    }
    case ElementKind::ExitPoint: {
      const auto [b, e] = exit_point_index(cell, ref.id);
      if (b < 0) break;
      const auto ub = static_cast<std::size_t>(b);
      const auto ue = static_cast<std::size_t>(e);
      vec3(f, "offset", "Offset (bridge, rail, up)", "m",
           QString("/bases/%1/exit_points/%2/offset").arg(b).arg(e),
           [ub, ue](Cell& c) -> model::Vec3& { return c.bases[ub].exit_points[ue].offset; });
      break;
    }
    case ElementKind::Parameter: {
      const int i = index_of(cell.parameters, ref.id);
      if (i < 0) break;
      const auto u = static_cast<std::size_t>(i);
      const QString p = QString("/parameters/%1").arg(i);
      auto par = [u](Cell& c) -> model::Parameter& { return c.parameters[u]; };
      text(f, "name", "Name", p + "/name", [par](Cell& c) -> std::string& { return par(c).name; });
      number(f, "initial", "Value r", "m", p + "/initial",
             [par](Cell& c) -> double& { return par(c).initial; });
      number(f, "lower", "Lower limit", "m", p + "/lower",
             [par](Cell& c) -> double& { return par(c).lower; });
      number(f, "upper", "Upper limit", "m", p + "/upper",
             [par](Cell& c) -> double& { return par(c).upper; });
      text(f, "coupling_group", "Coupling group", p + "/coupling_group",
           [par](Cell& c) -> std::string& { return par(c).coupling_group; });
      break;
    }
    case ElementKind::Platform: {
      auto pl = [](Cell& c) -> model::Platform& { return c.platform; };
      text(f, "name", "Name", "/platform/name", [pl](Cell& c) -> std::string& { return pl(c).name; });
      number(
          f, "mass", "Mass", "kg", "/platform/mass", [pl](Cell& c) -> double& { return pl(c).mass; },
          kPositive);
      vec3(f, "center_of_mass", "Centre of mass", "m", "/platform/center_of_mass",
           [pl](Cell& c) -> model::Vec3& { return pl(c).center_of_mass; });
      static const char* const names[3] = {"xx", "yy", "zz"};
      for (int k = 0; k < 3; ++k) {
        number(
            f, QString("inertia.%1").arg(names[k]), QString("Inertia I%1").arg(names[k]),
            QStringLiteral("kg m²"), QString("/platform/inertia/%1/%1").arg(k),
            [k](Cell& c) -> double& { return c.platform.inertia(k, k); }, kPositive);
      }
      if (std::holds_alternative<model::BoxShape>(cell.platform.shape)) {
        auto box = [](Cell& c) -> model::BoxShape& { return std::get<model::BoxShape>(c.platform.shape); };
        vec3(f, "shape.center", "Shape centre", "m", "/platform/shape/center",
             [box](Cell& c) -> model::Vec3& { return box(c).center; });
        vec3(
            f, "shape.size", "Shape size", "m", "/platform/shape/size",
            [box](Cell& c) -> model::Vec3& { return box(c).size; }, kPositive);
      }
      break;
    }
    case ElementKind::Anchor: {
      const int i = index_of(cell.platform.anchors, ref.id);
      if (i < 0) break;
      const auto u = static_cast<std::size_t>(i);
      vec3(f, "position", "Position (platform frame)", "m", QString("/platform/anchors/%1/position").arg(i),
           [u](Cell& c) -> model::Vec3& { return c.platform.anchors[u].position; });
      break;
    }
    case ElementKind::CableType: {
      const int i = index_of(cell.cable_types, ref.id);
      if (i < 0) break;
      const auto u = static_cast<std::size_t>(i);
      const QString p = QString("/cable_types/%1").arg(i);
      auto t = [u](Cell& c) -> model::CableType& { return c.cable_types[u]; };
      text(f, "name", "Name", p + "/name", [t](Cell& c) -> std::string& { return t(c).name; });
      number(
          f, "young_modulus", "Young's modulus E", "Pa", p + "/young_modulus",
          [t](Cell& c) -> double& { return t(c).young_modulus; }, kPositive);
      number(
          f, "area", "Section A0", QStringLiteral("m²"), p + "/area",
          [t](Cell& c) -> double& { return t(c).area; }, kPositive);
      number(
          f, "weight_per_length", "Weight per length w", "N/m", p + "/weight_per_length",
          [t](Cell& c) -> double& { return t(c).weight_per_length; }, kNonNegative);
      number(
          f, "diameter", "Diameter", "m", p + "/diameter", [t](Cell& c) -> double& { return t(c).diameter; },
          kPositive);
      number(
          f, "tension_min", "Minimum tension", "N", p + "/tension_min",
          [t](Cell& c) -> double& { return t(c).tension_min; }, kNonNegative);
      number(
          f, "tension_max", "Maximum tension", "N", p + "/tension_max",
          [t](Cell& c) -> double& { return t(c).tension_max; }, kPositive);
      break;
    }
    case ElementKind::Cable: {
      const int i = index_of(cell.cables, ref.id);
      if (i < 0) break;
      const auto u = static_cast<std::size_t>(i);
      const QString p = QString("/cables/%1").arg(i);
      QStringList exits;
      for (const auto& b : cell.bases) exits << ids_of(b.exit_points);
      choice(f, "exit_point", "Exit point", p + "/exit_point", exits,
             [u](Cell& c) -> std::string& { return c.cables[u].exit_point; });
      choice(f, "anchor", "Anchor", p + "/anchor", ids_of(cell.platform.anchors),
             [u](Cell& c) -> std::string& { return c.cables[u].anchor; });
      choice(f, "type", "Cable type", p + "/type", ids_of(cell.cable_types),
             [u](Cell& c) -> std::string& { return c.cables[u].type; });
      break;
    }
    case ElementKind::Performance: {
      auto perf = [](Cell& c) -> model::PerformanceSet& { return c.performance; };
      range_fields(f, "x", "x", "m", false, [perf](Cell& c) -> model::Range& { return perf(c).x; });
      range_fields(f, "y", "y", "m", false, [perf](Cell& c) -> model::Range& { return perf(c).y; });
      range_fields(f, "z", "z", "m", false, [perf](Cell& c) -> model::Range& { return perf(c).z; });
      range_fields(f, "theta_x", QStringLiteral("θx"), {}, true,
                   [perf](Cell& c) -> model::Range& { return perf(c).theta_x; });
      range_fields(f, "theta_y", QStringLiteral("θy"), {}, true,
                   [perf](Cell& c) -> model::Range& { return perf(c).theta_y; });
      range_fields(f, "theta_z", QStringLiteral("θz"), {}, true,
                   [perf](Cell& c) -> model::Range& { return perf(c).theta_z; });
      const QString acc = QStringLiteral("m/s²");
      const QString alpha = QStringLiteral("rad/s²");
      range_fields(f, "acc_x", "Acceleration x", acc, false,
                   [perf](Cell& c) -> model::Range& { return perf(c).acc_x; });
      range_fields(f, "acc_y", "Acceleration y", acc, false,
                   [perf](Cell& c) -> model::Range& { return perf(c).acc_y; });
      range_fields(f, "acc_z", "Acceleration z", acc, false,
                   [perf](Cell& c) -> model::Range& { return perf(c).acc_z; });
      range_fields(f, "alpha_x", QStringLiteral("Angular acc. x"), alpha, false,
                   [perf](Cell& c) -> model::Range& { return perf(c).alpha_x; });
      range_fields(f, "alpha_y", QStringLiteral("Angular acc. y"), alpha, false,
                   [perf](Cell& c) -> model::Range& { return perf(c).alpha_y; });
      range_fields(f, "alpha_z", QStringLiteral("Angular acc. z"), alpha, false,
                   [perf](Cell& c) -> model::Range& { return perf(c).alpha_z; });
      vec3(f, "angular_velocity", "Angular velocity", "rad/s", "/performance/angular_velocity",
           [perf](Cell& c) -> model::Vec3& { return perf(c).angular_velocity; });
      static const char* const wrench[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
      for (int k = 0; k < 6; ++k) {
        number(f, QString("external_wrench.%1").arg(k), QString("External %1").arg(wrench[k]),
               k < 3 ? "N" : "N m", QString("/performance/external_wrench/%1").arg(k),
               [k](Cell& c) -> double& { return c.performance.external_wrench[k]; });
      }
      break;
    }
    case ElementKind::Trajectory: {
      const int i = index_of(cell.trajectories, ref.id);
      if (i < 0) break;
      const auto u = static_cast<std::size_t>(i);
      const QString p = QString("/trajectories/%1").arg(i);
      auto t = [u](Cell& c) -> model::Trajectory& { return c.trajectories[u]; };
      text(f, "name", "Name", p + "/name", [t](Cell& c) -> std::string& { return t(c).name; });
      number(
          f, "time_to_max_velocity", "Time to max velocity", "s", p + "/time_to_max_velocity",
          [t](Cell& c) -> double& { return t(c).time_to_max_velocity; }, kPositive);
      number(
          f, "smoothing_time", "Smoothing time", "s", p + "/smoothing_time",
          [t](Cell& c) -> double& { return t(c).smoothing_time; }, kNonNegative);
      number(
          f, "sample_time", "Sample time", "s", p + "/sample_time",
          [t](Cell& c) -> double& { return t(c).sample_time; }, kPositive);
      boolean(f, "blend", "Blend via points", p + "/blend", [t](Cell& c) -> bool& { return t(c).blend; });
      break;
    }
    case ElementKind::Analysis: {
      auto a = [](Cell& c) -> model::AnalysisSettings& { return c.analysis; };
      enum_choice<model::CableModel>(f, "cable_model", "Cable model", "/analysis/cable_model",
                                     {"straight", "hefty", "catenary"},
                                     [a](Cell& c) -> model::CableModel& { return a(c).cable_model; });
      number(
          f, "bound_step", "Bound step dr", "m", "/analysis/bound_step",
          [a](Cell& c) -> double& { return a(c).bound_step; }, kPositive);
      number(
          f, "bound_tolerance", "Bound tolerance", "m", "/analysis/bound_tolerance",
          [a](Cell& c) -> double& { return a(c).bound_tolerance; }, kPositive);
      number(
          f, "online_step", QStringLiteral("Online step Δr"), "m", "/analysis/online_step",
          [a](Cell& c) -> double& { return a(c).online_step; }, kPositive);
      integer(
          f, "online_iterations", "Online iterations", "/analysis/online_iterations",
          [a](Cell& c) -> int& { return a(c).online_iterations; }, Limits{1.0, 1000.0, false});
      integer(
          f, "offline_max_evaluations", "Offline max evaluations", "/analysis/offline_max_evaluations",
          [a](Cell& c) -> int& { return a(c).offline_max_evaluations; }, Limits{1.0, 1e8, false});
      number(
          f, "cable_clearance", "Cable clearance", "m", "/analysis/cable_clearance",
          [a](Cell& c) -> double& { return a(c).cable_clearance; }, kNonNegative);
      number(
          f, "obstacle_clearance", "Obstacle clearance", "m", "/analysis/obstacle_clearance",
          [a](Cell& c) -> double& { return a(c).obstacle_clearance; }, kNonNegative);
      integer(
          f, "certification_samples", "Certification samples", "/analysis/certification_samples",
          [a](Cell& c) -> int& { return a(c).certification_samples; }, Limits{0.0, 1e7, false});
      enum_choice<model::EnergyMode>(f, "energy_mode", "Energy mode", "/analysis/energy_mode",
                                     {"absolute", "motoring", "regenerative"},
                                     [a](Cell& c) -> model::EnergyMode& { return a(c).energy_mode; });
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
      if (!(v <= info.max))
        return fail(QString("%1: %2 must be <= %3").arg(where, shown(info, v), shown(info, info.max)));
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
