// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/view/shape_handle.hpp"

#include "cablecell/compute/rotation.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/view/scene.hpp"

#include <vtkBoxRepresentation.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTransform.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace cablecell::widgets {

namespace {

using model::Mat3;
using model::Vec3;

// A translation drag leaves the edges as they were, to rounding.
constexpr double kSameSize = 1e-9;

bool is_identity(const Mat3& axes) { return (axes - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-12; }

void grow(std::array<Vec3, 2>& bounds, const Vec3& p) {
  bounds[0] = bounds[0].cwiseMin(p);
  bounds[1] = bounds[1].cwiseMax(p);
}

// World bounds of an obstacle as the model places it (meshes are not read here: skipped).
std::optional<std::array<Vec3, 2>> obstacle_bounds(const model::Obstacle& obstacle) {
  HandleBox box;
  if (const auto* b = std::get_if<model::BoxShape>(&obstacle.shape)) {
    box = {b->center, b->size, compute::rotation_matrix(b->rotation)};
  } else if (const auto* c = std::get_if<model::CylinderShape>(&obstacle.shape)) {
    box = {c->center, Vec3(2 * c->radius, 2 * c->radius, c->height), compute::rotation_matrix(c->rotation)};
  } else {
    return std::nullopt;
  }
  const Vec3 e = box.halfExtent();
  return std::array<Vec3, 2>{box.center - e, box.center + e};
}

// One axis of an axis-aligned box: faces [lo, hi] kept within [floor, ceiling] and at least
// `minimum` apart. A move (same edge) is shifted back whole; a face drag holds the face that
// moved least, so the opposite face never jumps.
bool clamp_faces(double& lo, double& hi, double start_lo, double start_hi, double floor, double ceiling,
                 double minimum) {
  const double lo0 = lo, hi0 = hi;
  const bool move = std::abs((hi - lo) - (start_hi - start_lo)) < kSameSize;
  if (move && ceiling - floor >= hi - lo) {
    const double shift = std::clamp(lo, floor, ceiling - (hi - lo)) - lo;
    lo += shift;
    hi += shift;
  } else {
    lo = std::max(lo, floor);
    hi = std::min(hi, ceiling);
    if (hi - lo < minimum) {
      if (std::abs(hi - start_hi) >= std::abs(lo - start_lo)) {
        hi = std::min(lo + minimum, ceiling);
        lo = hi - minimum;
      } else {
        lo = std::max(hi - minimum, floor);
        hi = lo + minimum;
      }
    }
  }
  return lo != lo0 || hi != hi0;
}

void note(QString* clamp_note, bool held, const QString& why) {
  if (held && clamp_note && clamp_note->isEmpty()) *clamp_note = why;
}

// Moves `center` so that a box of half extent `e` lies inside `room`, on each axis where it fits.
void hold_centre_inside(Vec3& center, const Vec3& e, const std::array<Vec3, 2>& room, QString* clamp_note) {
  for (int i = 0; i < 3; ++i) {
    const double lo = room[0][i] + e[i], hi = room[1][i] - e[i];
    if (lo > hi) continue;
    const double c = std::clamp(center[i], lo, hi);
    note(clamp_note, c != center[i], QObject::tr("held inside the building"));
    center[i] = c;
  }
}

// Oriented obstacles: edges at least the minimum, scaled down until the world bounds fit the
// building, then the centre kept so that they lie inside.
HandleBox clamp_oriented(const HandleBox& wanted, const HandleBox& start, const std::array<Vec3, 2>& room,
                         QString* clamp_note) {
  if (is_identity(wanted.axes)) {
    HandleBox out = wanted;
    Vec3 lo = wanted.minCorner(), hi = wanted.maxCorner();
    const Vec3 start_lo = start.minCorner(), start_hi = start.maxCorner();
    bool held = false;
    for (int i = 0; i < 3; ++i)
      held |= clamp_faces(lo[i], hi[i], start_lo[i], start_hi[i], room[0][i], room[1][i], kMinimumHandleSize);
    note(clamp_note, held,
         QObject::tr("held inside the building, edges at least %1 m").arg(kMinimumHandleSize));
    out.center = 0.5 * (lo + hi);
    out.size = hi - lo;
    return out;
  }
  HandleBox out = wanted;
  const Vec3 floor_size = Vec3::Constant(kMinimumHandleSize);
  note(clamp_note, (out.size.array() < floor_size.array()).any(),
       QObject::tr("edges at least %1 m").arg(kMinimumHandleSize));
  out.size = out.size.cwiseMax(floor_size);
  const Vec3 half_room = 0.5 * (room[1] - room[0]);
  Vec3 e = out.halfExtent();
  double fit = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (e[i] > half_room[i]) fit = std::min(fit, half_room[i] / e[i]);
  }
  if (fit < 1.0) {
    note(clamp_note, true, QObject::tr("held inside the building"));
    out.size = (out.size * fit).cwiseMax(floor_size);
    e = out.halfExtent();
  }
  hold_centre_inside(out.center, e, room, clamp_note);
  return out;
}

std::array<Vec3, 2> building_room(const model::Cell& cell) {
  return {cell.building.min_corner, cell.building.max_corner()};
}

}  // namespace

std::optional<HandleTarget> handle_target(const model::Cell& cell, const ElementRef& element,
                                          const std::optional<std::array<Vec3, 2>>& mesh_bounds) {
  HandleTarget target;
  target.element = element;
  switch (element.kind) {
    case ElementKind::Building: {
      target.kind = HandleKind::Building;
      target.box = {cell.building.min_corner + 0.5 * cell.building.size, cell.building.size,
                    Mat3::Identity()};
      // Its contents do not move with it: the building is resized by its faces only.
      target.movable = false;
      return target;
    }
    case ElementKind::Performance: {
      const auto& p = cell.performance;
      target.kind = HandleKind::Workspace;
      const Vec3 lo(p.x.min, p.y.min, p.z.min), hi(p.x.max, p.y.max, p.z.max);
      target.box = {0.5 * (lo + hi), hi - lo, Mat3::Identity()};
      return target;
    }
    case ElementKind::Obstacle:
      break;
    default:
      return std::nullopt;
  }
  for (std::size_t k = 0; k < cell.building.obstacles.size(); ++k) {
    const auto& obstacle = cell.building.obstacles[k];
    if (obstacle.id != element.id) continue;
    target.obstacle = k;
    if (const auto* b = std::get_if<model::BoxShape>(&obstacle.shape)) {
      target.kind = HandleKind::BoxObstacle;
      target.box = {b->center, b->size, compute::rotation_matrix(b->rotation)};
    } else if (const auto* c = std::get_if<model::CylinderShape>(&obstacle.shape)) {
      target.kind = HandleKind::CylinderObstacle;
      target.box = {c->center, Vec3(2 * c->radius, 2 * c->radius, c->height),
                    compute::rotation_matrix(c->rotation)};
    } else {
      if (!mesh_bounds) return std::nullopt;
      target.kind = HandleKind::MeshObstacle;
      target.box = {0.5 * ((*mesh_bounds)[0] + (*mesh_bounds)[1]), (*mesh_bounds)[1] - (*mesh_bounds)[0],
                    Mat3::Identity()};
      target.resizable = false;
    }
    return target;
  }
  return std::nullopt;
}

HandleBox box_from_corners(const std::array<Vec3, 8>& corners, const Mat3& axes) {
  HandleBox box;
  box.axes = axes;
  box.center = Vec3::Zero();
  for (const Vec3& p : corners) box.center += p / 8.0;
  box.size = Vec3((corners[1] - corners[0]).dot(axes.col(0)), (corners[3] - corners[0]).dot(axes.col(1)),
                  (corners[4] - corners[0]).dot(axes.col(2)));
  return box;
}

std::array<Vec3, 2> building_contents(const model::Cell& cell) {
  const double inf = std::numeric_limits<double>::infinity();
  std::array<Vec3, 2> bounds{Vec3::Constant(inf), Vec3::Constant(-inf)};
  const auto& p = cell.performance;
  grow(bounds, Vec3(p.x.min, p.y.min, p.z.min));
  grow(bounds, Vec3(p.x.max, p.y.max, p.z.max));
  for (const auto& obstacle : cell.building.obstacles) {
    if (const auto b = obstacle_bounds(obstacle)) {
      grow(bounds, (*b)[0]);
      grow(bounds, (*b)[1]);
    }
  }
  for (const auto& crane : cell.cranes) {
    for (const double rail : {crane.rail_min, crane.rail_max}) {
      const Vec3 start = crane.bridge_origin + rail * crane.rail_direction;
      grow(bounds, start);
      grow(bounds, start + crane.bridge_length * crane.bridge_direction);
    }
  }
  for (const auto& base : cell.bases) {
    const model::Crane* crane = cell.find_crane(base.crane);
    if (!crane) continue;
    for (const double rail : {crane->rail_min, crane->rail_max}) {
      for (const double s : {base.travel_min, base.travel_max}) {
        const Vec3 reference =
            crane->bridge_origin + rail * crane->rail_direction + s * crane->bridge_direction;
        for (const auto& e : base.exit_points) {
          grow(bounds, reference + e.offset.x() * crane->bridge_direction +
                           e.offset.y() * crane->rail_direction + e.offset.z() * Vec3::UnitZ());
        }
      }
    }
  }
  return bounds;
}

model::Cell apply_handle_box(const model::Cell& cell, const HandleTarget& target, const HandleBox& wanted,
                             HandleBox* applied, QString* clamp_note) {
  model::Cell out = cell;
  HandleBox box = wanted;
  box.axes = target.box.axes;  // the handle never rotates
  if (!target.resizable) box.size = target.box.size;
  if (!target.movable) {
    // Faces only: a centre shift without a size change is not a face drag.
    if ((box.size - target.box.size).cwiseAbs().maxCoeff() < kSameSize) box.center = target.box.center;
  }
  const auto room = building_room(cell);

  switch (target.kind) {
    case HandleKind::Building: {
      const auto contents = building_contents(cell);
      Vec3 lo = box.minCorner(), hi = box.maxCorner();
      bool held = false;
      for (int i = 0; i < 3; ++i) {
        // Never inwards past the contents, nor past an old position that already left them out.
        const double lo_limit = std::isfinite(contents[0][i]) ? std::max(contents[0][i], room[0][i]) : hi[i];
        const double hi_limit = std::isfinite(contents[1][i]) ? std::min(contents[1][i], room[1][i]) : lo[i];
        if (lo[i] > lo_limit) {
          lo[i] = lo_limit;
          held = true;
        }
        if (hi[i] < hi_limit) {
          hi[i] = hi_limit;
          held = true;
        }
        if (hi[i] - lo[i] < kMinimumHandleSize) {
          hi[i] = lo[i] + kMinimumHandleSize;
          held = true;
        }
      }
      note(clamp_note, held,
           QObject::tr(
               "the building keeps containing the workspace box, the obstacles, the bridges and the exit "
               "points"));
      out.building.min_corner = lo;
      out.building.size = hi - lo;
      box.center = 0.5 * (lo + hi);
      box.size = hi - lo;
      break;
    }
    case HandleKind::Workspace: {
      auto& p = out.performance;
      model::Range* ranges[3] = {&p.x, &p.y, &p.z};
      Vec3 lo = box.minCorner(), hi = box.maxCorner();
      const Vec3 start_lo = target.box.minCorner(), start_hi = target.box.maxCorner();
      bool held = false;
      for (int i = 0; i < 3; ++i) {
        if (ranges[i]->samples <= 1) {
          // One sample: min == max (model::validate), so the axis only moves.
          const double c = std::clamp(0.5 * (lo[i] + hi[i]), room[0][i], room[1][i]);
          held |= c != 0.5 * (lo[i] + hi[i]);
          lo[i] = hi[i] = c;
        } else {
          held |=
              clamp_faces(lo[i], hi[i], start_lo[i], start_hi[i], room[0][i], room[1][i], kMinimumHandleSize);
        }
        ranges[i]->min = lo[i];
        ranges[i]->max = hi[i];
      }
      note(clamp_note, held,
           QObject::tr("the workspace box stays inside the building, edges at least %1 m")
               .arg(kMinimumHandleSize));
      box.center = 0.5 * (lo + hi);
      box.size = hi - lo;
      break;
    }
    case HandleKind::BoxObstacle: {
      box = clamp_oriented(box, target.box, room, clamp_note);
      auto& shape = std::get<model::BoxShape>(out.building.obstacles[target.obstacle].shape);
      shape.center = box.center;
      shape.size = box.size;
      break;
    }
    case HandleKind::CylinderObstacle: {
      // A round section: the radius follows whichever of the two section edges changed most.
      const double dx = std::abs(box.size.x() - target.box.size.x());
      const double dy = std::abs(box.size.y() - target.box.size.y());
      const double diameter = dx >= dy ? box.size.x() : box.size.y();
      box.size.x() = box.size.y() = diameter;
      box = clamp_oriented(box, target.box, room, clamp_note);
      const double d = std::min(box.size.x(), box.size.y());
      box.size.x() = box.size.y() = d;
      auto& shape = std::get<model::CylinderShape>(out.building.obstacles[target.obstacle].shape);
      shape.center = box.center;
      shape.radius = 0.5 * d;
      shape.height = box.size.z();
      break;
    }
    case HandleKind::MeshObstacle: {
      hold_centre_inside(box.center, 0.5 * box.size, room, clamp_note);
      auto& shape = std::get<model::MeshShape>(out.building.obstacles[target.obstacle].shape);
      const auto& before = std::get<model::MeshShape>(cell.building.obstacles[target.obstacle].shape);
      shape.translation = before.translation + (box.center - target.box.center);
      break;
    }
  }
  if (applied) *applied = box;
  return out;
}

void place_representation(vtkBoxRepresentation& representation, const HandleBox& box) {
  // PlaceWidget pads by the place factor (0.5 by default): 1 puts the handle on the box itself.
  representation.SetPlaceFactor(1.0);
  // A flat box (a performance axis with one sample) would give the representation faces without
  // a normal: it is shown with the minimum thickness, which apply_handle_box flattens again.
  const Vec3 size = box.size.cwiseMax(Vec3::Constant(kMinimumHandleSize));
  double bounds[6] = {-0.5 * size.x(), 0.5 * size.x(),  -0.5 * size.y(),
                      0.5 * size.y(),  -0.5 * size.z(), 0.5 * size.z()};
  representation.PlaceWidget(bounds);
  vtkNew<vtkMatrix4x4> matrix;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) matrix->SetElement(r, c, box.axes(r, c));
    matrix->SetElement(r, 3, box.center[r]);
  }
  vtkNew<vtkTransform> transform;
  transform->SetMatrix(matrix);
  representation.SetTransform(transform);
}

std::array<Vec3, 8> representation_corners(vtkBoxRepresentation& representation) {
  vtkNew<vtkPolyData> data;
  representation.GetPolyData(data);
  std::array<Vec3, 8> corners;
  for (vtkIdType k = 0; k < 8; ++k) {
    double p[3];
    data->GetPoints()->GetPoint(k, p);
    corners[static_cast<std::size_t>(k)] = Vec3(p[0], p[1], p[2]);
  }
  return corners;
}

HandleDrag HandleDrag::start(CellDocument& document, const HandleTarget& target) {
  return HandleDrag(document, target, document.beginDrag());
}

HandleDrag::HandleDrag(CellDocument& document, const HandleTarget& target, int drag_id)
    : document_(&document),
      target_(target),
      start_cell_(document.cell()),
      applied_(target.box),
      drag_id_(drag_id) {}

bool HandleDrag::moveTo(const HandleBox& wanted, QString* error) {
  HandleBox box;
  QString clamped;
  const model::Cell after = apply_handle_box(start_cell_, target_, wanted, &box, &clamped);
  clamp_note_ = clamped;
  if (after == document_->cell()) return true;
  const QString text = QObject::tr("Drag the handle of %1").arg(describe(target_.element));
  if (!document_->replaceCell(after, text, error, drag_id_)) return false;
  applied_ = box;
  moved_ = true;
  return true;
}

}  // namespace cablecell::widgets
