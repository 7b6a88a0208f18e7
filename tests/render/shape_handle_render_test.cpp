// SPDX-License-Identifier: GPL-3.0-or-later
// Box handles dragged for real (Xvfb, Mesa): mouse events on the GL widget go through the
// interactor to vtkBoxWidget2, the obstacle's face follows as one undo step, the handle snaps to
// the model on release, a value model::validate refuses is not applied and its reason is
// signalled; the r_opt markers are drawn where the scene says, blue, grey once stale.
#include "view_render_test.hpp"

#include "paper_cell.hpp"
#include "paper_window.hpp"
#include "widgets/analysis/trajectory_analysis.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/main_window/main_window.hpp"
#include "widgets/tree/cell_tree.hpp"
#include "widgets/view/cell_view.hpp"
#include "widgets/view/shape_handle.hpp"
#include "widgets/view/vtk_opengl_widget.hpp"

#include <vtkCamera.h>
#include <vtkInteractorObserver.h>
#include <vtkRenderer.h>

#include <QListWidget>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>

#include <algorithm>
#include <functional>
#include <iostream>
#include <utility>

namespace cablecell::widgets {
namespace {

using model::Vec3;

class ShapeHandleRender : public testing::ViewRenderTest {
 protected:
  // Press at `from`, move in `steps` to `to`, release: a drag as the user makes it.
  void drag(const QPointF& from, const QPointF& to, int steps = 12) {
    send(QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
    move_ms_total_ = move_ms_worst_ = 0;
    for (int step = 1; step <= steps; ++step) {
      send(QEvent::MouseMove, from + (to - from) * (static_cast<double>(step) / steps), Qt::NoButton,
           Qt::LeftButton);
      move_ms_total_ += view_.lastHandleUpdateMilliseconds();
      move_ms_worst_ = std::max(move_ms_worst_, view_.lastHandleUpdateMilliseconds());
    }
    moves_ = steps;
    send(QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  }

  // Whether a pixel in a (2r+1)² neighbourhood of a world point satisfies `test`.
  bool any_pixel_near(const QImage& image, const Vec3& world, const std::function<bool(QRgb)>& test,
                      int radius = 2) const {
    const auto p = view_.widgetPosition(world);
    if (!p) return false;
    const double ratio = image.devicePixelRatio();
    const int cx = static_cast<int>(std::lround(p->x() * ratio)),
              cy = static_cast<int>(std::lround(p->y() * ratio));
    for (int dy = -radius; dy <= radius; ++dy) {
      for (int dx = -radius; dx <= radius; ++dx) {
        const int x = cx + dx, y = cy + dy;
        if (x >= 0 && y >= 0 && x < image.width() && y < image.height() && test(image.pixel(x, y)))
          return true;
      }
    }
    return false;
  }

  // World motion between two widget positions in the view plane through `depth_point`.
  Vec3 view_plane_motion(const Vec3& depth_point, const QPointF& from, const QPointF& to) {
    vtkRenderer* renderer = view_.scene().renderer();
    double display[3];
    vtkInteractorObserver::ComputeWorldToDisplay(renderer, depth_point.x(), depth_point.y(), depth_point.z(),
                                                 display);
    const double ratio = view_.glWidget()->devicePixelRatioF();
    const double height = view_.glWidget()->height() * ratio;
    double a[4], b[4];
    vtkInteractorObserver::ComputeDisplayToWorld(renderer, from.x() * ratio, height - 1 - from.y() * ratio,
                                                 display[2], a);
    vtkInteractorObserver::ComputeDisplayToWorld(renderer, to.x() * ratio, height - 1 - to.y() * ratio,
                                                 display[2], b);
    return Vec3(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
  }

  double move_ms_total_ = 0, move_ms_worst_ = 0;  // handle updates of the last drag()
  int moves_ = 1;
};

model::Cell cell_with_box() {
  model::Cell cell = testing::paper_cell();
  cell.building.obstacles.push_back(
      {"box-1", "Box", model::BoxShape{Vec3(2, -6, 1), Vec3(2, 1, 2), Vec3::Zero()}});
  return cell;
}

const model::BoxShape& box_of(const CellDocument& document) {
  return std::get<model::BoxShape>(document.cell().building.obstacles[0].shape);
}

TEST_F(ShapeHandleRender, DraggingAFaceHandleResizesTheObstacleAsOneUndoStep) {
  open(cell_with_box());
  view_.setSelection({ElementKind::Obstacle, "box-1"});
  ASSERT_TRUE(view_.handleShown());
  ASSERT_FALSE(view_.grabImage().isNull());  // handles sized for this camera
  // The +x face handle sits on the face's centre; drag it one metre further along x.
  const Vec3 face(3, -6, 1);
  const auto press = view_.widgetPosition(face);
  const auto to = view_.widgetPosition(face + Vec3::UnitX());
  ASSERT_TRUE(press && to);
  drag(*press, *to);
  EXPECT_FALSE(view_.handleDrag().has_value());
  std::cout << "handle move (edit + scene rebuild), paper cell and one box: mean " << move_ms_total_ / moves_
            << " ms, worst " << move_ms_worst_ << " ms over " << moves_ << " moves\n";

  // vtkBoxRepresentation moves a face by the mouse motion taken in the view plane at the
  // handle's depth, along the face normal: in this oblique view that is less than the metre
  // whose image the mouse followed.
  const double along_normal = view_plane_motion(face, *press, *to).x();
  EXPECT_GT(along_normal, 0.5);
  EXPECT_NEAR(box_of(document_).size.x(), 2.0 + along_normal, 0.03);
  EXPECT_NEAR(box_of(document_).center.x() - 0.5 * box_of(document_).size.x(), 1.0, 1e-9) << "-x face stays";
  EXPECT_EQ(box_of(document_).size.y(), 1.0);
  EXPECT_EQ(document_.undoStack()->count(), 1);
  // On release the handle is the model's box.
  const HandleBox shown =
      box_from_corners(representation_corners(*view_.handleRepresentation()), model::Mat3::Identity());
  EXPECT_TRUE(shown.center.isApprox(box_of(document_).center, 1e-9));
  EXPECT_TRUE(shown.size.isApprox(box_of(document_).size, 1e-9));

  document_.undoStack()->undo();
  EXPECT_EQ(box_of(document_).size, Vec3(2, 1, 2));
  EXPECT_EQ(box_of(document_).center, Vec3(2, -6, 1));
  EXPECT_TRUE(view_.handleShown()) << "the selection and its handle survive the undo";
}

TEST_F(ShapeHandleRender, ShiftAndTheOtherButtonsKeepTheirCameraMeaningOverTheHandle) {
  open(cell_with_box());
  view_.setSelection({ElementKind::Obstacle, "box-1"});
  ASSERT_TRUE(view_.handleShown());
  ASSERT_FALSE(view_.grabImage().isNull());
  // The centre ball: a plain drag would move the box; Shift + drag pans, the middle button too.
  const auto centre = view_.widgetPosition(Vec3(2, -6, 1));
  ASSERT_TRUE(centre);
  const QPointF away = *centre + QPointF(60, 20);
  double camera_before[3];
  view_.scene().renderer()->GetActiveCamera()->GetPosition(camera_before);
  QWidget* gl = view_.glWidget();
  for (const auto& [button, modifiers] :
       {std::pair{Qt::LeftButton, Qt::ShiftModifier}, std::pair{Qt::MiddleButton, Qt::NoModifier},
        std::pair{Qt::RightButton, Qt::NoModifier}}) {
    QMouseEvent press(QEvent::MouseButtonPress, *centre, gl->mapToGlobal(*centre), button, button, modifiers);
    QApplication::sendEvent(gl, &press);
    QMouseEvent move(QEvent::MouseMove, away, gl->mapToGlobal(away), Qt::NoButton, button, modifiers);
    QApplication::sendEvent(gl, &move);
    QMouseEvent release(QEvent::MouseButtonRelease, away, gl->mapToGlobal(away), button, Qt::NoButton,
                        modifiers);
    QApplication::sendEvent(gl, &release);
  }
  EXPECT_EQ(box_of(document_).center, Vec3(2, -6, 1));
  EXPECT_EQ(box_of(document_).size, Vec3(2, 1, 2));
  EXPECT_EQ(document_.undoStack()->count(), 0);
  double camera_after[3];
  view_.scene().renderer()->GetActiveCamera()->GetPosition(camera_after);
  EXPECT_NE(Vec3(camera_after[0], camera_after[1], camera_after[2]),
            Vec3(camera_before[0], camera_before[1], camera_before[2]))
      << "the camera panned and zoomed";
  // And a plain drag of the same ball moves the box, whole.
  const auto centre_now = view_.widgetPosition(Vec3(2, -6, 1));
  ASSERT_TRUE(centre_now);
  drag(*centre_now, *centre_now + QPointF(40, 0));
  EXPECT_NE(box_of(document_).center, Vec3(2, -6, 1));
  EXPECT_TRUE(box_of(document_).size.isApprox(Vec3(2, 1, 2), 1e-9));
  EXPECT_EQ(document_.undoStack()->count(), 1);
}

TEST_F(ShapeHandleRender, ARefusedWorkspaceHeightIsNotAppliedAndItsReasonIsSignalled) {
  open(testing::paper_cell());
  QSignalSpy refused(&view_, &CellView::editRefused);
  view_.setSelection({ElementKind::Performance, {}});
  ASSERT_TRUE(view_.handleShown());
  ASSERT_FALSE(view_.grabImage().isNull());
  // The top face of the workspace box, dragged up to the roof and beyond.
  const Vec3 top(0, -1, 2.5);
  const auto press = view_.widgetPosition(top);
  const auto to = view_.widgetPosition(top + Vec3(0, 0, 6));
  ASSERT_TRUE(press && to);
  drag(*press, *to, 24);
  const double z_max = document_.cell().performance.z.max;
  EXPECT_GT(z_max, 3.0) << "the face moved while the cell was valid";
  EXPECT_LT(z_max, 6.3) << "the exit points must stay above the platform's highest anchor";
  ASSERT_GE(refused.count(), 1);
  const QString reason = refused.front().at(0).toString();
  EXPECT_TRUE(reason.contains(QStringLiteral("exit point must be above the highest platform position")))
      << reason.toStdString();
  EXPECT_EQ(document_.undoStack()->count(), 1);
  document_.undoStack()->undo();
  EXPECT_DOUBLE_EQ(document_.cell().performance.z.max, 2.5);
}

TEST(ShapeHandleWindow, SelectingInTheTreeShowsTheHandleAndARefusalReachesTheLog) {
  MainWindow window;
  testing::show_paper_window(window);
  CellView* view = window.view();
  ASSERT_TRUE(view->hasOpenGL());
  window.tree()->selectElement({ElementKind::Performance, {}});
  ASSERT_TRUE(view->handleShown());
  ASSERT_FALSE(view->grabImage().isNull());
  const Vec3 top(0, -1, 2.5);
  const auto press = view->widgetPosition(top);
  const auto to = view->widgetPosition(top + Vec3(0, 0, 6));
  ASSERT_TRUE(press && to);
  QWidget* gl = view->glWidget();
  const auto send = [gl](QEvent::Type type, const QPointF& at, Qt::MouseButton button,
                         Qt::MouseButtons buttons) {
    QMouseEvent event(type, at, gl->mapToGlobal(at), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(gl, &event);
  };
  send(QEvent::MouseButtonPress, *press, Qt::LeftButton, Qt::LeftButton);
  double total_ms = 0, worst_ms = 0;
  for (int step = 1; step <= 24; ++step) {
    send(QEvent::MouseMove, *press + (*to - *press) * (step / 24.0), Qt::NoButton, Qt::LeftButton);
    total_ms += view->lastHandleUpdateMilliseconds();
    worst_ms = std::max(worst_ms, view->lastHandleUpdateMilliseconds());
  }
  send(QEvent::MouseButtonRelease, *to, Qt::LeftButton, Qt::NoButton);
  std::cout << "handle move in the main window (edit, view, tree, properties): mean " << total_ms / 24
            << " ms, worst " << worst_ms << " ms over 24 moves\n";
  EXPECT_GT(window.document()->cell().performance.z.max, 3.0);
  EXPECT_LT(window.document()->cell().performance.z.max, 6.3);
  EXPECT_EQ(window.document()->undoStack()->count(), 1);
  // The tree kept the selection through the rebuilds of the drag, and the log names the rule.
  EXPECT_EQ(window.tree()->selectedElement(), (ElementRef{ElementKind::Performance, {}}));
  int refusals = 0;
  for (int row = 0; row < window.logList()->count(); ++row) {
    const QString line = window.logList()->item(row)->text();
    if (line.contains(QStringLiteral("  Refused: ")) &&
        line.contains(QStringLiteral("exit point must be above the highest platform position")))
      ++refusals;
  }
  EXPECT_EQ(refusals, 1) << "once per drag";
}

TEST_F(ShapeHandleRender, TheROptMarkersAreDrawnOnTheBridgesBlueThenGreyWhenStale) {
  open(testing::paper_cell());
  auto analysis = std::make_shared<TrajectoryAnalysis>();
  analysis->study.offline.ok = true;
  analysis->study.offline.r_opt = compute::ParameterVector(4);
  analysis->study.offline.r_opt << 6.5, 5.0, 4.0, 7.25;
  document_.setTrajectoryAnalysis(std::shared_ptr<const TrajectoryAnalysis>(analysis), document_.revision());
  const auto& markers = view_.scene().optimumMarkers();
  ASSERT_EQ(markers.size(), 4u);
  // Base 1's marker: r1 = 6.5 m from crane A's bridge start, above the bridge.
  const Vec3 expected(-11 + 6.5, -8, 6.3 + kBoundsLift);
  EXPECT_TRUE(markers[0].isApprox(expected));
  const auto blue = [](QRgb c) { return qBlue(c) > qRed(c) + 70 && qBlue(c) > qGreen(c) + 20; };
  const auto grey = [](QRgb c) {
    return std::abs(qRed(c) - qBlue(c)) < 30 && std::abs(qGreen(c) - qBlue(c)) < 30 && qRed(c) > 120 &&
           qRed(c) < 225;
  };
  QImage image = view_.grabImage();
  for (std::size_t k = 0; k < markers.size(); ++k)
    EXPECT_TRUE(any_pixel_near(image, markers[k], blue)) << "r_opt marker " << k + 1;
  // One metre beside it along the bridge there is no marker.
  EXPECT_FALSE(any_pixel_near(image, expected + Vec3(1.0, 0, 0), blue));

  ASSERT_TRUE(document_.setProperty({ElementKind::Platform, {}}, "mass", 2100.0));
  image = view_.grabImage();
  EXPECT_FALSE(any_pixel_near(image, markers[0], blue));
  EXPECT_TRUE(any_pixel_near(image, markers[0], grey)) << "stale: grey";
}

}  // namespace
}  // namespace cablecell::widgets
