// SPDX-License-Identifier: GPL-3.0-or-later
// Box handles for the building, the workspace box and the obstacles, without OpenGL: which box
// an element shows, a representation's corners turned into the model's fields, the clamps that
// keep an edit valid, a refusal of model::validate that leaves the cell as it was, one undo step
// per drag; and the r_opt marker on each bridge from the stored trajectory analysis.
#include "qt_test_app.hpp"

#include "cablecell/compute/rotation.hpp"
#include "paper_cell.hpp"
#include "widgets/analysis/trajectory_analysis.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/view/cell_view.hpp"
#include "widgets/view/shape_handle.hpp"

#include <vtkBoxRepresentation.h>
#include <vtkNew.h>

#include <numbers>

namespace cablecell::widgets {
namespace {

using model::Vec3;

model::Cell cell_with_obstacles() {
  model::Cell cell = testing::paper_cell();
  cell.building.obstacles.push_back(
      {"box-1", "Box", model::BoxShape{Vec3(-8, 3, 0.5), Vec3(1, 2, 1), Vec3::Zero()}});
  cell.building.obstacles.push_back(
      {"column-1", "Column", model::CylinderShape{Vec3(8, -5, 1.0), 0.4, 2.0, Vec3::Zero()}});
  cell.building.obstacles.push_back(
      {"mesh-1", "Mesh", model::MeshShape{"missing.stl", Vec3(0, 0, 0), Vec3::Zero(), 1.0}});
  return cell;
}

const model::BoxShape& box_of(const model::Cell& cell) {
  return std::get<model::BoxShape>(cell.building.obstacles[0].shape);
}

// The handle box with one face moved along a world axis (the representation's face drag).
HandleBox face_moved(HandleBox box, int axis, bool plus, double by) {
  box.size[axis] += plus ? by : -by;
  box.center[axis] += 0.5 * by;
  return box;
}

TEST(HandleTarget, TheBuildingThePerformanceSetAndObstaclesHaveHandles) {
  const model::Cell cell = cell_with_obstacles();
  const auto building = handle_target(cell, {ElementKind::Building, {}});
  ASSERT_TRUE(building.has_value());
  EXPECT_EQ(building->kind, HandleKind::Building);
  EXPECT_TRUE(building->box.center.isApprox(Vec3(0, -1, 3.1)));
  EXPECT_TRUE(building->box.size.isApprox(Vec3(22, 14, 6.4)));
  EXPECT_FALSE(building->movable);

  const auto workspace = handle_target(cell, {ElementKind::Performance, {}});
  ASSERT_TRUE(workspace.has_value());
  EXPECT_EQ(workspace->kind, HandleKind::Workspace);
  EXPECT_TRUE(workspace->box.minCorner().isApprox(Vec3(-4, -5, 0)));
  EXPECT_TRUE(workspace->box.maxCorner().isApprox(Vec3(4, 3, 2.5)));

  const auto column = handle_target(cell, {ElementKind::Obstacle, "column-1"});
  ASSERT_TRUE(column.has_value());
  EXPECT_EQ(column->kind, HandleKind::CylinderObstacle);
  EXPECT_EQ(column->obstacle, 1u);
  EXPECT_TRUE(column->box.size.isApprox(Vec3(0.8, 0.8, 2.0)));

  // A mesh needs its drawn bounds, and only moves.
  EXPECT_FALSE(handle_target(cell, {ElementKind::Obstacle, "mesh-1"}).has_value());
  const auto mesh = handle_target(cell, {ElementKind::Obstacle, "mesh-1"},
                                  std::array<Vec3, 2>{Vec3(-1, -1, 0), Vec3(1, 3, 2)});
  ASSERT_TRUE(mesh.has_value());
  EXPECT_FALSE(mesh->resizable);
  EXPECT_TRUE(mesh->box.center.isApprox(Vec3(0, 1, 1)));

  EXPECT_FALSE(handle_target(cell, {ElementKind::Cable, "cable-1"}).has_value());
  EXPECT_FALSE(handle_target(cell, {ElementKind::Obstacle, "no-such"}).has_value());
}

TEST(HandleRepresentation, ItsCornersGiveBackTheBoxItWasPlacedOn) {
  // A turned box: 30° about z, then 10° about x.
  HandleBox box;
  box.center = Vec3(1.5, -2, 0.75);
  box.size = Vec3(2, 1, 0.5);
  box.axes = compute::rotation_matrix(Vec3(10 * std::numbers::pi / 180, 0, 30 * std::numbers::pi / 180));
  vtkNew<vtkBoxRepresentation> representation;
  place_representation(*representation, box);
  const auto corners = representation_corners(*representation);
  // Corner 6 is (+,+,+) of the box's own axes.
  EXPECT_TRUE(corners[6].isApprox(box.center + box.axes * (0.5 * box.size), 1e-9)) << corners[6].transpose();
  const HandleBox back = box_from_corners(corners, box.axes);
  EXPECT_TRUE(back.center.isApprox(box.center, 1e-9));
  EXPECT_TRUE(back.size.isApprox(box.size, 1e-9)) << back.size.transpose();
}

TEST(HandleRepresentation, AFlatWorkspaceAxisIsShownThickAndStaysFlat) {
  model::Cell cell = testing::paper_cell();
  cell.performance.z = {1.5, 1.5, 1};  // one sample: min == max
  const auto target = *handle_target(cell, {ElementKind::Performance, {}});
  EXPECT_EQ(target.box.size.z(), 0.0);
  vtkNew<vtkBoxRepresentation> representation;
  place_representation(*representation, target.box);
  const HandleBox shown = box_from_corners(representation_corners(*representation), target.box.axes);
  ASSERT_TRUE(shown.center.allFinite() && shown.size.allFinite());
  EXPECT_NEAR(shown.size.z(), kMinimumHandleSize, 1e-12);
  // Read back as it is shown, the axis only moves: min == max again, at the box's centre.
  HandleBox raised = shown;
  raised.center.z() += 0.5;
  const model::Cell after = apply_handle_box(cell, target, raised);
  EXPECT_DOUBLE_EQ(after.performance.z.min, 2.0);
  EXPECT_DOUBLE_EQ(after.performance.z.max, 2.0);
  EXPECT_EQ(after.performance.x, cell.performance.x);
}

TEST(ApplyHandleBox, AFaceDragResizesABoxObstacleAndTheOppositeFaceStays) {
  const model::Cell cell = cell_with_obstacles();
  const auto target = *handle_target(cell, {ElementKind::Obstacle, "box-1"});
  const model::Cell after = apply_handle_box(cell, target, face_moved(target.box, 0, true, 1.5));
  EXPECT_DOUBLE_EQ(box_of(after).size.x(), 2.5);
  EXPECT_DOUBLE_EQ(box_of(after).center.x(), -7.25);
  EXPECT_DOUBLE_EQ(box_of(after).center.x() - 0.5 * box_of(after).size.x(), -8.5);  // -x face
  EXPECT_EQ(box_of(after).size.y(), 2.0);
}

TEST(ApplyHandleBox, AnObstacleStaysInsideTheBuildingAndKeepsAPositiveSize) {
  const model::Cell cell = cell_with_obstacles();
  const auto target = *handle_target(cell, {ElementKind::Obstacle, "box-1"});
  // The -x face dragged 10 m out of the building: held at the wall x = -11.
  HandleBox applied;
  QString note;
  model::Cell after =
      apply_handle_box(cell, target, face_moved(target.box, 0, false, -10.0), &applied, &note);
  EXPECT_DOUBLE_EQ(box_of(after).center.x() - 0.5 * box_of(after).size.x(), -11.0);
  EXPECT_DOUBLE_EQ(box_of(after).center.x() + 0.5 * box_of(after).size.x(), -7.5);
  EXPECT_FALSE(note.isEmpty());
  // The +z face dragged 3 m down, through the -z face: the -z face stays, the edge is the minimum.
  after = apply_handle_box(cell, target, face_moved(target.box, 2, true, -3.0));
  EXPECT_DOUBLE_EQ(box_of(after).size.z(), kMinimumHandleSize);
  EXPECT_DOUBLE_EQ(box_of(after).center.z() - 0.5 * box_of(after).size.z(), 0.0);
  // A move (centre handle) into the wall is shifted back whole: the size does not change.
  HandleBox moved = target.box;
  moved.center.x() -= 5.0;
  after = apply_handle_box(cell, target, moved);
  EXPECT_EQ(box_of(after).size, Vec3(1, 2, 1));
  EXPECT_DOUBLE_EQ(box_of(after).center.x(), -10.5);
}

TEST(ApplyHandleBox, ACylinderKeepsARoundSectionAndAMeshOnlyMoves) {
  const model::Cell cell = cell_with_obstacles();
  const auto column = *handle_target(cell, {ElementKind::Obstacle, "column-1"});
  model::Cell after = apply_handle_box(cell, column, face_moved(column.box, 1, true, 0.4));
  const auto& cylinder = std::get<model::CylinderShape>(after.building.obstacles[1].shape);
  EXPECT_DOUBLE_EQ(cylinder.radius, 0.6);
  EXPECT_DOUBLE_EQ(cylinder.height, 2.0);
  EXPECT_DOUBLE_EQ(cylinder.center.y(), -4.8);

  const auto mesh = *handle_target(cell, {ElementKind::Obstacle, "mesh-1"},
                                   std::array<Vec3, 2>{Vec3(-1, -1, 0), Vec3(1, 3, 2)});
  HandleBox wanted = face_moved(mesh.box, 0, true, 3.0);  // a face drag: ignored, a mesh does not scale
  wanted.center += Vec3(2, 0, 0);
  after = apply_handle_box(cell, mesh, wanted);
  const auto& shape = std::get<model::MeshShape>(after.building.obstacles[2].shape);
  EXPECT_TRUE(shape.translation.isApprox(Vec3(3.5, 0, 0))) << shape.translation.transpose();
  EXPECT_DOUBLE_EQ(shape.scale, 1.0);
}

TEST(ApplyHandleBox, TheBuildingNeverShrinksPastWhatItContains) {
  const model::Cell cell = cell_with_obstacles();
  const auto target = *handle_target(cell, {ElementKind::Building, {}});
  // The floor raised by 1 m: the workspace box starts at z = 0, so the floor stops there.
  model::Cell after = apply_handle_box(cell, target, face_moved(target.box, 2, false, 1.0));
  EXPECT_DOUBLE_EQ(after.building.min_corner.z(), 0.0);
  EXPECT_DOUBLE_EQ(after.building.max_corner().z(), 6.3);
  // The bridges run from x = -11 to 11 along the walls: the x walls do not move inwards...
  after = apply_handle_box(cell, target, face_moved(target.box, 0, true, -4.0));
  EXPECT_DOUBLE_EQ(after.building.max_corner().x(), 11.0);
  // ...but move out.
  after = apply_handle_box(cell, target, face_moved(target.box, 0, true, 2.0));
  EXPECT_DOUBLE_EQ(after.building.max_corner().x(), 13.0);
  EXPECT_DOUBLE_EQ(after.building.min_corner.x(), -11.0);
}

TEST(ApplyHandleBox, TheWorkspaceBoxStaysInsideTheBuilding) {
  const model::Cell cell = testing::paper_cell();
  const auto target = *handle_target(cell, {ElementKind::Performance, {}});
  model::Cell after = apply_handle_box(cell, target, face_moved(target.box, 0, true, 20.0));
  EXPECT_DOUBLE_EQ(after.performance.x.max, 11.0);
  EXPECT_DOUBLE_EQ(after.performance.x.min, -4.0);
  EXPECT_EQ(after.performance.x.samples, 3);
  HandleBox moved = target.box;
  moved.center.y() -= 10.0;
  after = apply_handle_box(cell, target, moved);
  EXPECT_DOUBLE_EQ(after.performance.y.min, -8.0);
  EXPECT_DOUBLE_EQ(after.performance.y.max, 0.0);
}

class HandleDragTest : public ::testing::Test {
 protected:
  void SetUp() override { document_.reset(cell_with_obstacles(), {}); }
  CellDocument document_;
};

TEST_F(HandleDragTest, AWholeDragIsOneUndoStep) {
  const auto target = *handle_target(document_.cell(), {ElementKind::Obstacle, "box-1"});
  HandleDrag drag = HandleDrag::start(document_, target);
  for (int step = 1; step <= 10; ++step) {
    QString error;
    ASSERT_TRUE(drag.moveTo(face_moved(target.box, 0, true, 0.1 * step), &error)) << error.toStdString();
  }
  EXPECT_TRUE(drag.moved());
  EXPECT_NEAR(box_of(document_.cell()).size.x(), 2.0, 1e-12);
  EXPECT_EQ(document_.undoStack()->count(), 1);
  document_.undoStack()->undo();
  EXPECT_EQ(box_of(document_.cell()).size, Vec3(1, 2, 1));
  EXPECT_EQ(box_of(document_.cell()).center, Vec3(-8, 3, 0.5));
  document_.undoStack()->redo();
  EXPECT_NEAR(box_of(document_.cell()).size.x(), 2.0, 1e-12);

  // A second drag is a second step.
  HandleDrag again =
      HandleDrag::start(document_, *handle_target(document_.cell(), {ElementKind::Obstacle, "box-1"}));
  EXPECT_NE(again.dragId(), drag.dragId());
  HandleBox moved = again.target().box;
  moved.center.y() += 1.0;
  ASSERT_TRUE(again.moveTo(moved));
  EXPECT_EQ(document_.undoStack()->count(), 2);
}

TEST_F(HandleDragTest, ARefusedValueIsNotAppliedAndSaysWhy) {
  const auto target = *handle_target(document_.cell(), {ElementKind::Performance, {}});
  HandleDrag drag = HandleDrag::start(document_, target);
  HandleBox up = target.box;
  up.center.z() += 1.0;  // z in [1, 3.5]: fine
  ASSERT_TRUE(drag.moveTo(up));
  EXPECT_DOUBLE_EQ(document_.cell().performance.z.max, 3.5);
  // Up against the roof: the platform's anchors would rise above the exit points.
  up.center.z() += 3.0;
  QString error;
  EXPECT_FALSE(drag.moveTo(up, &error));
  EXPECT_TRUE(error.contains(QStringLiteral("exit point must be above the highest platform position")))
      << error.toStdString();
  EXPECT_TRUE(error.contains(QStringLiteral("/bases/0/exit_points/0/offset"))) << error.toStdString();
  EXPECT_DOUBLE_EQ(document_.cell().performance.z.max, 3.5);
  EXPECT_DOUBLE_EQ(drag.applied().maxCorner().z(), 3.5);
  EXPECT_EQ(document_.undoStack()->count(), 1);
  document_.undoStack()->undo();
  EXPECT_DOUBLE_EQ(document_.cell().performance.z.max, 2.5);
}

TEST_F(HandleDragTest, WithoutOpenGLTheViewShowsNoHandle) {
  CellView view;
  view.setDocument(&document_);
  ASSERT_FALSE(view.hasOpenGL());
  view.setSelection({ElementKind::Obstacle, "box-1"});
  EXPECT_FALSE(view.handleShown());
  EXPECT_FALSE(view.handleTarget().has_value());
}

// A trajectory analysis that reached the offline optimum (nothing else is needed to draw r_opt).
std::shared_ptr<const TrajectoryAnalysis> analysis_with_optimum(const compute::ParameterVector& r_opt) {
  auto analysis = std::make_shared<TrajectoryAnalysis>();
  analysis->study.offline.ok = true;
  analysis->study.offline.r_opt = r_opt;
  return analysis;
}

TEST(OptimumMarker, EachBridgeMarksROptFromTheStoredAnalysis) {
  CellDocument document;
  document.reset(testing::paper_cell(), {});
  CellView view;
  view.setDocument(&document);
  EXPECT_FALSE(view.scene().hasOptimum());
  compute::ParameterVector r_opt(4);
  r_opt << 6.5, 5.0, 4.0, 7.25;
  document.setTrajectoryAnalysis(analysis_with_optimum(r_opt), document.revision());
  ASSERT_TRUE(view.scene().hasOptimum());
  EXPECT_FALSE(view.scene().optimumIsStale());
  const auto& markers = view.scene().optimumMarkers();
  ASSERT_EQ(markers.size(), 4u);
  // Bases 1 and 4 start at x = -11 (s = r), bases 2 and 3 at x = 11 (s = 22 - r); crane A at
  // y = -8, crane B at y = 6, both bridges at z = 6.3.
  EXPECT_TRUE(markers[0].isApprox(Vec3(-11 + 6.5, -8, 6.3 + kBoundsLift))) << markers[0].transpose();
  EXPECT_TRUE(markers[1].isApprox(Vec3(-11 + 22 - 5.0, -8, 6.3 + kBoundsLift))) << markers[1].transpose();
  EXPECT_TRUE(markers[2].isApprox(Vec3(-11 + 22 - 4.0, 6, 6.3 + kBoundsLift))) << markers[2].transpose();
  EXPECT_TRUE(markers[3].isApprox(Vec3(-11 + 7.25, 6, 6.3 + kBoundsLift))) << markers[3].transpose();
  // An edit after the analysis: still drawn, as stale.
  ASSERT_TRUE(document.setProperty({ElementKind::Platform, {}}, "mass", 2100.0));
  EXPECT_TRUE(view.scene().hasOptimum());
  EXPECT_TRUE(view.scene().optimumIsStale());
  // An analysis that did not reach the optimum marks nothing.
  auto failed = std::make_shared<TrajectoryAnalysis>();
  document.setTrajectoryAnalysis(std::shared_ptr<const TrajectoryAnalysis>(failed), document.revision());
  EXPECT_FALSE(view.scene().hasOptimum());
}

}  // namespace
}  // namespace cablecell::widgets
