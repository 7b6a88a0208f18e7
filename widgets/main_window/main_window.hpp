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

namespace cablecell::widgets {

class CellDocument;
class CellTree;
class CellView;
class JobRunner;
class JobsPanel;
class Playback;
class PosePanel;
class PropertyEditor;
class ResultsPanel;
class TensionChart;
class TimelinePanel;
class TrajectoryPlots;
struct TrajectoryAnalysis;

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
  // document()->resultIsStale(kTrajectoryAnalysisKey).
  [[nodiscard]] std::shared_ptr<const TrajectoryAnalysis> trajectoryAnalysis() const;

  bool openFile(const QString& path);
  void openExample(const QString& name);
  bool saveTo(const QString& path);
  // Ask before losing changes; true when it is fine to go on.
  bool maybeSave();
  // Replaced by tests: answers the "save changes?" question without a dialog.
  std::function<QMessageBox::StandardButton()> askSaveChanges;

  // Autosave: where the unsaved cell is kept, written now if modified.
  [[nodiscard]] QString autosavePath() const;
  void autosaveNow();
  // Autosaves left by a session that did not close cleanly.
  static QStringList pendingRecoveries();
  // Opens a recovered autosave as a modified, unsaved document (its original path kept).
  bool recover(const QString& autosave_file);

  void log(const QString& message, const ElementRef& ref = {}, bool error = false);
  // Runs the bounds search on the current cell as a job; returns the job id.
  int runBoundsJob();
  int runFeasibilityJob();
  // Runs compute::run_report for the trajectory (empty: the cell's first) as a job; its result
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
  QString session_tag_;
};

}  // namespace cablecell::widgets
