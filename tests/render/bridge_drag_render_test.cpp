// SPDX-License-Identifier: GPL-3.0-or-later
// Dragging in the drawn view (Xvfb, Mesa): a press on a base and a drag along its bridge's image
// move r of its parameter, as one undo step, and the base's pixels move with it; a movable
// crane drags along its rails the same way; the time per drag update is reported.
#include "view_render_test.hpp"

#include "paper_cell.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/view/cell_view.hpp"
#include "widgets/view/scene.hpp"
#include "widgets/view/vtk_opengl_widget.hpp"

#include <QMouseEvent>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace cablecell::widgets {
namespace {

using model::Vec3;
using testing::color_distance;

class BridgeDragRender : public testing::ViewRenderTest {
 protected:
  // Centre of a base's box as the scene draws it (reference point + half its exit point span, lifted).
  Vec3 base_centre(std::size_t base) const {
    const auto& cell = document_.cell();
    double lo = 0, hi = 0;
    for (const auto& e : cell.bases[base].exit_points) {
      lo = std::min(lo, e.offset.x());
      hi = std::max(hi, e.offset.x());
    }
    return base_reference_point(cell, base, document_.parameterValues()) + 0.5 * (lo + hi) * Vec3::UnitX() +
           Vec3(0, 0, 0.25);
  }

  // What a press there would drag (a base's box or one of its exit points drags the base).
  ElementRef dragged_by_press(const QPointF& at) {
    const auto target =
        bridge_drag_target(document_.cell(), view_.pickAt(at.toPoint()), document_.parameterValues());
    return target ? target->element : ElementRef{};
  }

  // Sum of colour differences over a (2 r + 1)² neighbourhood of a widget position.
  static int change_around(const QImage& before, const QImage& after, const QPointF& at, int radius = 3) {
    const double ratio = before.devicePixelRatio();
    const int cx = static_cast<int>(std::lround(at.x() * ratio)),
              cy = static_cast<int>(std::lround(at.y() * ratio));
    int total = 0;
    for (int dy = -radius; dy <= radius; ++dy) {
      for (int dx = -radius; dx <= radius; ++dx) {
        const int x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= before.width() || y >= before.height()) continue;
        total += color_distance(before.pixel(x, y), after.pixel(x, y));
      }
    }
    return total;
  }
};

TEST_F(BridgeDragRender, DraggingABaseMovesItsParameterAndItsPixels) {
  open(testing::paper_cell());
  const Vec3 old_centre = base_centre(0);
  const auto press = view_.widgetPosition(old_centre);
  ASSERT_TRUE(press.has_value());
  ASSERT_EQ(dragged_by_press(*press), (ElementRef{ElementKind::Base, "base-1"}));
  // Two metres inwards along the bridge, as the screen shows them.
  const auto ahead = view_.widgetPosition(old_centre + 2.0 * Vec3::UnitX());
  ASSERT_TRUE(ahead.has_value());
  const QImage before = view_.grabImage();
  const auto colors_before = view_.scene().cableColors();

  send(QEvent::MouseButtonPress, *press, Qt::LeftButton, Qt::LeftButton);
  ASSERT_TRUE(view_.bridgeDrag().has_value());
  constexpr int kSteps = 20;
  double total_ms = 0, worst_ms = 0;
  for (int step = 1; step <= kSteps; ++step) {
    const QPointF at = *press + (*ahead - *press) * (static_cast<double>(step) / kSteps);
    send(QEvent::MouseMove, at, Qt::NoButton, Qt::LeftButton);
    total_ms += view_.lastDragUpdateMilliseconds();
    worst_ms = std::max(worst_ms, view_.lastDragUpdateMilliseconds());
  }
  send(QEvent::MouseButtonRelease, *ahead, Qt::LeftButton, Qt::NoButton);
  EXPECT_FALSE(view_.bridgeDrag().has_value());
  std::cout << "drag update (edit + tensions + scene), paper cell: mean " << total_ms / kSteps
            << " ms, worst " << worst_ms << " ms over " << kSteps << " moves\n";
  RecordProperty("drag_update_mean_ms", std::to_string(total_ms / kSteps));

  // The drag ends about two metres inwards: the point grabbed on the box's surface (not its
  // centre, whose image the mouse followed) stays under the cursor.
  EXPECT_NEAR(document_.cell().parameters[0].initial, 5.0, 0.2);
  EXPECT_EQ(document_.undoStack()->count(), 1);
  EXPECT_NE(view_.scene().cableColors(), colors_before);

  const QImage after = view_.grabImage();
  const auto new_position = view_.widgetPosition(base_centre(0));
  ASSERT_TRUE(new_position.has_value());
  EXPECT_GT(change_around(before, after, *new_position), 300) << "the base arrived";
  EXPECT_GT(change_around(before, after, *press), 300) << "the base left";
  EXPECT_EQ(dragged_by_press(*new_position), (ElementRef{ElementKind::Base, "base-1"}));

  document_.undoStack()->undo();
  EXPECT_DOUBLE_EQ(document_.cell().parameters[0].initial, 3.0);
  const QImage undone = view_.grabImage();
  EXPECT_LT(change_around(before, undone, *press), 60) << "undo puts the base back";
}

TEST_F(BridgeDragRender, TheGrabbedPointStaysUnderTheCursorAlongALongDrag) {
  open(testing::paper_cell());
  const Vec3 centre = base_centre(0);
  const auto press = view_.widgetPosition(centre);
  const auto far = view_.widgetPosition(centre + 4.5 * Vec3::UnitX());
  ASSERT_TRUE(press && far);
  // What the linearisation at the press would have given, for the report below.
  const Vec3 reference = base_reference_point(document_.cell(), 0, document_.parameterValues());
  const QPointF screen_per_metre =
      *view_.widgetPosition(reference + Vec3::UnitX()) - *view_.widgetPosition(reference);

  send(QEvent::MouseButtonPress, *press, Qt::LeftButton, Qt::LeftButton);
  ASSERT_TRUE(view_.bridgeDrag().has_value());
  ASSERT_TRUE(view_.bridgeDrag()->grabPoint().has_value());
  const Vec3 grab = *view_.bridgeDrag()->grabPoint();
  const double start = document_.cell().parameters[0].initial;
  double worst_px = 0;
  constexpr int kSteps = 15;
  for (int step = 1; step <= kSteps; ++step) {
    const QPointF at = *press + (*far - *press) * (static_cast<double>(step) / kSteps);
    send(QEvent::MouseMove, at, Qt::NoButton, Qt::LeftButton);
    // Base 1's drive is s = r1: the grabbed point travelled r1 - start along x.
    const auto shown =
        view_.widgetPosition(grab + (document_.cell().parameters[0].initial - start) * Vec3::UnitX());
    ASSERT_TRUE(shown.has_value());
    worst_px = std::max(worst_px, std::hypot(shown->x() - at.x(), shown->y() - at.y()));
  }
  send(QEvent::MouseButtonRelease, *far, Qt::LeftButton, Qt::NoButton);
  const double linearised = start + parameter_change(*far - *press, screen_per_metre, 1.0);
  std::cout << "4.5 m drag: r1 " << document_.cell().parameters[0].initial
            << " m (the linearisation at the press: " << linearised << " m); grabbed point at most "
            << worst_px << " px from the cursor\n";
  EXPECT_LT(worst_px, 0.5);
  EXPECT_EQ(document_.undoStack()->count(), 1);
}

TEST_F(BridgeDragRender, AClickOnABaseWithoutMotionSelectsIt) {
  open(testing::paper_cell());
  const auto press = view_.widgetPosition(base_centre(3));
  ASSERT_TRUE(press.has_value());
  ElementRef picked;
  QObject::connect(&view_, &CellView::elementPicked, [&](const ElementRef& ref) { picked = ref; });
  send(QEvent::MouseButtonPress, *press, Qt::LeftButton, Qt::LeftButton);
  send(QEvent::MouseButtonRelease, *press, Qt::LeftButton, Qt::NoButton);
  EXPECT_EQ(picked, view_.pickAt(press->toPoint()));
  EXPECT_EQ(dragged_by_press(*press), (ElementRef{ElementKind::Base, "base-4"}));
  EXPECT_EQ(document_.undoStack()->count(), 0);
}

TEST_F(BridgeDragRender, AMovableCraneDragsAlongItsRailsWithinItsStops) {
  open(testing::paper_cell(true));
  // The middle of crane A's bridge, between its two bases.
  const Vec3 middle = bridge_start(document_.cell(), 0, document_.parameterValues()) + 11.0 * Vec3::UnitX() +
                      Vec3(0, 0, 0.35);
  const auto press = view_.widgetPosition(middle);
  ASSERT_TRUE(press.has_value());
  ASSERT_EQ(view_.pickAt(press->toPoint()), (ElementRef{ElementKind::Crane, "crane-a"}));
  const auto far = view_.widgetPosition(middle + 10.0 * Vec3::UnitY());
  ASSERT_TRUE(far.has_value());

  send(QEvent::MouseButtonPress, *press, Qt::LeftButton, Qt::LeftButton);
  ASSERT_TRUE(view_.bridgeDrag().has_value());
  send(QEvent::MouseMove, *far, Qt::NoButton, Qt::LeftButton);
  send(QEvent::MouseButtonRelease, *far, Qt::LeftButton, Qt::NoButton);
  // Ten metres asked, the rail's end stop at 2 m holds.
  EXPECT_DOUBLE_EQ(document_.cell().parameters[4].initial, 2.0);
  EXPECT_EQ(document_.undoStack()->count(), 1);
  EXPECT_NEAR(view_.shownParameters()[4], 2.0, 1e-12);
}

}  // namespace
}  // namespace cablecell::widgets
