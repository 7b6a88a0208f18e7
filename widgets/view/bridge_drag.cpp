// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/view/bridge_drag.hpp"

#include "widgets/document/cell_document.hpp"
#include "widgets/view/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cablecell::widgets {

namespace {

// The base index carrying a pressed base or exit point, if any.
std::optional<std::size_t> pressed_base(const model::Cell& cell, const ElementRef& pressed) {
  for (std::size_t b = 0; b < cell.bases.size(); ++b) {
    const auto& base = cell.bases[b];
    if (pressed.kind == ElementKind::Base && base.id == pressed.id) return b;
    if (pressed.kind == ElementKind::ExitPoint) {
      for (const auto& e : base.exit_points) {
        if (e.id == pressed.id) return b;
      }
    }
  }
  return std::nullopt;
}

std::optional<std::size_t> crane_index(const model::Cell& cell, const std::string& id) {
  for (std::size_t k = 0; k < cell.cranes.size(); ++k) {
    if (cell.cranes[k].id == id) return k;
  }
  return std::nullopt;
}

}  // namespace

std::optional<BridgeDragTarget> bridge_drag_target(const model::Cell& cell, const ElementRef& pressed,
                                                   const compute::ParameterVector& r) {
  BridgeDragTarget target;
  model::Drive::Target kind = model::Drive::Target::Base;
  if (const auto base = pressed_base(cell, pressed)) {
    const auto crane = crane_index(cell, cell.bases[*base].crane);
    if (!crane) return std::nullopt;
    target.element = {ElementKind::Base, cell.bases[*base].id};
    target.axis = cell.cranes[*crane].bridge_direction.normalized();
    target.reference = base_reference_point(cell, *base, r);
  } else if (pressed.kind == ElementKind::Crane) {
    const auto crane = crane_index(cell, pressed.id);
    if (!crane) return std::nullopt;
    kind = model::Drive::Target::Crane;
    target.element = pressed;
    target.axis = cell.cranes[*crane].rail_direction.normalized();
    target.reference = bridge_start(cell, *crane, r);
  } else {
    return std::nullopt;
  }

  for (std::size_t k = 0; k < cell.parameters.size(); ++k) {
    const auto& parameter = cell.parameters[k];
    const auto drive =
        std::find_if(parameter.drives.begin(), parameter.drives.end(),
                     [&](const model::Drive& d) { return d.target == kind && d.id == target.element.id; });
    if (drive == parameter.drives.end()) continue;
    target.parameter = k;
    target.direction = drive->direction;
    target.lower = parameter.lower;
    target.upper = parameter.upper;
    // A parameter may drive several elements (coupled bases): every one must stay within its
    // end stops, so r_k is limited to the intersection.
    for (const auto& d : parameter.drives) {
      double stop_min = 0, stop_max = 0;
      if (d.target == model::Drive::Target::Base) {
        const model::MobileBase* base = cell.find_base(d.id);
        if (!base) continue;
        stop_min = base->travel_min;
        stop_max = base->travel_max;
      } else {
        const model::Crane* crane = cell.find_crane(d.id);
        if (!crane) continue;
        stop_min = crane->rail_min;
        stop_max = crane->rail_max;
      }
      if (d.direction == 0) continue;
      const double a = (stop_min - d.origin) / d.direction, b = (stop_max - d.origin) / d.direction;
      target.lower = std::max(target.lower, std::min(a, b));
      target.upper = std::min(target.upper, std::max(a, b));
    }
    if (!(target.lower <= target.upper)) {
      // Inconsistent stops are model::validate's to report; the parameter's own limits still hold.
      target.lower = parameter.lower;
      target.upper = parameter.upper;
    }
    return target;
  }
  return std::nullopt;
}

double parameter_change(const QPointF& displacement, const QPointF& screen_per_metre, double direction) {
  const double length_squared = QPointF::dotProduct(screen_per_metre, screen_per_metre);
  if (!(length_squared > 0)) return 0.0;
  const double travel = QPointF::dotProduct(displacement, screen_per_metre) / length_squared;
  return direction == 0 ? 0.0 : travel / direction;
}

std::optional<BridgeDrag> BridgeDrag::start(CellDocument& document, const BridgeDragTarget& target,
                                            const QPointF& press, const QPointF& screen_per_metre) {
  const double pixels_per_metre = std::hypot(screen_per_metre.x(), screen_per_metre.y());
  if (!(pixels_per_metre >= kMinimumPixelsPerMetre) || !std::isfinite(pixels_per_metre)) return std::nullopt;
  if (target.parameter >= document.cell().parameters.size()) return std::nullopt;
  const double start_value = document.cell().parameters[target.parameter].initial;
  return BridgeDrag(document, target, press, screen_per_metre, start_value, document.beginDrag());
}

BridgeDrag::BridgeDrag(CellDocument& document, const BridgeDragTarget& target, const QPointF& press,
                       const QPointF& screen_per_metre, double start_value, int drag_id)
    : document_(&document),
      target_(target),
      press_(press),
      screen_per_metre_(screen_per_metre),
      start_value_(start_value),
      value_(start_value),
      drag_id_(drag_id) {}

std::optional<double> closest_coordinate_on_line(const model::Vec3& point, const model::Vec3& axis,
                                                 const ViewRay& ray) {
  // The two lines' closest points (axis unit): t = (b e - c d) / (c - b²) with b = a·u,
  // c = u·u, d = a·w, e = u·w, w = point - origin.
  const model::Vec3 w = point - ray.origin;
  const double b = axis.dot(ray.direction), c = ray.direction.dot(ray.direction);
  const double d = axis.dot(w), e = ray.direction.dot(w);
  const double denominator = c - b * b;
  // Parallel within ~0.1°: the coordinate would jump to infinity.
  if (!(denominator > 1e-6 * c) || !std::isfinite(denominator)) return std::nullopt;
  const double t = (b * e - c * d) / denominator;
  return std::isfinite(t) ? std::optional<double>(t) : std::nullopt;
}

double BridgeDrag::moveTo(const ViewRay& ray, QString* error) {
  if (!grab_) return value_;
  const auto travel = closest_coordinate_on_line(*grab_, target_.axis, ray);
  if (!travel) return value_;
  return setValue(start_value_ + (target_.direction == 0 ? 0.0 : *travel / target_.direction), error);
}

double BridgeDrag::moveTo(const QPointF& position, QString* error) {
  return setValue(start_value_ + parameter_change(position - press_, screen_per_metre_, target_.direction),
                  error);
}

double BridgeDrag::setValue(double requested, QString* error) {
  const double wanted = std::clamp(requested, target_.lower, target_.upper);
  if (wanted == value_) return value_;
  const auto& parameter = document_->cell().parameters[target_.parameter];
  if (document_->setProperty({ElementKind::Parameter, parameter.id}, QStringLiteral("initial"), wanted, error,
                             drag_id_)) {
    value_ = wanted;
  }
  return value_;
}

}  // namespace cablecell::widgets
