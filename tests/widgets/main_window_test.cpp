// SPDX-License-Identifier: GPL-3.0-or-later
// Without OpenGL (QT_QPA_PLATFORM=offscreen) the 3D view shows a message in its place and the
// rest of the designer works: tree, property editor, pose panel, tension chart, title, saving.
#include "qt_test_app.hpp"

#include "cablecell/analysis/jobs.hpp"
#include "cablecell/analysis/pose_evaluation.hpp"
#include "cablecell/analysis/workcell.hpp"
#include "paper_cell.hpp"
#include "widgets/charts/tension_chart.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/document/pose_evaluation.hpp"
#include "widgets/jobs/job_runner.hpp"
#include "widgets/main_window/main_window.hpp"
#include "widgets/pose/pose_panel.hpp"
#include "widgets/properties/property_editor.hpp"
#include "widgets/tree/cell_tree.hpp"
#include "widgets/view/cell_view.hpp"
#include "widgets/view/vtk_opengl_widget.hpp"

#include <QBarSet>
#include <QChart>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

namespace cablecell::widgets {
namespace {

TEST(CellView, FallsBackToAMessageWithoutOpenGL) {
  ASSERT_EQ(QGuiApplication::platformName(), "offscreen");
  QString reason;
  EXPECT_FALSE(VtkOpenGLWidget::openGLAvailable(&reason));
  EXPECT_TRUE(reason.contains("offscreen")) << reason.toStdString();
  CellDocument doc;
  doc.reset(testing::paper_cell(), {});
  CellView view;
  view.setDocument(&doc);
  view.resize(400, 300);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  EXPECT_FALSE(view.hasOpenGL());
  auto* message = view.findChild<QLabel*>("noOpenGLMessage");
  ASSERT_NE(message, nullptr);
  EXPECT_TRUE(message->isVisible());
  EXPECT_TRUE(message->text().contains("not available"));
  EXPECT_TRUE(view.grabImage().isNull());
  EXPECT_FALSE(view.pickAt(QPoint(10, 10)).valid());
  // The tensions are still computed for the chart.
  EXPECT_EQ(view.evaluation().status, PoseEvaluation::Status::Feasible)
      << view.evaluation().message.toStdString();
  ASSERT_EQ(view.evaluation().tension.size(), 8u);
  for (double t : view.evaluation().tension) {
    EXPECT_GE(t, 100.0 - 1e-6);
    EXPECT_LE(t, 31000.0 + 1e-6);
  }
}

// The tension chart reads out the platform stiffness at the pose shown: the indices
// `cablecell tensions` prints for the same cell, r and pose.
TEST(TensionChart, ShowsTheStiffnessIndices) {
  const model::Cell cell = testing::paper_cell();
  compute::ParameterVector r(4);
  r << 3, 3, 3, 3;
  const compute::Pose pose{compute::Vec3(0, -1, 1), compute::Vec3(0, -0.05, 0.5)};
  const PoseEvaluation e = evaluate_pose(cell, r, pose);
  ASSERT_EQ(e.status, PoseEvaluation::Status::Feasible) << e.message.toStdString();
  ASSERT_TRUE(e.has_stiffness);
  const analysis::PoseEvaluation expected = analysis::evaluate_pose(cell, r, pose);
  ASSERT_TRUE(expected.stiffness_indices.has_value());
  EXPECT_EQ(e.stiffness_min_eigenvalue, expected.stiffness_indices->min_eigenvalue);
  EXPECT_EQ(e.stiffness_displacement, expected.stiffness_indices->displacement);
  EXPECT_EQ(e.stiffness_rotation, expected.stiffness_indices->rotation);
  // Millimetres under 1 kN for eight steel cables of 11-13 m.
  EXPECT_GT(e.stiffness_displacement, 1e-4);
  EXPECT_LT(e.stiffness_displacement, 1e-2);
  const QString millimetres = QString::number(e.stiffness_displacement * 1e3, 'f', 2);
  EXPECT_TRUE(e.stiffness.contains(millimetres + " mm under 1000 N")) << e.stiffness.toStdString();

  TensionChart chart;
  chart.setEvaluation(e);
  const QString title = chart.chart()->title();
  EXPECT_TRUE(title.contains("margin")) << title.toStdString();
  EXPECT_TRUE(title.contains(e.stiffness)) << title.toStdString();
  EXPECT_TRUE(title.contains("N/m")) << title.toStdString();

  // No tensions, no stiffness in the title.
  PoseEvaluation none = e;
  none.status = PoseEvaluation::Status::Infeasible;
  chart.setEvaluation(none);
  EXPECT_FALSE(chart.chart()->title().contains("N/m")) << chart.chart()->title().toStdString();
}

class MainWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = std::make_unique<MainWindow>();
    window_->askSaveChanges = [this] {
      ++questions_;
      return answer_;
    };
    window_->document()->reset(testing::paper_cell(), {});
    window_->resize(1200, 800);
    window_->show();
  }
  void TearDown() override {
    if (!window_) return;
    window_->askSaveChanges = [] { return QMessageBox::Discard; };
    window_->close();
    window_.reset();
  }
  std::unique_ptr<MainWindow> window_;
  int questions_ = 0;
  QMessageBox::StandardButton answer_ = QMessageBox::Cancel;
};

TEST_F(MainWindowTest, WorksWithoutOpenGL) {
  EXPECT_FALSE(window_->view()->hasOpenGL());
  EXPECT_GE(window_->logList()->count(), 1);  // the fallback is logged
  // Selecting in the tree drives the property editor.
  window_->tree()->selectElement({ElementKind::Platform, {}});
  EXPECT_EQ(window_->propertyEditor()->element(), (ElementRef{ElementKind::Platform, {}}));
  EXPECT_NE(window_->propertyEditor()->editorFor("mass"), nullptr);
  // The tension chart shows eight feasible bars.
  const QBarSet* bars = window_->tensionChart()->bars();
  ASSERT_EQ(bars->count(), 8);
  for (int i = 0; i < 8; ++i) EXPECT_GT(bars->at(i), 99.0);
}

TEST_F(MainWindowTest, JobsKeepTheirResultsWithTheRevisionTheyCameFrom) {
  CellDocument* doc = window_->document();
  const quint64 revision = doc->revision();
  const int check = window_->runFeasibilityJob();
  ASSERT_TRUE(window_->jobRunner()->wait(check, 60000));
  ASSERT_EQ(window_->jobRunner()->info(check)->state, JobState::Finished);
  ASSERT_TRUE(doc->results().feasibility);
  EXPECT_EQ(doc->results().feasibility->revision, revision);
  // The same check run directly: the job keeps what the analysis layer returned.
  const analysis::Workcell workcell(doc->cell(), {});
  compute::NullProgress quiet;
  const auto direct = analysis::check_performance_set(workcell, doc->parameterValues(),
                                                      workcell.options().feasibility, quiet, {});
  const auto& kept = doc->results().feasibility->value;
  EXPECT_EQ(kept.case_count, direct.case_count);
  EXPECT_GT(kept.case_count, 1000u);
  EXPECT_EQ(kept.tension_failures, direct.tension_failures);
  EXPECT_EQ(kept.interference_failures, direct.interference_failures);
  EXPECT_DOUBLE_EQ(kept.tension_margin, direct.tension_margin);
  EXPECT_FALSE(doc->results().bounds);

  const int bounds = window_->runBoundsJob();
  ASSERT_TRUE(window_->jobRunner()->wait(bounds, 60000));
  ASSERT_EQ(window_->jobRunner()->info(bounds)->state, JobState::Finished);
  ASSERT_TRUE(doc->results().bounds);
  const auto& found = doc->results().bounds->value;
  ASSERT_EQ(found.lower.size(), 4);
  ASSERT_EQ(found.upper.size(), 4);
  for (Eigen::Index k = 0; k < 4; ++k) EXPECT_LE(found.lower[k], found.upper[k]);
  EXPECT_TRUE(found.certified()) << compute::to_string(found.status);
  EXPECT_TRUE(window_->view()->scene().hasBounds());
  EXPECT_FALSE(window_->view()->scene().boundsAreStale());

  // An edit keeps both, marked stale; the view still draws the bounds, as stale.
  ASSERT_TRUE(doc->setProperty({ElementKind::Platform, {}}, "mass", 2100.0));
  EXPECT_TRUE(doc->isStale(doc->results().feasibility));
  EXPECT_TRUE(doc->isStale(doc->results().bounds));
  EXPECT_TRUE(window_->view()->scene().boundsAreStale());
}

TEST_F(MainWindowTest, PoseSlidersMoveThePlatformAndUpdateTensions) {
  const double before = window_->tensionChart()->bars()->at(0);
  QSlider* x = window_->posePanel()->poseSlider(0);
  ASSERT_NE(x, nullptr);
  x->setValue(x->value() + 120);  // about 2.6 m along x on the 22 m cell
  EXPECT_GT(window_->document()->pose().position.x(), 2.0);
  EXPECT_NE(window_->tensionChart()->bars()->at(0), before);
  EXPECT_EQ(window_->document()->undoStack()->count(), 0);  // the pose shown is not an edit
}

TEST_F(MainWindowTest, ParameterSliderDragIsOneUndoStep) {
  QSlider* r1 = window_->posePanel()->parameterSlider(0);
  ASSERT_NE(r1, nullptr);
  r1->setSliderDown(true);  // sliderPressed
  for (int step = 1; step <= 10; ++step) r1->setValue(500 + step * 20);
  r1->setSliderDown(false);  // sliderReleased
  EXPECT_EQ(window_->document()->undoStack()->count(), 1);
  EXPECT_NEAR(window_->document()->cell().parameters[0].initial, 8.0 * 700 / 1000, 1e-9);
  window_->document()->undoStack()->undo();
  const double initial = testing::paper_cell().parameters[0].initial;
  EXPECT_DOUBLE_EQ(window_->document()->cell().parameters[0].initial, initial);
  EXPECT_EQ(r1->value(), static_cast<int>(std::lround(initial / 8.0 * 1000)));  // the slider follows the undo
}

TEST_F(MainWindowTest, TitleShowsFileAndModifiedMark) {
  EXPECT_TRUE(window_->windowTitle().startsWith("untitled"));
  EXPECT_FALSE(window_->isWindowModified());
  ASSERT_TRUE(window_->document()->setProperty({ElementKind::Platform, {}}, "mass", 2500.0));
  EXPECT_TRUE(window_->isWindowModified());
  QTemporaryDir dir;
  const QString path = dir.filePath("mine.json");
  ASSERT_TRUE(window_->saveTo(path));
  EXPECT_TRUE(window_->windowTitle().startsWith("mine.json"));
  EXPECT_FALSE(window_->isWindowModified());
  EXPECT_TRUE(QFile::exists(path));
}

TEST_F(MainWindowTest, ClosingWithChangesAsks) {
  ASSERT_TRUE(window_->document()->setProperty({ElementKind::Platform, {}}, "mass", 2500.0));
  answer_ = QMessageBox::Cancel;
  EXPECT_FALSE(window_->close());
  EXPECT_EQ(questions_, 1);
  EXPECT_TRUE(window_->isVisible());
  answer_ = QMessageBox::Discard;
  EXPECT_TRUE(window_->close());
  EXPECT_EQ(questions_, 2);
}

TEST_F(MainWindowTest, AutosaveCanBeRecovered) {
  ASSERT_TRUE(window_->document()->setProperty({ElementKind::Platform, {}}, "mass", 2600.0));
  window_->autosaveNow();
  const QString file = window_->autosavePath();
  ASSERT_TRUE(QFile::exists(file));
  // Its window lives: the autosave is neither offered nor handed to another window.
  EXPECT_FALSE(MainWindow::pendingRecoveries().contains(file));
  MainWindow other;
  other.askSaveChanges = [] { return QMessageBox::Discard; };
  EXPECT_FALSE(other.recover(file));
  EXPECT_TRUE(QFile::exists(file));
  // Saving removes the autosave.
  QTemporaryDir dir;
  const QString saved = dir.filePath("saved.json");
  ASSERT_TRUE(window_->saveTo(saved));
  EXPECT_FALSE(QFile::exists(file));

  // A window gone without closing, as in a crash, leaves its autosave to the next window.
  ASSERT_TRUE(window_->document()->setProperty({ElementKind::Platform, {}}, "mass", 2700.0));
  window_->autosaveNow();
  const QString left = window_->autosavePath();
  ASSERT_TRUE(QFile::exists(left));
  window_.reset();
  EXPECT_TRUE(MainWindow::pendingRecoveries().contains(left));
  ASSERT_TRUE(other.recover(left));
  EXPECT_DOUBLE_EQ(other.document()->cell().platform.mass, 2700.0);
  EXPECT_EQ(other.document()->filePath(), saved);
  EXPECT_TRUE(other.document()->isModified());  // recovered, not saved yet
  // Closing without saving is the user's choice to drop it.
  EXPECT_TRUE(other.close());
  EXPECT_FALSE(QFile::exists(left));
}

TEST_F(MainWindowTest, ExamplesOpen) {
  window_->openExample("paper-2014-movable-cranes");
  EXPECT_EQ(window_->document()->cell().parameters.size(), 6u);
  EXPECT_FALSE(window_->document()->isModified());
  EXPECT_NE(window_->tree()->itemFor({ElementKind::Parameter, "r6"}), nullptr);
  EXPECT_NE(window_->posePanel()->parameterSlider(5), nullptr);
}

}  // namespace
}  // namespace cablecell::widgets
