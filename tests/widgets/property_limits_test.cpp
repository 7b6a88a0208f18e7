// SPDX-License-Identifier: GPL-3.0-or-later
// The property editor offers every field of the model's field table with the table's label,
// unit, pointer and limits, shows those limits, and takes exactly the values they admit.
#include "qt_test_app.hpp"

#include "cablecell/model/field_table.hpp"
#include "cablecell/model/units.hpp"
#include "obstacle_cell.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/document/properties.hpp"
#include "widgets/properties/property_editor.hpp"

#include <QComboBox>

#include <cmath>
#include <map>

namespace cablecell::widgets {
namespace {

using model::FieldGroup;
using model::FieldSpec;
using model::FieldType;

QString utf8(const std::string& s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }

// The element of paper_cell_with_obstacles() a group's fields belong to, and its index.
std::pair<ElementRef, std::size_t> element_of(const model::Cell& c, FieldGroup group) {
  switch (group) {
    case FieldGroup::Cell:
      return {{ElementKind::Cell, {}}, 0};
    case FieldGroup::Building:
      return {{ElementKind::Building, {}}, 0};
    case FieldGroup::BoxObstacle:
      return {{ElementKind::Obstacle, c.building.obstacles[0].id}, 0};
    case FieldGroup::CylinderObstacle:
      return {{ElementKind::Obstacle, c.building.obstacles[1].id}, 1};
    case FieldGroup::MeshObstacle:
      return {{ElementKind::Obstacle, c.building.obstacles[2].id}, 2};
    case FieldGroup::Crane:
      return {{ElementKind::Crane, c.cranes[0].id}, 0};
    case FieldGroup::Base:
    case FieldGroup::ExitPoint:
      if (group == FieldGroup::Base) return {{ElementKind::Base, c.bases[0].id}, 0};
      return {{ElementKind::ExitPoint, c.bases[0].exit_points[0].id}, 0};
    case FieldGroup::Parameter:
      return {{ElementKind::Parameter, c.parameters[0].id}, 0};
    case FieldGroup::Platform:
    case FieldGroup::PlatformBox:
      return {{ElementKind::Platform, {}}, 0};
    case FieldGroup::Anchor:
      return {{ElementKind::Anchor, c.platform.anchors[0].id}, 0};
    case FieldGroup::CableType:
      return {{ElementKind::CableType, c.cable_types[0].id}, 0};
    case FieldGroup::Cable:
      return {{ElementKind::Cable, c.cables[0].id}, 0};
    case FieldGroup::Performance:
      return {{ElementKind::Performance, {}}, 0};
    case FieldGroup::Trajectory:
      return {{ElementKind::Trajectory, c.trajectories[0].id}, 0};
    case FieldGroup::Analysis:
      return {{ElementKind::Analysis, {}}, 0};
  }
  return {{}, 0};
}

PropertyType expected_type(FieldType type) {
  switch (type) {
    case FieldType::Real:
      return PropertyType::Number;
    case FieldType::Integer:
      return PropertyType::Integer;
    case FieldType::Text:
      return PropertyType::Text;
    case FieldType::Choice:
      return PropertyType::Choice;
    case FieldType::Bool:
      return PropertyType::Bool;
  }
  return PropertyType::Text;
}

double step(const FieldSpec& field, double limit) {
  if (field.type == FieldType::Integer) return 1.0;
  return limit == 0 ? 1e-6 : std::abs(limit) * 1e-6;
}

// A limit as typed in the editor (degrees for angles).
QString typed(const FieldSpec& field, double si) {
  return QString::number(field.degrees ? model::degrees_from_radians(si) : si, 'g', 10);
}

TEST(PropertyLimits, EveryTableFieldIsEditedWithTheTablesLimits) {
  const model::Cell cell = testing::paper_cell_with_obstacles();
  int checked = 0;
  for (const FieldSpec& field : model::field_table()) {
    const auto [ref, index] = element_of(cell, field.group);
    SCOPED_TRACE(field.pointer + " (" + field.key + ")");
    const auto info = property_info(cell, ref, QString::fromStdString(field.key));
    ASSERT_TRUE(info.has_value());
    ++checked;
    EXPECT_EQ(info->label, utf8(field.label));
    EXPECT_EQ(info->unit, utf8(field.unit));
    EXPECT_EQ(info->type, expected_type(field.type));
    EXPECT_EQ(info->degrees, field.degrees);
    EXPECT_EQ(info->pointer.toStdString(), model::field_pointer(field, index));
    if (field.type == FieldType::Real || field.type == FieldType::Integer) {
      EXPECT_EQ(info->min, field.limits.min);
      EXPECT_EQ(info->max, field.limits.max);
      EXPECT_EQ(info->min_exclusive, field.limits.min_exclusive);
      EXPECT_EQ(info->max_exclusive, field.limits.max_exclusive);
    }
    if (!field.choices.empty()) {
      QStringList names;
      for (const auto& c : field.choices) names << utf8(c);
      EXPECT_EQ(info->choices, names);
    }
  }
  EXPECT_EQ(checked, static_cast<int>(model::field_table().size()));
}

TEST(PropertyLimits, EveryEditorFieldIsInTheTable) {
  const model::Cell cell = testing::paper_cell_with_obstacles();
  for (const auto group :
       {FieldGroup::Cell, FieldGroup::Building, FieldGroup::BoxObstacle, FieldGroup::CylinderObstacle,
        FieldGroup::MeshObstacle, FieldGroup::Crane, FieldGroup::Base, FieldGroup::ExitPoint,
        FieldGroup::Parameter, FieldGroup::Platform, FieldGroup::Anchor, FieldGroup::CableType,
        FieldGroup::Cable, FieldGroup::Performance, FieldGroup::Trajectory, FieldGroup::Analysis}) {
    const auto [ref, index] = element_of(cell, group);
    for (const PropertyInfo& info : element_properties(cell, ref)) {
      const std::string key = info.key.toStdString();
      const bool found = model::find_field(group, key) != nullptr ||
                         (group == FieldGroup::Platform && model::find_field(FieldGroup::PlatformBox, key));
      EXPECT_TRUE(found) << describe(ref).toStdString() << ": " << key;
    }
  }
}

TEST(PropertyLimits, TheEditorTakesExactlyTheValuesTheTableAdmits) {
  const model::Cell cell = testing::paper_cell_with_obstacles();
  for (const FieldSpec& field : model::field_table()) {
    if (field.type != FieldType::Real && field.type != FieldType::Integer) continue;
    const auto [ref, index] = element_of(cell, field.group);
    const QString key = QString::fromStdString(field.key);
    SCOPED_TRACE(field.pointer + " (" + field.key + ")");
    const model::FieldLimits& l = field.limits;
    const double low = std::isinf(l.min) ? -1e300 : l.min_exclusive ? l.min + step(field, l.min) : l.min;
    const double high = std::isinf(l.max) ? 1e300 : l.max_exclusive ? l.max - step(field, l.max) : l.max;
    for (const double v : {low, high}) {
      model::Cell edited = cell;
      QString error;
      EXPECT_TRUE(set_property_value(edited, ref, key, v, &error)) << v << ": " << error.toStdString();
      EXPECT_EQ(property_value(edited, ref, key)->toDouble(), v);
    }
    for (const bool at_min : {true, false}) {
      const double limit = at_min ? l.min : l.max;
      if (!std::isfinite(limit)) continue;
      const bool exclusive = at_min ? l.min_exclusive : l.max_exclusive;
      const double beyond = exclusive ? limit
                            : at_min  ? limit - step(field, limit)
                                      : limit + step(field, limit);
      model::Cell edited = cell;
      QString error;
      EXPECT_FALSE(set_property_value(edited, ref, key, beyond, &error)) << beyond;
      EXPECT_TRUE(error.contains(QString::fromStdString(model::field_pointer(field, index))))
          << error.toStdString();
      EXPECT_TRUE(error.contains(typed(field, limit))) << error.toStdString();
      EXPECT_EQ(edited, cell);
    }
  }
}

TEST(PropertyLimits, EachFieldsTooltipShowsTheTablesLimits) {
  CellDocument doc;
  doc.reset(testing::paper_cell_with_obstacles(), {});
  PropertyEditor editor;
  editor.setDocument(&doc);
  editor.show();
  int with_limits = 0;
  for (const FieldSpec& field : model::field_table()) {
    const auto [ref, index] = element_of(doc.cell(), field.group);
    SCOPED_TRACE(field.pointer + " (" + field.key + ")");
    editor.setElement(ref);
    QWidget* widget = editor.editorFor(QString::fromStdString(field.key));
    ASSERT_NE(widget, nullptr);
    const QString tip = widget->toolTip();
    EXPECT_TRUE(tip.startsWith(QString::fromStdString(model::field_pointer(field, index))))
        << tip.toStdString();
    const model::FieldLimits& l = field.limits;
    if (field.type != FieldType::Real && field.type != FieldType::Integer) continue;
    QStringList parts;
    if (std::isfinite(l.min)) parts << QString(l.min_exclusive ? "> " : ">= ") + typed(field, l.min);
    if (std::isfinite(l.max)) parts << QString(l.max_exclusive ? "< " : "<= ") + typed(field, l.max);
    if (parts.isEmpty()) {
      EXPECT_FALSE(tip.contains("must be")) << tip.toStdString();
    } else {
      ++with_limits;
      EXPECT_TRUE(tip.endsWith("must be " + parts.join(", "))) << tip.toStdString();
    }
  }
  EXPECT_GT(with_limits, 80);
}

TEST(PropertyLimits, AValidSampleCountAboveAThousandCanBeTyped) {
  CellDocument doc;
  model::Cell cell = testing::paper_cell();
  // One range sampled 2000 times and the rest once: far below the case limit.
  for (model::Range* r :
       {&cell.performance.y, &cell.performance.z, &cell.performance.theta_x, &cell.performance.theta_y,
        &cell.performance.theta_z, &cell.performance.acc_x, &cell.performance.acc_y, &cell.performance.acc_z,
        &cell.performance.alpha_x, &cell.performance.alpha_y, &cell.performance.alpha_z}) {
    r->max = r->min;
    r->samples = 1;
  }
  doc.reset(cell, {});
  PropertyEditor editor;
  editor.setDocument(&doc);
  editor.setElement({ElementKind::Performance, {}});
  QString error;
  EXPECT_TRUE(editor.commit("x.samples", "2000", &error)) << error.toStdString();
  EXPECT_EQ(doc.cell().performance.x.samples, 2000);
}

}  // namespace
}  // namespace cablecell::widgets
