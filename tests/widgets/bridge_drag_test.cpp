// Dragging a base along its bridge or a crane along its rails, without OpenGL: which parameter
// a press drives and within which limits, the mapping of a screen displacement to a change of r,
// a whole drag as one undo step that undo reverts, and the tensions following the drag.
#include "qt_test_app.hpp"

#include "paper_cell.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/view/bridge_drag.hpp"
#include "widgets/view/cell_view.hpp"

#include <QSignalSpy>

namespace cablecell::widgets {
namespace {

compute::ParameterVector initial_r(const model::Cell& cell) {
  compute::ParameterVector r(static_cast<Eigen::Index>(cell.parameters.size()));
  for (std::size_t k = 0; k < cell.parameters.size(); ++k)
    r[static_cast<Eigen::Index>(k)] = cell.parameters[k].initial;
  return r;
}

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
