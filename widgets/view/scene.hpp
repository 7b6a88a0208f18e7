// SPDX-License-Identifier: GPL-3.0-or-later
// The cell as VTK actors: floor grid, translucent walls, bridges, bases with their exit
// points, cables coloured by tension, the platform with its frame and anchors, obstacles and
// the workspace box with its discretised positions. GUI thread only.
#pragma once

#include "cablecell/compute/cable_models.hpp"
#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/compute/interference.hpp"
#include "cablecell/compute/types.hpp"
#include "cablecell/model/cell.hpp"
#include "widgets/document/element.hpp"
#include "widgets/document/pose_evaluation.hpp"

#include <vtkActor.h>
#include <vtkLookupTable.h>
#include <vtkOutlineSource.h>
#include <vtkProp.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <QString>

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

namespace cablecell::widgets {

// Where the moving parts are for a configuration r, by model/drive_rule.hpp (the rule
// compute::CellGeometry places exit points by). Values missing from r are the parameters'
// initial ones.
double crane_rail_position(const model::Cell& cell, std::size_t crane, const compute::ParameterVector& r);
double base_bridge_position(const model::Cell& cell, std::size_t base, const compute::ParameterVector& r);
model::Vec3 bridge_start(const model::Cell& cell, std::size_t crane, const compute::ParameterVector& r);
model::Vec3 base_reference_point(const model::Cell& cell, std::size_t base,
                                 const compute::ParameterVector& r);
model::Vec3 exit_point_world(const model::Cell& cell, std::size_t base, std::size_t exit_point,
                             const compute::ParameterVector& r);
model::Vec3 anchor_world(const model::Anchor& anchor, const compute::Pose& pose);

enum class CameraView { Top, Front, Side, Iso };

// Colours the user reads: grey when no tension was computed, red when infeasible.
inline constexpr double kNotComputedColor[3] = {0.55, 0.55, 0.55};
inline constexpr double kInfeasibleColor[3] = {0.9, 0.05, 0.05};
inline constexpr double kPlatformColor[3] = {0.95, 0.55, 0.15};
// Interfering cables and obstacles, and the contact points, at the pose shown.
inline constexpr double kInterferenceColor[3] = {1.0, 0.0, 0.0};
// The offline optimum r_opt on each bridge (the r_opt colour of the plots), grey once stale.
inline constexpr double kOptimumColor[3] = {0.16, 0.43, 0.78};
inline constexpr double kStaleOptimumColor[3] = {0.72, 0.72, 0.76};
// The bounds overlay runs this high above its bridge or rail (m); the r_opt slab's size on it.
inline constexpr double kBoundsLift = 0.75;
inline constexpr double kOptimumMarkerWidth = 0.5;
inline constexpr double kOptimumMarkerHeight = 0.9;

// Points drawn per catenary cable: a 0.3 m sag over a 20 m span stays smooth at this count.
inline constexpr int kCatenaryDrawPoints = 41;

class CellScene {
 public:
  CellScene();
  ~CellScene();
  CellScene(const CellScene&) = delete;
  CellScene& operator=(const CellScene&) = delete;

  [[nodiscard]] vtkRenderer* renderer() const { return renderer_; }

  // Rebuilds everything; `base_dir` resolves relative mesh paths.
  void setCell(const model::Cell& cell, const std::filesystem::path& base_dir);
  // Adopts edited parameters (limits, r) without rebuilding the static scene; the next
  // setConfiguration draws them.
  void setParameters(const std::vector<model::Parameter>& parameters) { cell_.parameters = parameters; }
  // Moves the bridges, bases, cables and platform; colours the cables.
  void setConfiguration(const compute::ParameterVector& r, const compute::Pose& pose,
                        const PoseEvaluation& eval);
  void setSelection(const ElementRef& ref);
  // Bounds on r drawn as intervals on the bridges (green; grey when stale) with the current r
  // marked on each.
  void setBounds(const compute::ParameterVector& lower, const compute::ParameterVector& upper, bool stale);
  void clearBounds();
  [[nodiscard]] bool hasBounds() const { return bounds_lower_.size() > 0; }
  [[nodiscard]] bool boundsAreStale() const { return bounds_stale_; }
  // The offline optimum r_opt marked on each bridge or rail (blue; grey when stale), beside the
  // bounds or without them.
  void setOptimum(const compute::ParameterVector& r_opt, bool stale);
  void clearOptimum();
  [[nodiscard]] bool hasOptimum() const { return optimum_.size() > 0; }
  [[nodiscard]] bool optimumIsStale() const { return optimum_stale_; }
  // World centre of each r_opt marker drawn, in parameter then drive order.
  [[nodiscard]] const std::vector<model::Vec3>& optimumMarkers() const { return optimum_markers_; }
  // World bounds (min, max) of everything drawn for `ref`; nothing when it is not drawn.
  [[nodiscard]] std::optional<std::array<model::Vec3, 2>> elementBounds(const ElementRef& ref) const;
  [[nodiscard]] const ElementRef& selection() const { return selection_; }

  // The element under a display position (VTK pixels, origin bottom left); None for nothing.
  ElementRef pick(int display_x, int display_y);
  // The world point the last pick hit (nothing when it hit nothing).
  [[nodiscard]] const std::optional<model::Vec3>& lastPickPoint() const { return last_pick_point_; }
  // The line of sight through a display position (VTK pixels, origin bottom left): origin on
  // the near plane, direction towards the far plane. Nothing without a render window.
  [[nodiscard]] std::optional<std::array<model::Vec3, 2>> viewRay(double display_x, double display_y) const;
  [[nodiscard]] ElementRef elementOf(vtkProp* prop) const;

  void setCameraView(CameraView view);
  void fitAll();

  // For tests and the screenshot script.
  [[nodiscard]] std::optional<std::array<double, 2>> project(const model::Vec3& world) const;
  // The middle of the cable as drawn: the chord's midpoint, or the catenary's middle point.
  [[nodiscard]] model::Vec3 cableMidpoint(std::size_t cable) const;
  // The polyline drawn per cable, exit point to anchor: two points for a straight tube,
  // kCatenaryDrawPoints along the curve with the catenary model.
  [[nodiscard]] const std::vector<std::vector<model::Vec3>>& cableCurves() const { return cable_curves_; }
  // Interference at the pose shown (compute::InterferenceChecker::check); empty when free or
  // not computed.
  [[nodiscard]] const std::vector<compute::Contact>& contacts() const { return contacts_; }
  [[nodiscard]] const std::vector<std::array<double, 3>>& cableColors() const { return cable_colors_; }
  [[nodiscard]] double colorBarMin() const;
  [[nodiscard]] double colorBarMax() const;

 private:
  void clearGroup(std::vector<vtkSmartPointer<vtkProp>>& group);
  vtkActor* addActor(std::vector<vtkSmartPointer<vtkProp>>& group, vtkSmartPointer<vtkActor> actor,
                     const ElementRef& ref);
  void buildStatic();
  void buildMoving();
  void updateHighlight();
  void buildBounds();
  // Where a drive's coordinate runs: the start of its bridge (or rails) and the unit axis.
  [[nodiscard]] std::optional<std::pair<model::Vec3, model::Vec3>> driveLine(const model::Drive& drive) const;
  static model::Vec3 overlayPoint(const model::Drive& drive, const std::pair<model::Vec3, model::Vec3>& line,
                                  double value);
  // Catenary solutions for the drawn curves; false when the model is not catenary or there
  // are no tensions to solve for.
  bool solveCatenaries(std::array<compute::CatenarySolution, compute::kMaxCables>& solutions) const;

  model::Cell cell_;
  std::filesystem::path base_dir_;
  compute::ParameterVector r_;
  compute::Pose pose_;
  PoseEvaluation eval_;
  ElementRef selection_;

  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkLookupTable> tension_colors_;
  vtkSmartPointer<vtkScalarBarActor> color_bar_;
  vtkSmartPointer<vtkTextActor> status_text_;
  vtkSmartPointer<vtkActor> highlight_;
  vtkSmartPointer<vtkOutlineSource> highlight_source_;
  std::vector<vtkSmartPointer<vtkProp>> static_props_;
  std::vector<vtkSmartPointer<vtkProp>> moving_props_;
  std::vector<vtkSmartPointer<vtkProp>> bounds_props_;
  compute::ParameterVector bounds_lower_, bounds_upper_;
  bool bounds_stale_ = false;
  compute::ParameterVector optimum_;
  bool optimum_stale_ = false;
  std::vector<model::Vec3> optimum_markers_;
  std::unordered_map<vtkProp*, ElementRef> elements_;
  std::vector<model::Vec3> cable_ends_;  // exit point then anchor, per cable
  std::vector<std::array<double, 3>> cable_colors_;
  std::vector<std::vector<model::Vec3>> cable_curves_;
  // Built with the cell, not per configuration: the checker loads the obstacle meshes.
  std::optional<compute::CellGeometry> geometry_;
  std::unique_ptr<compute::InterferenceChecker> interference_;
  std::vector<compute::Contact> contacts_;
  bool camera_placed_ = false;
  std::optional<model::Vec3> last_pick_point_;
};

}  // namespace cablecell::widgets
