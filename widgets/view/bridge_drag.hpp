// SPDX-License-Identifier: GPL-3.0-or-later
// Direct manipulation of the reconfiguration: a base dragged along its bridge, or a crane along
// its rails, in the 3D view. The drag edits the parameter r_k that drives the element (its
// `initial`, the r shown) through the document, all moves of one drag under one drag id so the
// whole drag is one undo step. Nothing here needs OpenGL: the view supplies the screen image of
// the axis, so the mapping and the undo behaviour are testable offscreen.
#pragma once

#include "cablecell/compute/types.hpp"
#include "cablecell/model/cell.hpp"
#include "widgets/document/element.hpp"

#include <QPointF>
#include <QString>

#include <cstddef>
#include <optional>

namespace cablecell::widgets {

class CellDocument;

// What a press on an element moves: the parameter driving it and the world axis it travels on.
struct BridgeDragTarget {
  ElementRef element;         // the base or crane moved (an exit point resolves to its base)
  std::size_t parameter = 0;  // index in model::Cell::parameters
  model::Vec3 axis;           // unit world direction of the coordinate (bridge for a base, rail for a crane)
  model::Vec3 reference;      // world point of the element at the current r (base reference point,
                              // bridge start for a crane)
  double direction = 1.0;     // d coordinate / d r_k, the drive's ±1
  double lower = 0.0;         // r_k range: the parameter's limits within every drive's end stops
  double upper = 0.0;
};

// The drag target for a pressed element, or nothing when no parameter drives it (a fixed base or
// crane, or any other element): the press then rotates the camera as usual.
std::optional<BridgeDragTarget> bridge_drag_target(const model::Cell& cell, const ElementRef& pressed,
                                                   const compute::ParameterVector& r);

// Change of r_k for a mouse displacement (widget pixels), projected on the screen image of one
// metre along the axis (`screen_per_metre`, widget pixels): the travel along the axis that moves
// the element's image by the displacement's component along the axis image.
double parameter_change(const QPointF& displacement, const QPointF& screen_per_metre, double direction);

// The line of sight under the mouse: from the camera through the widget position, in world.
struct ViewRay {
  model::Vec3 origin;
  model::Vec3 direction;  // not necessarily unit
};

// Where `ray` passes closest to the line through `point` along `axis` (unit): the coordinate
// along that line, in metres from `point`. Nothing when the ray runs parallel to the line.
std::optional<double> closest_coordinate_on_line(const model::Vec3& point, const model::Vec3& axis,
                                                 const ViewRay& ray);

class BridgeDrag {
 public:
  // Below this many pixels per metre the axis is seen end on and a drag would jump: refused.
  static constexpr double kMinimumPixelsPerMetre = 2.0;

  // Starts a drag (a fresh drag id) at `press`, or nothing when the axis is seen end on.
  static std::optional<BridgeDrag> start(CellDocument& document, const BridgeDragTarget& target,
                                         const QPointF& press, const QPointF& screen_per_metre);

  // Sets r_k for the mouse at `position`, clamped to the target's range. Returns the r_k in force
  // (the previous one when the document refused the value; `error` then says why).
  double moveTo(const QPointF& position, QString* error = nullptr);

  // Exact in perspective: the grabbed world point (what the press hit) travels along the axis
  // to where the mouse ray passes closest to its line, so it stays under the cursor wherever
  // the linearisation at the press would drift. Once set, moveTo(ray) is used by the view.
  void setGrabPoint(const model::Vec3& grab) { grab_ = grab; }
  [[nodiscard]] const std::optional<model::Vec3>& grabPoint() const { return grab_; }
  // As moveTo(position), for the mouse ray; without a grab point, or for a ray parallel to the
  // axis, nothing changes.
  double moveTo(const ViewRay& ray, QString* error = nullptr);

  [[nodiscard]] const BridgeDragTarget& target() const { return target_; }
  [[nodiscard]] double startValue() const { return start_value_; }
  [[nodiscard]] double value() const { return value_; }
  [[nodiscard]] int dragId() const { return drag_id_; }
  // Whether any move changed r_k (a press and release without motion is a click).
  [[nodiscard]] bool moved() const { return value_ != start_value_; }

 private:
  BridgeDrag(CellDocument& document, const BridgeDragTarget& target, const QPointF& press,
             const QPointF& screen_per_metre, double start_value, int drag_id);
  double setValue(double wanted, QString* error);

  CellDocument* document_;  // outlives the drag (the view holds both)
  BridgeDragTarget target_;
  QPointF press_;
  QPointF screen_per_metre_;
  double start_value_;
  double value_;
  int drag_id_;
  std::optional<model::Vec3> grab_;
};

}  // namespace cablecell::widgets
