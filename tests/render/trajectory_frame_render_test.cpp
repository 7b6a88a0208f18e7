// SPDX-License-Identifier: GPL-3.0-or-later
// One animation frame drawn for real (Xvfb, Mesa): after seeking the timeline, the platform is
// drawn at the trajectory's pose, the bases at the mode's r (not the cell's), the cables between
// them in their tension colours; switching mode moves the bases; the 3D view's screenshot export
// holds the same picture. Also measures the frame time of playback (printed, not asserted).
#include "render_app.hpp"

#include "cablecell/compute/rotation.hpp"
#include "paper_analysis.hpp"
#include "paper_cell.hpp"
#include "widgets/analysis/playback.hpp"
#include "widgets/analysis/trajectory_analysis.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/main_window/main_window.hpp"
#include "widgets/view/cell_view.hpp"
#include "widgets/view/scene.hpp"

#include <QDockWidget>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTest>

#include <iostream>

namespace cablecell::widgets {
namespace {

using testing::color_distance;

using testing::paper_analysis;

class TrajectoryFrameRender : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(QGuiApplication::platformName(), "xcb");
    ASSERT_TRUE(paper_analysis()->study.complete()) << paper_analysis()->study.message;
    window_.askSaveChanges = [] { return QMessageBox::Discard; };
    window_.document()->reset(testing::paper_cell(), {});
    // The view alone in the window: bigger pixels per metre for the checks.
    for (QDockWidget* dock : window_.findChildren<QDockWidget*>()) dock->hide();
    window_.resize(1200, 900);
    window_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window_));
    view_ = window_.view();
    ASSERT_TRUE(view_->hasOpenGL());
    CellDocument* doc = window_.document();
    doc->setTrajectoryAnalysis(paper_analysis(), doc->revision());
    ASSERT_EQ(window_.playback()->analysis(), paper_analysis().get());
    view_->setCameraView(CameraView::Top);
    view_->grabImage();
  }
  void TearDown() override { window_.close(); }

  std::optional<QPoint> pixel_of(const model::Vec3& world) const {
    const auto p = view_->widgetPosition(world);
    if (!p) return std::nullopt;
    const double ratio = image_.devicePixelRatio();
    return QPoint(static_cast<int>(std::lround(p->x() * ratio)),
                  static_cast<int>(std::lround(p->y() * ratio)));
  }
  QRgb color_at(const model::Vec3& world) const {
    const auto p = pixel_of(world);
    return p && image_.rect().contains(*p) ? image_.pixel(*p) : qRgb(0, 0, 0);
  }
  bool near_color(const model::Vec3& world, QRgb want, int tolerance, int radius = 2) const {
    const auto p = pixel_of(world);
    if (!p) return false;
    for (int dy = -radius; dy <= radius; ++dy) {
      for (int dx = -radius; dx <= radius; ++dx) {
        const QPoint q(p->x() + dx, p->y() + dy);
        if (image_.rect().contains(q) && color_distance(image_.pixel(q), want) <= tolerance) return true;
      }
    }
    return false;
  }
  static bool orange(QRgb c) { return qRed(c) > 150 && qRed(c) > qBlue(c) + 60; }
  static bool base_blue(QRgb c) { return qBlue(c) > 120 && qBlue(c) > qRed(c) + 50; }

  // A point on the top face of base 1's box, just inside its -x end and off the bridge beam.
  model::Vec3 base1_probe(const compute::ParameterVector& r) const {
    const model::Vec3 reference = base_reference_point(window_.document()->cell(), 0, r);
    return reference + model::Vec3(-0.15, 0.28, 0.45);
  }

  MainWindow window_;
  CellView* view_ = nullptr;
  QImage image_;
};

TEST_F(TrajectoryFrameRender, PlatformBasesAndCablesFollowTheFrame) {
  const TrajectoryAnalysis& a = *paper_analysis();
  const model::Cell& cell = window_.document()->cell();
  Playback* playback = window_.playback();
  playback->setMode(Strategy::FixedAtRMin);
  playback->seek(a.duration());  // X4 = (4, 3, 0.5), far from the pose the cell opens at
  image_ = view_->grabImage();
  ASSERT_FALSE(image_.isNull());
  const PlaybackFrame frame = playback->frame();
  ASSERT_EQ(frame.sample, a.sample_count() - 1);
  ASSERT_TRUE(frame.feasible);

  // The platform at the frame's pose, not at the document's: a point of its top face off the
  // workspace grid's dots (X4 is a corner of the position box).
  const auto cube_center = [](const compute::Pose& pose) {
    return pose.position + compute::rotation_matrix(pose.angles) * model::Vec3(0.5, -0.5, 2.0);
  };
  EXPECT_TRUE(orange(color_at(cube_center(frame.pose)))) << std::hex << color_at(cube_center(frame.pose));
  const compute::Pose edited = window_.document()->pose();
  ASSERT_GT((edited.position - frame.pose.position).norm(), 4.0);
  EXPECT_FALSE(near_color(cube_center(edited), color_at(cube_center(frame.pose)), 40, 1));

  // Base 1 at r_min (2.69 m), not at the cell's r1 = 3 m: its box starts 0.3 m before the
  // reference point, so the probe 0.15 m before it is inside only at r_min.
  const compute::ParameterVector document_r = window_.document()->parameterValues();
  ASSERT_GT(document_r[0] - a.study.bounds.lower[0], 0.2);
  EXPECT_TRUE(base_blue(color_at(base1_probe(frame.r)))) << std::hex << color_at(base1_probe(frame.r));

  // Every cable runs from its exit point at the frame's r to its anchor at the frame's pose,
  // in the colour of its tension at that sample (not grey: computed).
  const auto& colors = view_->scene().cableColors();
  ASSERT_EQ(colors.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    const std::size_t base = i / 2, exit = i % 2;
    const model::Vec3 expected_mid = 0.5 * (exit_point_world(cell, base, exit, frame.r) +
                                            anchor_world(cell.platform.anchors[i], frame.pose));
    EXPECT_LT((view_->scene().cableMidpoint(i) - expected_mid).norm(), 1e-9) << "cable " << i + 1;
    EXPECT_GT(std::abs(colors[i][0] - kNotComputedColor[0]) + std::abs(colors[i][2] - kNotComputedColor[2]),
              0.05);
    const QRgb want = qRgb(static_cast<int>(colors[i][0] * 255), static_cast<int>(colors[i][1] * 255),
                           static_cast<int>(colors[i][2] * 255));
    EXPECT_TRUE(near_color(expected_mid, want, 150)) << "cable " << i + 1 << " colour " << std::hex << want;
  }
  EXPECT_NEAR(view_->evaluation().tension[4], a.study.at_r_min.samples.back().tension[4], 1e-9);

  // Switching to r_opt during playback moves base 1 to 3.41 m: the r_min probe is floor now.
  const QRgb at_r_min = color_at(base1_probe(frame.r));
  playback->play();
  playback->setMode(Strategy::FixedAtROpt);
  playback->pause();
  playback->seek(a.duration());
  image_ = view_->grabImage();
  EXPECT_FALSE(base_blue(color_at(base1_probe(a.study.bounds.lower)))) << std::hex << at_r_min;
  EXPECT_TRUE(base_blue(color_at(base1_probe(a.study.offline.r_opt))));
  // The cell was not edited along the way.
  EXPECT_EQ(window_.document()->parameterValues(), document_r);
  EXPECT_FALSE(window_.document()->isModified());
}

TEST_F(TrajectoryFrameRender, ScreenshotExportHoldsTheFrame) {
  Playback* playback = window_.playback();
  playback->seek(20.0);
  image_ = view_->grabImage();
  QTemporaryDir dir;
  const QString path = dir.filePath("view.png");
  QString error;
  ASSERT_TRUE(window_.saveViewScreenshot(path, &error)) << error.toStdString();
  const QImage saved(path);
  ASSERT_FALSE(saved.isNull());
  EXPECT_EQ(saved.size(), image_.size());
  const compute::Pose pose = playback->frame().pose;
  const auto p = pixel_of(pose.position + compute::rotation_matrix(pose.angles) * model::Vec3(0, 0, 1));
  ASSERT_TRUE(p);
  EXPECT_TRUE(orange(saved.pixel(*p))) << std::hex << saved.pixel(*p);
  EXPECT_LE(color_distance(saved.pixel(*p), image_.pixel(*p)), 12);
}

TEST_F(TrajectoryFrameRender, PlaybackFrameTime) {
  Playback* playback = window_.playback();
  playback->setMode(Strategy::Online);
  playback->seek(0.0);
  view_->setCameraView(CameraView::Iso);
  view_->grabImage();
  // 60 frames at x1 and 60 Hz, each drawn (repaint renders now): the whole cost of a frame.
  const int frames = 60;
  double update_ms = 0;
  QElapsedTimer clock;
  clock.start();
  for (int i = 0; i < frames; ++i) {
    playback->advance(1.0 / 60.0);
    update_ms += view_->lastUpdateMilliseconds();
    view_->glWidget()->repaint();
  }
  const double total_ms = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
  // The same number of draws of a still picture: what the GL (llvmpipe here) costs anyway.
  clock.restart();
  for (int i = 0; i < frames / 4; ++i) view_->glWidget()->repaint();
  const double still_ms = static_cast<double>(clock.nsecsElapsed()) * 1e-6 / (frames / 4);
  std::cout << "still picture: " << still_ms << " ms per draw\n";
  RecordProperty("still_draw_ms", std::to_string(still_ms));
  EXPECT_NEAR(playback->time(), frames / 60.0, 1e-9);
  EXPECT_EQ(view_->shownParameters(), playback->frame().r);
  std::cout << "playback: " << total_ms / frames << " ms per drawn frame, of which " << update_ms / frames
            << " ms frame lookup + scene update (" << view_->width() << "x" << view_->height() << ")\n";
  RecordProperty("frame_ms", std::to_string(total_ms / frames));
  RecordProperty("scene_update_ms", std::to_string(update_ms / frames));
}

}  // namespace
}  // namespace cablecell::widgets
