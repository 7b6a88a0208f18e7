// SPDX-License-Identifier: GPL-3.0-or-later
// The editable properties of each kind of cell element: label, unit, limits and pointer from
// the model's field table (model/field_table.hpp), and the field of model::Cell behind them. The
// property editor, the undo commands and the tests all go through these functions, so a value is
// range-checked the same way wherever it comes from.
#pragma once

#include "cablecell/model/cell.hpp"
#include "widgets/document/element.hpp"

#include <QString>
#include <QStringList>
#include <QVariant>

#include <limits>
#include <optional>
#include <vector>

namespace cablecell::widgets {

enum class PropertyType { Number, Integer, Text, Choice, Bool };

struct PropertyInfo {
  QString key;    // "mass", "center_of_mass.x", "x.samples"
  QString label;  // "Mass"
  PropertyType type = PropertyType::Number;
  QString unit;                                           // as shown: "kg", "m", "°"
  bool degrees = false;                                   // stored in radians, shown and typed in degrees
  double min = -std::numeric_limits<double>::infinity();  // SI
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;  // value must be > min rather than >= min
  bool max_exclusive = false;  // value must be < max rather than <= max
  QStringList choices;         // for Choice: the values offered
  QString pointer;             // JSON pointer of the field in the cell file
};

// Properties of an element, in display order; empty when the element does not exist.
std::vector<PropertyInfo> element_properties(const model::Cell& cell, const ElementRef& ref);
std::optional<PropertyInfo> property_info(const model::Cell& cell, const ElementRef& ref, const QString& key);
bool element_exists(const model::Cell& cell, const ElementRef& ref);

// Values in SI units (radians for angles): double, int, QString or bool.
std::optional<QVariant> property_value(const model::Cell& cell, const ElementRef& ref, const QString& key);
// Checks type and limits, then writes; on refusal nothing changes and `error` names the field,
// the value and the rule.
bool set_property_value(model::Cell& cell, const ElementRef& ref, const QString& key, const QVariant& value,
                        QString* error);

// The element's name as shown in the tree ("Mobile base 1 (base-1)").
QString element_label(const model::Cell& cell, const ElementRef& ref);

}  // namespace cablecell::widgets
