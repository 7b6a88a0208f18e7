// SPDX-License-Identifier: GPL-3.0-or-later
// Dragging a base along its bridge or a crane along its rails, without OpenGL: which parameter
// a press drives and within which limits, the mapping of a screen displacement to a change of r,
// a whole drag as one undo step that undo reverts, and the tensions following the drag.
#include "qt_test_app.hpp"

#include "cell_analysis.hpp"
#include "paper_cell.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/view/bridge_drag.hpp"
#include "widgets/view/cell_view.hpp"

#include <QSignalSpy>

namespace cablecell::widgets {
namespace {

using testing::initial_r;

TEST(BridgeDragTarget, ABaseIsDrivenByItsParameterAlongItsBridge) {
  const model::Cell cell = testing::paper_cell();
  const auto target = bridge_drag_target(cell, {ElementKind::Base, "base-1"}, initial_r(cell));
  ASSERT_TRUE(target.has_value());
  EXPECT_EQ(target->parameter, 0u);
  EXPECT_EQ(target->element, (ElementRef{ElementKind::Base, "base-1"}));
  EXPECT_TRUE(target->axis.isApprox(model::Vec3::UnitX()));
  EXPECT_DOUBLE_EQ(target->direction, 1.0);
  EXPECT_DOUBLE_EQ(target->lower, 0.0);
  EXPECT_DOUBLE_EQ(target->upper, 8.0);
  // r1 = 3 puts base-1's reference point 3 m from the start of crane A's bridge.
  const model::Vec3 expected = cell.cranes[0].bridge_origin + 3.0 * model::Vec3::UnitX();
  EXPECT_TRUE(target->reference.isApprox(expected)) << target->reference.transpose();
}

TEST(BridgeDragTarget, AnExitPointDragsItsBaseAndInwardIsTheDrivesDirection) {
  const model::Cell cell = testing::paper_cell();
  const auto target = bridge_drag_target(cell, {ElementKind::ExitPoint, "base-2-inner"}, initial_r(cell));
  ASSERT_TRUE(target.has_value());
  EXPECT_EQ(target->parameter, 1u);
  EXPECT_EQ(target->element, (ElementRef{ElementKind::Base, "base-2"}));
  EXPECT_DOUBLE_EQ(target->direction, -1.0);
  // s = 22 - r within base-2's travel [14, 22]: r in [0, 8].
  EXPECT_DOUBLE_EQ(target->lower, 0.0);
  EXPECT_DOUBLE_EQ(target->upper, 8.0);
}

TEST(BridgeDragTarget, TheBaseEndStopsNarrowTheParameterLimits) {
  model::Cell cell = testing::paper_cell();
  cell.bases[0].travel_max = 5.0;
  const auto target = bridge_drag_target(cell, {ElementKind::Base, "base-1"}, initial_r(cell));
  ASSERT_TRUE(target.has_value());
  EXPECT_DOUBLE_EQ(target->upper, 5.0);
}

TEST(BridgeDragTarget, OnlyDrivenElementsDrag) {
  const model::Cell fixed = testing::paper_cell();
  EXPECT_FALSE(bridge_drag_target(fixed, {ElementKind::Crane, "crane-a"}, initial_r(fixed)).has_value());
  EXPECT_FALSE(bridge_drag_target(fixed, {ElementKind::Platform, {}}, initial_r(fixed)).has_value());
  EXPECT_FALSE(bridge_drag_target(fixed, {ElementKind::Cable, "cable-1"}, initial_r(fixed)).has_value());
  EXPECT_FALSE(bridge_drag_target(fixed, {}, initial_r(fixed)).has_value());
  model::Cell undriven = fixed;
  undriven.parameters[0].drives.clear();
  EXPECT_FALSE(bridge_drag_target(undriven, {ElementKind::Base, "base-1"}, initial_r(undriven)).has_value());
}

TEST(BridgeDragTarget, AMovableCraneDragsAlongItsRails) {
  const model::Cell cell = testing::paper_cell(true);
  const auto a = bridge_drag_target(cell, {ElementKind::Crane, "crane-a"}, initial_r(cell));
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->parameter, 4u);
  EXPECT_TRUE(a->axis.isApprox(model::Vec3::UnitY()));
  EXPECT_DOUBLE_EQ(a->direction, 1.0);
  EXPECT_DOUBLE_EQ(a->lower, 0.0);
  EXPECT_DOUBLE_EQ(a->upper, 2.0);
  const auto b = bridge_drag_target(cell, {ElementKind::Crane, "crane-b"}, initial_r(cell));
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->parameter, 5u);
  EXPECT_DOUBLE_EQ(b->direction, -1.0);
  // p = -r within crane B's rail [-2, 0]: r in [0, 2].
  EXPECT_DOUBLE_EQ(b->lower, 0.0);
  EXPECT_DOUBLE_EQ(b->upper, 2.0);
}

TEST(ParameterChange, ProjectsTheDisplacementOnTheAxisImage) {
  // 20 px per metre to the right: 40 px right is 2 m whatever the vertical motion.
  EXPECT_DOUBLE_EQ(parameter_change({40, 30}, {20, 0}, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(parameter_change({40, -300}, {20, 0}, 1.0), 2.0);
  // A drive pointing against the axis turns the same travel into -r.
  EXPECT_DOUBLE_EQ(parameter_change({40, 30}, {20, 0}, -1.0), -2.0);
  // Across the axis image: no travel.
  EXPECT_DOUBLE_EQ(parameter_change({0, 50}, {20, 0}, 1.0), 0.0);
  // A diagonal image of 10√2 px per metre: 20 px right projects to 10√2 px, 1 m.
  EXPECT_DOUBLE_EQ(parameter_change({20, 0}, {10, 10}, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(parameter_change({20, 0}, {0, 0}, 1.0), 0.0);
}

class BridgeDragEdit : public ::testing::Test {
 protected:
  void SetUp() override {
    document_.reset(testing::paper_cell(), {});
    const auto target =
        bridge_drag_target(document_.cell(), {ElementKind::Base, "base-1"}, document_.parameterValues());
    ASSERT_TRUE(target.has_value());
    target_ = *target;
  }
  double r1() const { return document_.cell().parameters[0].initial; }

  CellDocument document_;
  BridgeDragTarget target_;
};

TEST_F(BridgeDragEdit, AWholeDragIsOneUndoStepThatUndoReverts) {
  const int steps_before = document_.undoStack()->count();
  auto drag = BridgeDrag::start(document_, target_, {100, 100}, {20, 0});
  ASSERT_TRUE(drag.has_value());
  EXPECT_FALSE(drag->moved());
  QString error;
  EXPECT_DOUBLE_EQ(drag->moveTo({120, 105}, &error), 4.0) << error.toStdString();
  EXPECT_DOUBLE_EQ(r1(), 4.0);
  EXPECT_DOUBLE_EQ(drag->moveTo({130, 90}), 4.5);
  EXPECT_DOUBLE_EQ(drag->moveTo({90, 100}), 2.5);
  EXPECT_DOUBLE_EQ(r1(), 2.5);
  EXPECT_TRUE(drag->moved());
  EXPECT_EQ(document_.undoStack()->count(), steps_before + 1);
  EXPECT_TRUE(document_.isModified());

  document_.undoStack()->undo();
  EXPECT_DOUBLE_EQ(r1(), 3.0);
  document_.undoStack()->redo();
  EXPECT_DOUBLE_EQ(r1(), 2.5);
}

TEST_F(BridgeDragEdit, TheLimitsClampTheDrag) {
  auto drag = BridgeDrag::start(document_, target_, {100, 100}, {20, 0});
  ASSERT_TRUE(drag.has_value());
  EXPECT_DOUBLE_EQ(drag->moveTo({100 + 20 * 50, 100}), 8.0);
  EXPECT_DOUBLE_EQ(r1(), 8.0);
  EXPECT_DOUBLE_EQ(drag->moveTo({100 - 20 * 50, 100}), 0.0);
  EXPECT_DOUBLE_EQ(r1(), 0.0);
  EXPECT_EQ(document_.undoStack()->count(), 1);
}

TEST_F(BridgeDragEdit, TwoDragsAreTwoStepsAndADragBackToTheStartIsNoEdit) {
  {
    auto first = BridgeDrag::start(document_, target_, {0, 0}, {0, -10});  // image pointing up
    ASSERT_TRUE(first.has_value());
    EXPECT_DOUBLE_EQ(first->moveTo({0, -10}), 4.0);
  }
  {
    auto second = BridgeDrag::start(document_, target_, {0, 0}, {0, -10});
    ASSERT_TRUE(second.has_value());
    EXPECT_NE(second->dragId(), 0);
    EXPECT_DOUBLE_EQ(second->moveTo({0, -20}), 6.0);
  }
  EXPECT_EQ(document_.undoStack()->count(), 2);
  document_.undoStack()->undo();
  EXPECT_DOUBLE_EQ(r1(), 4.0);
  document_.undoStack()->undo();
  EXPECT_DOUBLE_EQ(r1(), 3.0);

  auto back = BridgeDrag::start(document_, target_, {0, 0}, {10, 0});
  ASSERT_TRUE(back.has_value());
  back->moveTo({10, 0});
  back->moveTo({0, 0});
  EXPECT_DOUBLE_EQ(r1(), 3.0);
  EXPECT_FALSE(document_.undoStack()->canUndo()) << "a drag back to the start leaves no step";
}

TEST(ClosestCoordinateOnLine, WhereTheMouseRayPassesClosestToTheAxisLine) {
  using model::Vec3;
  // The x axis through (1, 2, 3); a ray straight down through x = 4, one metre off the line in y.
  const Vec3 point(1, 2, 3);
  EXPECT_DOUBLE_EQ(*closest_coordinate_on_line(point, Vec3::UnitX(), {Vec3(4, 3, 10), Vec3(0, 0, -2)}), 3.0);
  // A slanted ray, seen from the side: it crosses the line at x = -1.5.
  const auto slanted =
      closest_coordinate_on_line(point, Vec3::UnitX(), {Vec3(-1.5, 2 - 5, 3 + 5), Vec3(0, 1, -1)});
  ASSERT_TRUE(slanted.has_value());
  EXPECT_NEAR(*slanted, -2.5, 1e-12);
  // A ray along the line has no closest point.
  EXPECT_FALSE(closest_coordinate_on_line(point, Vec3::UnitX(), {Vec3(0, 0, 0), Vec3(3, 0, 0)}).has_value());
}

TEST_F(BridgeDragEdit, WithAGrabPointTheMouseRayIsProjectedOnItsLine) {
  using model::Vec3;
  auto drag = BridgeDrag::start(document_, target_, {100, 100}, {20, 0});
  ASSERT_TRUE(drag.has_value());
  // Without a grab point a ray changes nothing.
  EXPECT_DOUBLE_EQ(drag->moveTo(ViewRay{Vec3(0, 0, 20), Vec3(0, 0, -1)}), 3.0);
  // Base 1 grabbed 0.3 m above its reference point at r1 = 3 (x = -8); a ray from a camera in
  // front and above through x = -6.25 on that line: r1 = 4.75, however far the camera is.
  const Vec3 grab = target_.reference + Vec3(0, 0, 0.3);
  drag->setGrabPoint(grab);
  const Vec3 on_line = grab + 1.75 * Vec3::UnitX();
  const Vec3 camera(-2, -40, 25);
  EXPECT_NEAR(drag->moveTo(ViewRay{camera, on_line - camera}), 4.75, 1e-12);
  EXPECT_NEAR(r1(), 4.75, 1e-12);
  // Clamped to the limits like any move; one undo step.
  EXPECT_DOUBLE_EQ(drag->moveTo(ViewRay{camera, (grab + 30.0 * Vec3::UnitX()) - camera}), 8.0);
  // A ray parallel to the bridge keeps the value in force.
  EXPECT_DOUBLE_EQ(drag->moveTo(ViewRay{camera, Vec3::UnitX()}), 8.0);
  EXPECT_EQ(document_.undoStack()->count(), 1);

  // Base 2 runs the other way (s = 22 - r2): the same motion in x lowers r2.
  const auto base2 =
      bridge_drag_target(document_.cell(), {ElementKind::Base, "base-2"}, document_.parameterValues());
  ASSERT_TRUE(base2.has_value());
  auto other = BridgeDrag::start(document_, *base2, {0, 0}, {-20, 0});
  ASSERT_TRUE(other.has_value());
  other->setGrabPoint(base2->reference);
  EXPECT_NEAR(other->moveTo(ViewRay{camera, (base2->reference - 2.0 * Vec3::UnitX()) - camera}), 5.0, 1e-12);
}

TEST_F(BridgeDragEdit, AnAxisSeenEndOnRefusesTheDrag) {
  EXPECT_FALSE(BridgeDrag::start(document_, target_, {0, 0}, {1.0, 1.0}).has_value());
  EXPECT_TRUE(BridgeDrag::start(document_, target_, {0, 0}, {3.0, 0.0}).has_value());
}

TEST_F(BridgeDragEdit, TheTensionsFollowTheDrag) {
  CellView view;  // offscreen: no OpenGL, the tensions are still computed for the chart
  ASSERT_FALSE(view.hasOpenGL());
  view.setDocument(&document_);
  ASSERT_EQ(view.evaluation().status, PoseEvaluation::Status::Feasible);
  const std::vector<double> before = view.evaluation().tension;
  QSignalSpy evaluations(&view, &CellView::evaluationChanged);

  auto drag = BridgeDrag::start(document_, target_, {0, 0}, {10, 0});
  ASSERT_TRUE(drag.has_value());
  drag->moveTo({10, 0});
  EXPECT_EQ(evaluations.count(), 1);
  drag->moveTo({20, 0});
  EXPECT_EQ(evaluations.count(), 2);
  EXPECT_DOUBLE_EQ(view.shownParameters()[0], 5.0);
  ASSERT_EQ(view.evaluation().status, PoseEvaluation::Status::Feasible);
  const std::vector<double>& after = view.evaluation().tension;
  ASSERT_EQ(after.size(), before.size());
  // Moving base-1 inwards by 2 m changes the tensions of its two cables.
  EXPECT_GT(std::abs(after[0] - before[0]), 1.0);
  EXPECT_GT(std::abs(after[1] - before[1]), 1.0);
}

}  // namespace
}  // namespace cablecell::widgets
