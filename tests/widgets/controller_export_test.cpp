// SPDX-License-Identifier: GPL-3.0-or-later
// File → Export in the designer: refused without an analysis or with a stale one (the folder
// left as it was), and the package of a current analysis written and read back.
#include "qt_test_app.hpp"
#include "text_file.hpp"

#include "paper_analysis.hpp"
#include "paper_cell.hpp"
#include "widgets/analysis/trajectory_analysis.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/export/controller_export.hpp"
#include "widgets/jobs/job_runner.hpp"
#include "widgets/main_window/main_window.hpp"

#include <QAction>
#include <QMenuBar>
#include <QMessageBox>

#include <QTemporaryDir>

#include <fstream>
#include <sstream>

namespace cablecell::widgets {
namespace {

namespace fs = std::filesystem;
using cablecell::testing::read_text_file;

using testing::paper_analysis;

class DesignerExport : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    document_.reset(testing::paper_cell(), {});
    choice_.folder = dir_.filePath("controller");
    choice_.ros2 = true;
  }
  void analyse() {
    ASSERT_TRUE(paper_analysis()->study.complete()) << paper_analysis()->study.message;
    document_.setTrajectoryAnalysis(paper_analysis(), document_.revision());
  }
  QTemporaryDir dir_;
  CellDocument document_;
  ControllerExportChoice choice_;
};

TEST_F(DesignerExport, RefusedWithoutAnAnalysis) {
  const ControllerExportJob job = prepare_controller_export(document_, choice_);
  EXPECT_TRUE(job.refusal.contains("no trajectory analysis")) << job.refusal.toStdString();
  const ControllerExportOutcome out = run_controller_export(job, choice_);
  EXPECT_FALSE(out.ok);
  EXPECT_EQ(out.message, job.refusal);
  EXPECT_FALSE(fs::exists(choice_.folder.toStdString()));
}

TEST_F(DesignerExport, CurrentAnalysisIsExportedAndReadBack) {
  analyse();
  const ControllerExportJob job = prepare_controller_export(document_, choice_);
  ASSERT_TRUE(job.refusal.isEmpty()) << job.refusal.toStdString();
  const ControllerExportOutcome out = run_controller_export(job, choice_);
  ASSERT_TRUE(out.ok) << out.message.toStdString();
  EXPECT_TRUE(out.message.contains("4181 setpoints (online)")) << out.message.toStdString();
  const fs::path folder = choice_.folder.toStdString();
  const auto config = analysis::read_controller_config(folder / "config.json");
  ASSERT_TRUE(config.ok());
  EXPECT_EQ(config.value->mode, "online");
  EXPECT_EQ(config.value->samples, 4181U);
  EXPECT_DOUBLE_EQ(config.value->r_opt[0], paper_analysis()->study.offline.r_opt[0]);
  EXPECT_TRUE(fs::exists(folder / "trajectory.yaml"));
}

TEST_F(DesignerExport, StaleAnalysisIsRefusedAndThePreviousPackageKept) {
  analyse();
  ASSERT_TRUE(run_controller_export(prepare_controller_export(document_, choice_), choice_).ok);
  const fs::path folder = choice_.folder.toStdString();
  const std::string before = read_text_file(folder / "setpoints.csv");

  QString error;
  ASSERT_TRUE(document_.setProperty({ElementKind::Platform, {}}, "mass", 2100.0, &error))
      << error.toStdString();
  choice_.strategy = analysis::Strategy::FixedAtRMin;
  const ControllerExportJob job = prepare_controller_export(document_, choice_);
  EXPECT_TRUE(job.refusal.contains("stale")) << job.refusal.toStdString();
  EXPECT_FALSE(run_controller_export(job, choice_).ok);
  EXPECT_EQ(read_text_file(folder / "setpoints.csv"), before);
  // Undo brings the analysed cell back, but the result stays tied to the revision it was made for.
  document_.undoStack()->undo();
  EXPECT_FALSE(prepare_controller_export(document_, choice_).refusal.isEmpty());
}

TEST_F(DesignerExport, DialogKeepsTheChoice) {
  ControllerExportDialog dialog;
  ControllerExportChoice c;
  c.strategy = analysis::Strategy::FixedAtROpt;
  c.ros2 = true;
  c.folder = "/tmp/package";
  dialog.setChoice(c);
  const ControllerExportChoice back = dialog.choice();
  EXPECT_EQ(back.strategy, analysis::Strategy::FixedAtROpt);
  EXPECT_TRUE(back.ros2);
  EXPECT_EQ(back.folder, "/tmp/package");
}

// File → Export in the window: the menu entry exists, a refusal writes nothing and says why in
// the log, and an export of a current analysis runs as a job and writes the package.
TEST_F(DesignerExport, MainWindowExportsAsAJob) {
  MainWindow window;
  window.askSaveChanges = [] { return QMessageBox::Discard; };
  window.document()->reset(testing::paper_cell(), {});
  bool has_entry = false;
  for (QAction* menu : window.menuBar()->actions()) {
    if (menu->menu() == nullptr) continue;
    for (QAction* a : menu->menu()->actions())
      has_entry |= a->text() == QObject::tr("&Export controller package...");
  }
  EXPECT_TRUE(has_entry);

  QString refusal;
  EXPECT_EQ(window.exportControllerPackage(choice_, &refusal), -1);
  EXPECT_TRUE(refusal.contains("no trajectory analysis")) << refusal.toStdString();
  EXPECT_FALSE(fs::exists(choice_.folder.toStdString()));

  window.document()->setTrajectoryAnalysis(paper_analysis(), window.document()->revision());
  choice_.strategy = analysis::Strategy::FixedAtROpt;
  const int job = window.exportControllerPackage(choice_, &refusal);
  ASSERT_GE(job, 0) << refusal.toStdString();
  ASSERT_TRUE(window.jobRunner()->wait(job, 60000));
  ASSERT_EQ(window.jobRunner()->info(job)->state, JobState::Finished)
      << window.jobRunner()->info(job)->error.toStdString();
  const auto config =
      analysis::read_controller_config(fs::path(choice_.folder.toStdString()) / "config.json");
  ASSERT_TRUE(config.ok());
  EXPECT_EQ(config.value->mode, "offline");
  EXPECT_DOUBLE_EQ(config.value->r[0], paper_analysis()->study.offline.r_opt[0]);
}

}  // namespace
}  // namespace cablecell::widgets
