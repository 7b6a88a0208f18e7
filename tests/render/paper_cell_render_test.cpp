// SPDX-License-Identifier: GPL-3.0-or-later
// The paper cell drawn for real (Xvfb, Mesa): the platform and the cables are where the
// geometry says, the bounds overlay appears on the bridges, the picture matches the baseline,
// and clicking a cable selects it in the tree.
#include "render_app.hpp"

#include "cablecell/compute/bounds.hpp"
#include "cablecell/compute/rotation.hpp"
#include "paper_cell.hpp"
#include "paper_window.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/main_window/main_window.hpp"
#include "widgets/tree/cell_tree.hpp"
#include "widgets/view/cell_view.hpp"
#include "widgets/view/vtk_opengl_widget.hpp"

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QMouseEvent>
#include <QTest>

namespace cablecell::widgets {
namespace {

using testing::color_distance;

constexpr QRgb kBackground = qRgb(237, 240, 245);  // CellScene's background, 0.93/0.94/0.96

class PaperCellRender : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(QGuiApplication::platformName(), "xcb");
    QString reason;
    ASSERT_TRUE(VtkOpenGLWidget::openGLAvailable(&reason)) << reason.toStdString();
    document_.reset(testing::paper_cell(), {});
    view_.setDocument(&document_);
    view_.resize(800, 600);
    view_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view_));
    ASSERT_TRUE(view_.hasOpenGL());
    image_ = view_.grabImage();
    ASSERT_FALSE(image_.isNull());
    ASSERT_TRUE(view_.glWidget()->ready());
  }

  // The colour at a world point, and whether any pixel in a (2r+1)² neighbourhood is close to `want`.
  bool near_color(const model::Vec3& world, QRgb want, int tolerance, int radius = 2) const {
    const auto p = view_.widgetPosition(world);
    if (!p) return false;
    const double ratio = image_.devicePixelRatio();
    const int cx = static_cast<int>(std::lround(p->x() * ratio));
    const int cy = static_cast<int>(std::lround(p->y() * ratio));
    for (int dy = -radius; dy <= radius; ++dy) {
      for (int dx = -radius; dx <= radius; ++dx) {
        const int x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= image_.width() || y >= image_.height()) continue;
        if (color_distance(image_.pixel(x, y), want) <= tolerance) return true;
      }
    }
    return false;
  }

  bool differs_from_background(const model::Vec3& world, int radius = 2) const {
    const auto p = view_.widgetPosition(world);
    if (!p) return false;
    const double ratio = image_.devicePixelRatio();
    const int cx = static_cast<int>(std::lround(p->x() * ratio));
    const int cy = static_cast<int>(std::lround(p->y() * ratio));
    for (int dy = -radius; dy <= radius; ++dy) {
      for (int dx = -radius; dx <= radius; ++dx) {
        const int x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= image_.width() || y >= image_.height()) continue;
        if (color_distance(image_.pixel(x, y), kBackground) > 90) return true;
      }
    }
    return false;
  }

  CellDocument document_;
  CellView view_;
  QImage image_;
};

TEST_F(PaperCellRender, PlatformAndCablesAreWhereExpected) {
  EXPECT_EQ(image_.width(), static_cast<int>(std::lround(800 * image_.devicePixelRatio())));
  // From above nothing hides the platform or the cables' middles (in the iso view a base on
  // the near bridge passes in front of the platform).
  view_.setCameraView(CameraView::Top);
  image_ = view_.grabImage();
  // A corner is background (the picture is opaque: alpha 255).
  EXPECT_LE(color_distance(image_.pixel(3, image_.height() / 2), kBackground), 30);
  EXPECT_EQ(qAlpha(image_.pixel(3, 3)), 255);

  // Seen from above, the platform's cube centre shows the platform's orange (lit: any shade).
  const compute::Pose pose = document_.pose();
  const model::Vec3 cube_center =
      pose.position + compute::rotation_matrix(pose.angles) * model::Vec3(0, 0, 1);
  const auto p = view_.widgetPosition(cube_center);
  ASSERT_TRUE(p);
  const QRgb platform = image_.pixel(static_cast<int>(p->x()), static_cast<int>(p->y()));
  EXPECT_GT(qRed(platform), qBlue(platform) + 60) << std::hex << platform;
  EXPECT_GT(qRed(platform), 150) << std::hex << platform;
  // Far from the platform, no orange: the building's far corner above the floor.
  const model::Vec3 empty(-10.0, 5.0, 3.0);
  EXPECT_FALSE(near_color(empty, platform, 40, 1));

  // Every cable is drawn along its chord: its quarter points are not background and carry the
  // cable's tension colour (not grey, not red at this feasible pose).
  ASSERT_EQ(view_.evaluation().status, PoseEvaluation::Status::Feasible);
  const auto& colors = view_.scene().cableColors();
  ASSERT_EQ(colors.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    const model::Vec3 mid = view_.scene().cableMidpoint(i);
    EXPECT_TRUE(differs_from_background(mid)) << "cable " << i + 1;
    const QRgb want = qRgb(static_cast<int>(colors[i][0] * 255), static_cast<int>(colors[i][1] * 255),
                           static_cast<int>(colors[i][2] * 255));
    EXPECT_TRUE(near_color(mid, want, 150)) << "cable " << i + 1 << " colour " << std::hex << want;
  }
}

TEST_F(PaperCellRender, BoundsOverlayOnTheBridges) {
  compute::BoundsResult bounds;
  bounds.status = compute::BoundsStatus::Certified;
  bounds.lower = compute::ParameterVector::Constant(4, 1.0);
  bounds.upper = compute::ParameterVector::Constant(4, 6.0);
  document_.setBounds(bounds, document_.revision());
  ASSERT_TRUE(view_.scene().hasBounds());
  image_ = view_.grabImage();
  // Base 1 travels from x = -11 + r1 on the bridge at y = -8: the interval's middle, r1 = 3.5,
  // sits 0.75 m above the bridge start's line.
  const model::Vec3 middle(-11.0 + 3.5, -8.0, 6.3 + 0.75);
  EXPECT_TRUE(near_color(middle, qRgb(25, 190, 64), 120)) << "green interval on crane A";
  // An edit makes the bounds stale: drawn grey.
  ASSERT_TRUE(document_.setProperty({ElementKind::Platform, {}}, "mass", 2100.0));
  image_ = view_.grabImage();
  EXPECT_FALSE(near_color(middle, qRgb(25, 190, 64), 60, 1));
  EXPECT_TRUE(near_color(middle, qRgb(153, 153, 153), 120));
}

TEST_F(PaperCellRender, MatchesTheBaseline) {
  const QString baseline = QStringLiteral(CABLECELL_SOURCE_DIR "/tests/render/baselines/paper_cell_iso.png");
  if (!qEnvironmentVariableIsEmpty("CABLECELL_UPDATE_BASELINES")) {
    ASSERT_TRUE(image_.save(baseline));
    GTEST_SKIP() << "baseline written to " << baseline.toStdString();
  }
  QImage expected(baseline);
  ASSERT_FALSE(expected.isNull()) << "missing " << baseline.toStdString()
                                  << " (run with CABLECELL_UPDATE_BASELINES=1 to make it)";
  const QImage actual = image_.convertToFormat(QImage::Format_RGB32);
  expected = expected.convertToFormat(QImage::Format_RGB32);
  ASSERT_EQ(actual.size(), expected.size());
  long long different = 0;
  for (int y = 0; y < actual.height(); ++y) {
    for (int x = 0; x < actual.width(); ++x) {
      if (color_distance(actual.pixel(x, y), expected.pixel(x, y)) > 48) ++different;
    }
  }
  const double fraction = static_cast<double>(different) / (actual.width() * actual.height());
  if (fraction > 0.01) {
    const QString out = QDir::current().filePath(QStringLiteral("paper_cell_iso.actual.png"));
    actual.save(out);
    FAIL() << fraction * 100 << "% of the pixels differ from " << baseline.toStdString()
           << "; picture written to " << out.toStdString();
  }
  EXPECT_LE(fraction, 0.01);
}

TEST(PaperCellPicking, ClickingACableSelectsItInTheTree) {
  MainWindow window;
  testing::show_paper_window(window);
  CellView* view = window.view();
  ASSERT_TRUE(view->hasOpenGL());
  view->grabImage();  // renders once so the camera and the actors are in place
  for (std::size_t cable : {2u, 6u}) {
    const auto at = view->widgetPosition(view->scene().cableMidpoint(cable));
    ASSERT_TRUE(at);
    QTest::mouseClick(view->glWidget(), Qt::LeftButton, {}, at->toPoint());
    const std::string id = "cable-" + std::to_string(cable + 1);
    EXPECT_EQ(window.tree()->selectedElement(), (ElementRef{ElementKind::Cable, id}));
    EXPECT_EQ(view->scene().selection(), (ElementRef{ElementKind::Cable, id}));
  }
  // And the reverse: the tree's selection is highlighted in the view.
  window.tree()->selectElement({ElementKind::Platform, {}});
  EXPECT_EQ(view->scene().selection(), (ElementRef{ElementKind::Platform, {}}));
  // A move with no button held between press and release, as the window system sends when
  // another window is mapped under the pointer (parallel tests on one Xvfb), keeps the click a
  // click on the same spot: the camera does not turn.
  const auto cable = view->widgetPosition(view->scene().cableMidpoint(2));
  ASSERT_TRUE(cable);
  QTest::mousePress(view->glWidget(), Qt::LeftButton, {}, cable->toPoint());
  const QPointF away = cable->toPoint() + QPointF(120, 80);
  QMouseEvent hover(QEvent::MouseMove, away, view->glWidget()->mapToGlobal(away), Qt::NoButton, Qt::NoButton,
                    Qt::NoModifier);
  QApplication::sendEvent(view->glWidget(), &hover);
  QTest::mouseRelease(view->glWidget(), Qt::LeftButton, {}, cable->toPoint());
  EXPECT_EQ(window.tree()->selectedElement(), (ElementRef{ElementKind::Cable, "cable-3"}));
  // Clicking on empty floor clears the selection. The floor between the workspace box and the
  // near corner is far from every pickable line: near the corner itself the building's nearest
  // vertical edge passes in front of the floor, within the picker's tolerance in a small view.
  const auto floor = view->widgetPosition(model::Vec3(7.0, -4.5, -0.1));
  ASSERT_TRUE(floor);
  ASSERT_TRUE(view->glWidget()->rect().contains(floor->toPoint()));
  QTest::mouseClick(view->glWidget(), Qt::LeftButton, {}, floor->toPoint());
  EXPECT_FALSE(window.tree()->selectedElement().valid())
      << describe(window.tree()->selectedElement()).toStdString();
}

}  // namespace
}  // namespace cablecell::widgets
