// SPDX-License-Identifier: GPL-3.0-or-later
// The designer's window: 3D view in the centre, cell tree on the left, property editor, pose
// panel and tension chart on the right, jobs and log at the bottom. Docks are movable and
// remembered (QSettings); File New/Open/Save/Save As/Recent/Examples; autosave and recovery.
#pragma once

#include "widgets/document/element.hpp"
#include "widgets/export/controller_export.hpp"

#include <QMainWindow>
#include <QMessageBox>

#include <functional>
#include <memory>

class QListWidget;
class QMenu;
class QTimer;

namespace cablecell::analysis {
struct TrajectoryAnalysis;
}  // namespace cablecell::analysis

namespace cablecell::widgets {

class Autosave;
class CellDocument;
class CellTree;
class CellView;
class JobRunner;
class JobsPanel;
class OpenFileLock;
class Playback;
class PosePanel;
class PropertyEditor;
class ResultsPanel;
class TensionChart;
class TimelinePanel;
class TrajectoryPlots;
using analysis::TrajectoryAnalysis;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  [[nodiscard]] CellDocument* document() const { return document_; }
  [[nodiscard]] CellView* view() const { return view_; }
  [[nodiscard]] CellTree* tree() const { return tree_; }
  [[nodiscard]] PropertyEditor* propertyEditor() const { return properties_; }
  [[nodiscard]] PosePanel* posePanel() const { return pose_; }
  [[nodiscard]] TensionChart* tensionChart() const { return chart_; }
  [[nodiscard]] JobRunner* jobRunner() const { return runner_; }
  [[nodiscard]] JobsPanel* jobsPanel() const { return jobs_; }
  [[nodiscard]] QListWidget* logList() const { return log_; }
  [[nodiscard]] Playback* playback() const { return playback_; }
  [[nodiscard]] TimelinePanel* timeline() const { return timeline_; }
  [[nodiscard]] ResultsPanel* resultsPanel() const { return results_; }
  [[nodiscard]] TrajectoryPlots* trajectoryPlots() const { return plots_; }
  // The last trajectory analysis of this cell (null before one finished); stale when
  // document()->isStale(document()->results().trajectory).
  [[nodiscard]] std::shared_ptr<const TrajectoryAnalysis> trajectoryAnalysis() const;

  // Opens a cell file; warns when another designer window has it open too.
  bool openFile(const QString& path);
  void openExample(const QString& name);
  // Refuses to replace the document's own file when it changed on disk since this window read or
  // wrote it, unless askOverwriteChangedFile says yes. The autosave stays until a save succeeds.
  bool saveTo(const QString& path);
  // Ask before losing changes; true when it is fine to go on.
  bool maybeSave();
  // Replaced by tests: answers the "save changes?" question without a dialog.
  std::function<QMessageBox::StandardButton()> askSaveChanges;
  // Replaced by tests: true to overwrite a file changed on disk. Unset, a dialog asks; in
  // QStandardPaths test mode nobody is there to answer and the answer is no.
  std::function<bool(const QString& file)> askOverwriteChangedFile;
  // Replaced by tests: shows the warning that a file is open in another window too (it is
  // logged either way). Unset, a dialog shows it, except in QStandardPaths test mode.
  std::function<void(const QString& message)> warnFileOpenElsewhere;

  // Autosave (autosave.hpp): this window's own file, written now if modified.
  [[nodiscard]] QString autosavePath() const;
  void autosaveNow();
  // Autosaves whose window's process is gone (crashed or killed), newest first.
  static QStringList pendingRecoveries();
  // Opens a left-over autosave as a modified, unsaved document (its original path kept) that
  // this window autosaves from now on. Replaces the document without asking (see maybeSave());
  // on failure the autosave is kept, untouched, for a later try.
  bool recover(const QString& autosave_file);

  void log(const QString& message, const ElementRef& ref = {}, bool error = false);
  // Runs the bounds search on the current cell as a job; returns the job id.
  int runBoundsJob();
  int runFeasibilityJob();
  // Runs analysis::analyse_trajectory for the trajectory (empty: the cell's first) as a job; its result
  // feeds the results panel, the timeline and the plots, and its bounds the view.
  int runTrajectoryJob(const QString& trajectory_id = {});
  // The 3D view as drawn now, written atomically; false without OpenGL or when the write fails.
  bool saveViewScreenshot(const QString& path, QString* error = nullptr);
  // File → Export: writes the controller package of the current trajectory analysis in a job;
  // returns the job id, or -1 with `refusal` set (no analysis, a stale one, no folder).
  int exportControllerPackage(const ControllerExportChoice& choice, QString* refusal = nullptr);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void createActions();
  void createDocks();
  void updateTitle();
  void updateRecentMenu();
  void addRecent(const QString& path);
  void selectElement(const ElementRef& ref);
  void removeAutosave();
  // The document's file is now `path` (empty: none): claim it, warn when open elsewhere.
  void adoptFile(const QString& path, const QByteArray& content);
  bool changedOnDisk(const QString& path) const;
  void addBoxObstacle();
  void removeSelected();
  void syncAnalysis();

  CellDocument* document_ = nullptr;
  JobRunner* runner_ = nullptr;
  ControllerExportChoice export_choice_;  // the last export dialog choice, offered again
  CellView* view_ = nullptr;
  CellTree* tree_ = nullptr;
  PropertyEditor* properties_ = nullptr;
  PosePanel* pose_ = nullptr;
  TensionChart* chart_ = nullptr;
  JobsPanel* jobs_ = nullptr;
  QListWidget* log_ = nullptr;
  Playback* playback_ = nullptr;
  TimelinePanel* timeline_ = nullptr;
  ResultsPanel* results_ = nullptr;
  TrajectoryPlots* plots_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QTimer* autosave_timer_ = nullptr;
  std::unique_ptr<Autosave> autosave_;
  std::unique_ptr<OpenFileLock> open_file_;
  QByteArray file_content_;  // fingerprint of the document's file as last read or written here
};

}  // namespace cablecell::widgets
