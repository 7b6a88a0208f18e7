// SPDX-License-Identifier: GPL-3.0-or-later
// Direct manipulation of the building, the workspace box (the performance set's position box)
// and the obstacles: a box handle in the 3D view (vtkBoxWidget2) moves and resizes them. This
// file is the part without OpenGL: which box a selected element shows, how the handle's eight
// corners become a model edit, the clamps that keep the edit valid, and the drag that pushes
// every move under one drag id so the whole drag is one undo step (like BridgeDrag). The view
// only reads the representation's corners and feeds them here, so all of it is tested offscreen.
#pragma once

#include "cablecell/model/cell.hpp"
#include "widgets/document/element.hpp"

#include <QString>

#include <array>
#include <cstddef>
#include <optional>

class vtkBoxRepresentation;

namespace cablecell::widgets {

class CellDocument;

// An oriented box: centre, full edge lengths along its own axes, and those axes (columns, world).
struct HandleBox {
  model::Vec3 center = model::Vec3::Zero();
  model::Vec3 size = model::Vec3::Ones();
  model::Mat3 axes = model::Mat3::Identity();
  [[nodiscard]] model::Vec3 minCorner() const { return center - 0.5 * size; }  // axis-aligned boxes only
  [[nodiscard]] model::Vec3 maxCorner() const { return center + 0.5 * size; }
  // Half the extent of the world axis-aligned box around this one.
  [[nodiscard]] model::Vec3 halfExtent() const { return 0.5 * (axes.cwiseAbs() * size); }
};

enum class HandleKind { Building, Workspace, BoxObstacle, CylinderObstacle, MeshObstacle };

// Smallest edge a handle leaves (m): a zero or negative size is never asked of the model.
inline constexpr double kMinimumHandleSize = 0.05;

struct HandleTarget {
  ElementRef element;
  HandleKind kind = HandleKind::Building;
  std::size_t obstacle = 0;  // index in building.obstacles for the obstacle kinds
  HandleBox box;             // the handle as placed for the cell as it is
  bool movable = true;       // the centre handle translates
  bool resizable = true;     // the face handles resize
};

// The handle of a selected element, or nothing when it has none (only the building, the
// performance set and obstacles do). A mesh obstacle's box is its drawn world bounds
// (`mesh_bounds`, min then max, from the view); without them a mesh has no handle.
std::optional<HandleTarget> handle_target(const model::Cell& cell, const ElementRef& element,
                                          const std::optional<std::array<model::Vec3, 2>>& mesh_bounds = {});

// The box spanned by a representation's eight corners (vtkBoxRepresentation's order: x fastest
// within each z face: (-,-,-), (+,-,-), (+,+,-), (-,+,-), then the same at +z), measured along
// the box's own `axes` (the handle never rotates). A face dragged past the opposite one gives
// a negative edge, which the clamps below turn into the minimum size.
HandleBox box_from_corners(const std::array<model::Vec3, 8>& corners, const model::Mat3& axes);

// The world box the building must keep containing: the workspace box, the obstacles, every
// bridge at both of its rail stops and every exit point at both of its base's end stops.
std::array<model::Vec3, 2> building_contents(const model::Cell& cell);

// `cell` with the target's element set to `wanted`, clamped to valid values (`applied`, when
// given, is the box after the clamps), and `clamp_note` the first clamp that held, in words:
// - every edge at least kMinimumHandleSize (a performance axis with one sample stays flat);
// - obstacles and the workspace box stay inside the building of `cell`;
// - a building face never moves inwards past what it contains (building_contents), nor past
//   where it was when that was already outside (an old problem is never made worse);
// - a cylinder keeps a round section: the radius follows the edge that changed most;
// - a mesh only moves (its translation), it is not scaled.
model::Cell apply_handle_box(const model::Cell& cell, const HandleTarget& target, const HandleBox& wanted,
                             HandleBox* applied = nullptr, QString* clamp_note = nullptr);

// The representation placed on `box` (place factor 1, the box's axes by its transform; an edge
// under kMinimumHandleSize shown at that size), and its corners read back. VTK without a render
// window: testable offscreen.
void place_representation(vtkBoxRepresentation& representation, const HandleBox& box);
std::array<model::Vec3, 8> representation_corners(vtkBoxRepresentation& representation);

class HandleDrag {
 public:
  // Starts a drag on `target` (a fresh drag id), for the document's cell as it is now.
  static HandleDrag start(CellDocument& document, const HandleTarget& target);

  // Edits the element for the handle at `wanted`, clamped. Returns false when the document
  // refused the clamped value (`error` says why; the cell keeps the last accepted one).
  bool moveTo(const HandleBox& wanted, QString* error = nullptr);

  [[nodiscard]] const HandleTarget& target() const { return target_; }
  [[nodiscard]] int dragId() const { return drag_id_; }
  // The box of the last accepted edit (the start box before any).
  [[nodiscard]] const HandleBox& applied() const { return applied_; }
  [[nodiscard]] const QString& clampNote() const { return clamp_note_; }
  [[nodiscard]] bool moved() const { return moved_; }

 private:
  HandleDrag(CellDocument& document, const HandleTarget& target, int drag_id);

  CellDocument* document_;  // outlives the drag (the view holds both)
  HandleTarget target_;
  model::Cell start_cell_;  // the clamps hold against the cell at the press
  HandleBox applied_;
  QString clamp_note_;
  int drag_id_;
  bool moved_ = false;
};

}  // namespace cablecell::widgets
