// SPDX-License-Identifier: GPL-3.0-or-later
// Which part of the cell a tree item, a 3D object or a property editor refers to.
#pragma once

#include <QMetaType>
#include <QString>

#include <string>

namespace cablecell::widgets {

enum class ElementKind {
  None,
  Cell,
  Building,
  Obstacle,
  Crane,
  Base,
  ExitPoint,
  Parameter,
  Platform,
  Anchor,
  CableType,
  Cable,
  Performance,
  Trajectory,
  Analysis,
};

struct ElementRef {
  ElementKind kind = ElementKind::None;
  std::string id;  // the element's id in the cell; empty for singletons (building, platform, ...)
  bool operator==(const ElementRef&) const = default;
  [[nodiscard]] bool valid() const { return kind != ElementKind::None; }
};

// "cable cable-3", "platform": for log lines and tests.
QString describe(const ElementRef& ref);
const char* kind_name(ElementKind kind);

}  // namespace cablecell::widgets

Q_DECLARE_METATYPE(cablecell::widgets::ElementRef)
