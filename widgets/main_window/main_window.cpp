// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/main_window/main_window.hpp"

#include "cablecell/analysis/jobs.hpp"
#include "cablecell/analysis/workcell.hpp"
#include "cablecell/model/cell_io.hpp"
#include "cablecell/model/examples.hpp"
#include "widgets/analysis/playback.hpp"
#include "widgets/analysis/results_panel.hpp"
#include "widgets/analysis/timeline_panel.hpp"
#include "widgets/analysis/trajectory_analysis.hpp"
#include "widgets/charts/tension_chart.hpp"
#include "widgets/charts/trajectory_plots.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/document/properties.hpp"
#include "widgets/jobs/job_runner.hpp"
#include "widgets/jobs/jobs_panel.hpp"
#include "widgets/main_window/autosave.hpp"
#include "widgets/main_window/file_guard.hpp"
#include "widgets/pose/pose_panel.hpp"
#include "widgets/properties/property_editor.hpp"
#include "widgets/tree/cell_tree.hpp"
#include "widgets/view/cell_view.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QSaveFile>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTextStream>
#include <QTimer>
#include <QUndoStack>

namespace cablecell::widgets {

namespace {

constexpr int kMaxRecent = 8;
constexpr int kAutosaveMilliseconds = 60 * 1000;
// Cablecell reads a cell from any name, and many are plain .json files: Open lists those too.
const char* const kOpenFilter = "Cablecell cells (*.cablecell.json *.json);;All files (*)";
const char* const kSaveFilter = "Cablecell cells (*.cablecell.json);;All files (*)";

// Test programs run without anyone to answer a dialog: they must not block on one.
bool can_ask_user() { return !QStandardPaths::isTestModeEnabled(); }

// `name` (a file name or path) with the cell file extension, as the save dialog offers it.
QString with_cell_extension(const QString& name) {
  return QString::fromStdString(model::with_cell_file_extension(name.toStdString()).string());
}

// A save dialog proposing `proposed`: a name typed without an extension gets the cell file's
// (Qt adds the default suffix after a dot, and before it asks whether to overwrite).
QString ask_cell_save_path(QWidget* parent, const QString& title, const QString& proposed) {
  QFileDialog dialog(parent, title, QString(), MainWindow::tr(kSaveFilter));
  dialog.setAcceptMode(QFileDialog::AcceptSave);
  dialog.setFileMode(QFileDialog::AnyFile);
  dialog.setDefaultSuffix(QString::fromUtf8(model::kCellFileExtension.substr(1).data(),
                                            static_cast<qsizetype>(model::kCellFileExtension.size() - 1)));
  dialog.selectFile(proposed);
  if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return {};
  return dialog.selectedFiles().constFirst();
}

QDockWidget* make_dock(QMainWindow* window, const QString& title, const QString& name, QWidget* content,
                       Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, window);
  dock->setObjectName(name);  // saveState() needs the names
  dock->setWidget(content);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                    QDockWidget::DockWidgetClosable);
  window->addDockWidget(area, dock);
  return dock;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      document_(new CellDocument(this)),
      runner_(new JobRunner(this)),
      playback_(new Playback(this)),
      autosave_timer_(new QTimer(this)),
      autosave_(std::make_unique<Autosave>()),
      open_file_(std::make_unique<OpenFileLock>()) {
  setObjectName(QStringLiteral("mainWindow"));
  view_ = new CellView(this);
  setCentralWidget(view_);
  runner_->setDocument(document_);
  createDocks();
  createActions();

  view_->setDocument(document_);
  tree_->setDocument(document_);
  properties_->setDocument(document_);
  pose_->setDocument(document_);
  results_->setDocument(document_);
  timeline_->setPlayback(playback_);
  timeline_->setDocument(document_);

  connect(tree_, &CellTree::elementSelected, this, [this](const ElementRef& ref) {
    view_->setSelection(ref);
    properties_->setElement(ref);
  });
  connect(view_, &CellView::elementPicked, this, &MainWindow::selectElement);
  connect(view_, &CellView::editRefused, this, [this](const QString& reason, const ElementRef& ref) {
    log(tr("Refused: %1").arg(reason), ref, true);
  });
  connect(view_, &CellView::statusMessage, this,
          [this](const QString& message) { statusBar()->showMessage(message, 5000); });
  connect(view_, &CellView::evaluationChanged, chart_, &TensionChart::setEvaluation);
  connect(properties_, &PropertyEditor::editRefused, this,
          [this](const QString& reason, const ElementRef& ref) {
            log(tr("Refused: %1").arg(reason), ref, true);
          });
  connect(document_, &CellDocument::modifiedChanged, this, &MainWindow::updateTitle);
  connect(document_, &CellDocument::filePathChanged, this, &MainWindow::updateTitle);
  connect(document_, &CellDocument::cellReset, this, [this] {
    QStringList ids;
    for (const auto& c : document_->cell().cables) ids << QString::fromStdString(c.id);
    chart_->setCableIds(ids);
    chart_->setEvaluation(view_->evaluation());
  });

  // Playback drives the view's display override, never the document: r(t) is view state.
  connect(playback_, &Playback::frameChanged, this, [this](const PlaybackFrame& frame) {
    const TrajectoryAnalysis* analysis = playback_->analysis();
    if (!analysis) return;
    view_->setDisplayOverride({frame.r, frame.pose, evaluation_of(*analysis, playback_->mode(), frame)});
    plots_->setCursorTime(frame.time);
  });
  connect(playback_, &Playback::released, view_, &CellView::clearDisplayOverride);
  connect(playback_, &Playback::modeChanged, plots_, &TrajectoryPlots::setMode);
  connect(plots_, &TrajectoryPlots::seekRequested, playback_, &Playback::seek);
  connect(plots_, &TrajectoryPlots::exported, this,
          [this](const QString& path) { log(tr("Plot saved to %1").arg(path)); });
  connect(plots_, &TrajectoryPlots::exportFailed, this,
          [this](const QString& reason) { log(tr("Could not export the plot: %1").arg(reason), {}, true); });
  // Touching the pose or the cell hands the view back to what is being edited.
  connect(document_, &CellDocument::poseChanged, playback_, &Playback::release);
  connect(document_, &CellDocument::cellChanged, playback_, &Playback::release);
  connect(document_, &CellDocument::resultsChanged, this, &MainWindow::syncAnalysis);
  connect(results_, &ResultsPanel::analyseRequested, this,
          [this](const QString& id) { runTrajectoryJob(id); });

  autosave_timer_->setInterval(kAutosaveMilliseconds);
  connect(autosave_timer_, &QTimer::timeout, this, &MainWindow::autosaveNow);
  autosave_timer_->start();

  QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
  updateRecentMenu();
  if (!view_->hasOpenGL()) log(view_->fallbackMessage(), {}, true);
  updateTitle();
}

MainWindow::~MainWindow() = default;

void MainWindow::createDocks() {
  tree_ = new CellTree(this);
  properties_ = new PropertyEditor(this);
  pose_ = new PosePanel(this);
  chart_ = new TensionChart(this);
  results_ = new ResultsPanel(this);
  timeline_ = new TimelinePanel(this);
  plots_ = new TrajectoryPlots(this);
  // A finished analysis fills the plots series by series across event-loop turns (no stall).
  plots_->setDeferredFilling(true);
  jobs_ = new JobsPanel(this);
  jobs_->setRunner(runner_);
  log_ = new QListWidget(this);
  log_->setObjectName(QStringLiteral("logList"));
  connect(log_, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
    const auto ref = item->data(Qt::UserRole).value<ElementRef>();
    if (ref.valid()) selectElement(ref);
  });

  make_dock(this, tr("Cell"), QStringLiteral("cellDock"), tree_, Qt::LeftDockWidgetArea);
  auto* props = make_dock(this, tr("Properties"), QStringLiteral("propertiesDock"), properties_,
                          Qt::RightDockWidgetArea);
  auto* pose = make_dock(this, tr("Pose and r"), QStringLiteral("poseDock"), pose_, Qt::RightDockWidgetArea);
  auto* chart =
      make_dock(this, tr("Tensions"), QStringLiteral("tensionDock"), chart_, Qt::RightDockWidgetArea);
  auto* jobs = make_dock(this, tr("Jobs"), QStringLiteral("jobsDock"), jobs_, Qt::BottomDockWidgetArea);
  auto* log_dock = make_dock(this, tr("Log"), QStringLiteral("logDock"), log_, Qt::BottomDockWidgetArea);
  auto* results =
      make_dock(this, tr("Results"), QStringLiteral("resultsDock"), results_, Qt::BottomDockWidgetArea);
  auto* timeline =
      make_dock(this, tr("Timeline"), QStringLiteral("timelineDock"), timeline_, Qt::BottomDockWidgetArea);
  auto* plots =
      make_dock(this, tr("Trajectory plots"), QStringLiteral("plotsDock"), plots_, Qt::BottomDockWidgetArea);
  tabifyDockWidget(props, pose);
  props->raise();
  splitDockWidget(props, chart, Qt::Vertical);
  // Timeline right under the view, then jobs/log/results beside the plots.
  // Split before tabifying: splitting a tabbed dock only adds another tab.
  splitDockWidget(timeline, jobs, Qt::Vertical);
  splitDockWidget(jobs, plots, Qt::Horizontal);
  tabifyDockWidget(jobs, log_dock);
  tabifyDockWidget(jobs, results);
  jobs->raise();

  connect(runner_, &JobRunner::jobFinished, this, [this](int id) {
    const JobInfo* info = runner_->info(id);
    if (!info) return;
    const bool failed = info->state == JobState::Failed;
    log(tr("Job \"%1\" %2%3")
            .arg(info->name, QString::fromLatin1(to_string(info->state)),
                 failed ? ": " + info->error : QString()),
        {}, failed);
  });
}

void MainWindow::createActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New"), QKeySequence::New, this, [this] {
    if (!maybeSave()) return;
    model::Cell cell;
    cell.name = tr("New cell").toStdString();
    removeAutosave();
    document_->reset(cell, {});
    adoptFile({}, {});
  });
  file->addAction(tr("&Open..."), QKeySequence::Open, this, [this] {
    if (!maybeSave()) return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open cell"), QString(), tr(kOpenFilter));
    if (!path.isEmpty()) openFile(path);
  });
  recent_menu_ = file->addMenu(tr("Open &Recent"));
  QMenu* examples = file->addMenu(tr("&Examples"));
  for (const std::string& name : model::example_names()) {
    const QString qname = QString::fromStdString(name);
    examples->addAction(qname, this, [this, qname] {
      if (maybeSave()) openExample(qname);
    });
  }
  file->addSeparator();
  file->addAction(tr("&Save"), QKeySequence::Save, this, [this] {
    if (document_->filePath().isEmpty()) {
      const QString path =
          ask_cell_save_path(this, tr("Save cell"), with_cell_extension(document_->displayName()));
      if (!path.isEmpty()) saveTo(path);
    } else {
      saveTo(document_->filePath());
    }
  });
  file->addAction(tr("Save &As..."), QKeySequence::SaveAs, this, [this] {
    const QString& current = document_->filePath();
    const QString path =
        ask_cell_save_path(this, tr("Save cell as"),
                           with_cell_extension(current.isEmpty() ? document_->displayName() : current));
    if (!path.isEmpty()) saveTo(path);
  });
  file->addSeparator();
  file->addAction(tr("&Export controller package..."), this, [this] {
    ControllerExportDialog dialog(this);
    dialog.setChoice(export_choice_);
    if (dialog.exec() != QDialog::Accepted) return;
    export_choice_ = dialog.choice();
    QString refusal;
    if (exportControllerPackage(export_choice_, &refusal) < 0)
      QMessageBox::warning(this, tr("Export controller package"), refusal);
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = document_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = document_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  edit->addAction(tr("Add box obstacle"), this, &MainWindow::addBoxObstacle);
  edit->addAction(tr("Remove selected obstacle or trajectory"), QKeySequence::Delete, this,
                  &MainWindow::removeSelected);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(tr("&Top"), this, [this] { view_->setCameraView(CameraView::Top); });
  view->addAction(tr("&Front"), this, [this] { view_->setCameraView(CameraView::Front); });
  view->addAction(tr("&Side"), this, [this] { view_->setCameraView(CameraView::Side); });
  view->addAction(tr("&Iso"), this, [this] { view_->setCameraView(CameraView::Iso); });
  view->addAction(tr("Fit &all"), QKeySequence(Qt::Key_F), this, [this] { view_->fitAll(); });
  view->addAction(tr("Save 3D view as PNG..."), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save 3D view"), QStringLiteral("view.png"),
                                                      tr("PNG pictures (*.png)"));
    if (path.isEmpty()) return;
    QString error;
    if (saveViewScreenshot(path, &error)) {
      log(tr("3D view saved to %1").arg(path));
    } else {
      log(tr("Could not save the 3D view: %1").arg(error), {}, true);
    }
  });
  view->addSeparator();
  for (QDockWidget* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());

  QMenu* animation = menuBar()->addMenu(tr("&Animation"));
  animation->addAction(tr("Play / pause"), QKeySequence(Qt::CTRL | Qt::Key_Space), playback_,
                       &Playback::togglePlaying);
  animation->addAction(tr("Previous sample"), QKeySequence(Qt::CTRL | Qt::Key_Left), playback_,
                       [this] { playback_->step(-1); });
  animation->addAction(tr("Next sample"), QKeySequence(Qt::CTRL | Qt::Key_Right), playback_,
                       [this] { playback_->step(1); });
  animation->addAction(tr("Back to the edited pose and r"), playback_, &Playback::release);

  QMenu* jobs = menuBar()->addMenu(tr("&Jobs"));
  jobs->addAction(tr("Check the performance set at the current r"), this, [this] { runFeasibilityJob(); });
  jobs->addAction(tr("Find the bounds on r"), this, [this] { runBoundsJob(); });
  jobs->addAction(tr("Analyse the trajectory (bounds, r_opt, energies, online)"), this,
                  [this] { runTrajectoryJob(results_->selectedTrajectory()); });
  jobs->addAction(tr("Cancel all"), this, [this] { runner_->cancelAll(); });
}

void MainWindow::selectElement(const ElementRef& ref) { tree_->selectElement(ref); }

void MainWindow::log(const QString& message, const ElementRef& ref, bool error) {
  const QString time = QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss"));
  QString text = QString("%1  %2").arg(time, message);
  if (ref.valid()) text += QString("  [%1]").arg(describe(ref));
  auto* item = new QListWidgetItem(text, log_);
  item->setData(Qt::UserRole, QVariant::fromValue(ref));
  if (error) item->setForeground(QColor(176, 0, 32));
  log_->scrollToBottom();
  statusBar()->showMessage(message, 5000);
}

void MainWindow::updateTitle() {
  setWindowTitle(QString("%1[*] — Cablecell").arg(document_->displayName()));
  setWindowModified(document_->isModified());
}

bool MainWindow::openFile(const QString& path) {
  // Read before the load: a change in between makes Save ask, never overwrite unseen.
  const QByteArray content = file_fingerprint(path);
  QString error;
  if (!document_->load(path, &error)) {
    log(tr("Could not open %1").arg(error), {}, true);
    return false;
  }
  removeAutosave();  // this window's edits of the cell it had, which the caller chose to drop
  log(tr("Opened %1").arg(document_->filePath()));
  adoptFile(document_->filePath(), content);
  addRecent(document_->filePath());
  return true;
}

void MainWindow::adoptFile(const QString& path, const QByteArray& content) {
  file_content_ = content;
  qint64 holder = 0;
  if (open_file_->claim(path, &holder)) return;
  const QString message =
      tr("%1 is also open in another Cablecell window (process %2). Each window keeps its own edits; "
         "the second to save is asked before it replaces the other's save")
          .arg(path)
          .arg(holder);
  log(message, {}, true);
  if (warnFileOpenElsewhere) {
    warnFileOpenElsewhere(message);
  } else if (can_ask_user()) {
    QMessageBox::warning(this, tr("Cablecell"), message);
  }
}

bool MainWindow::changedOnDisk(const QString& path) const {
  const QByteArray now = file_fingerprint(path);
  return !now.isEmpty() && now != file_content_;
}

void MainWindow::openExample(const QString& name) {
  try {
    model::Cell cell = model::example_cell(name.toStdString());
    removeAutosave();
    document_->reset(std::move(cell), {});
    adoptFile({}, {});
    log(tr("Example \"%1\" opened (Save As to keep your changes)").arg(name));
  } catch (const std::exception& e) {
    log(tr("Example \"%1\": %2").arg(name, QString::fromUtf8(e.what())), {}, true);
  }
}

bool MainWindow::saveTo(const QString& path) {
  const QString target = QFileInfo(path).absoluteFilePath();
  // Save As onto another existing file was confirmed in the file dialog; only the document's own
  // file can have changed behind this window's back.
  if (target == document_->filePath() && changedOnDisk(target)) {
    const bool overwrite =
        askOverwriteChangedFile
            ? askOverwriteChangedFile(target)
            : can_ask_user() &&
                  QMessageBox::warning(this, tr("Cablecell"),
                                       tr("%1 was changed on disk (by another program or another Cablecell "
                                          "window) since this window opened or saved it. Replace it with "
                                          "this window's cell?")
                                           .arg(target),
                                       QMessageBox::Save | QMessageBox::Cancel,
                                       QMessageBox::Cancel) == QMessageBox::Save;
    if (!overwrite) {
      log(tr("Not saved: %1 was changed on disk since it was opened or saved here; use Save As to keep both")
              .arg(target),
          {}, true);
      return false;
    }
  }
  QString error;
  if (!document_->save(path, &error)) {
    log(tr("Could not save %1: %2").arg(path, error), {}, true);
    return false;
  }
  // The edits are in the file now: this window's autosave has done its work.
  removeAutosave();
  adoptFile(document_->filePath(), file_fingerprint(document_->filePath()));
  addRecent(document_->filePath());
  log(tr("Saved %1").arg(document_->filePath()));
  return true;
}

bool MainWindow::maybeSave() {
  if (!document_->isModified()) return true;
  const QMessageBox::StandardButton answer =
      askSaveChanges
          ? askSaveChanges()
          : QMessageBox::warning(this, tr("Cablecell"),
                                 tr("%1 has unsaved changes. Save them?").arg(document_->displayName()),
                                 QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) {
    QString path = document_->filePath();
    if (path.isEmpty())
      path = ask_cell_save_path(this, tr("Save cell"), with_cell_extension(document_->displayName()));
    return !path.isEmpty() && saveTo(path);
  }
  return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) {
    event->ignore();
    return;
  }
  runner_->cancelAll();
  // Saved, or discarded by the user's choice.
  removeAutosave();
  open_file_->release();
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  event->accept();
}

void MainWindow::addRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(QStringLiteral("recentFiles")).toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue(QStringLiteral("recentFiles"), recent);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  recent_menu_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
  for (const QString& path : recent) {
    recent_menu_
        ->addAction(QFileInfo(path).fileName(), this,
                    [this, path] {
                      if (maybeSave()) openFile(path);
                    })
        ->setToolTip(path);
  }
  recent_menu_->setEnabled(!recent.isEmpty());
}

QString MainWindow::autosavePath() const { return autosave_->path(); }

void MainWindow::autosaveNow() {
  if (!document_->isModified()) return;
  QString error;
  if (!autosave_->write(document_->cell(), document_->filePath(), file_content_, &error))
    log(tr("Autosave failed: %1").arg(error), {}, true);
}

void MainWindow::removeAutosave() { autosave_->remove(); }

QStringList MainWindow::pendingRecoveries() { return Autosave::pending(); }

bool MainWindow::recover(const QString& autosave_file) {
  QString error;
  std::optional<RecoveredCell> recovered = autosave_->take_over(autosave_file, &error);
  if (!recovered) {
    log(tr("Could not recover %1 (it is kept): %2").arg(autosave_file, error), {}, true);
    return false;
  }
  const QString original = recovered->original_file;
  document_->reset(std::move(recovered->cell), original, true);
  log(tr("Recovered unsaved changes%1").arg(original.isEmpty() ? QString() : tr(" of %1").arg(original)));
  adoptFile(original, recovered->original_content);
  autosaveNow();
  return true;
}

void MainWindow::addBoxObstacle() {
  model::Cell cell = document_->cell();
  int n = 1;
  auto taken = [&cell](const std::string& id) {
    for (const auto& o : cell.building.obstacles) {
      if (o.id == id) return true;
    }
    return false;
  };
  while (taken("obstacle-" + std::to_string(n))) ++n;
  model::Obstacle obstacle;
  obstacle.id = "obstacle-" + std::to_string(n);
  obstacle.name = "Box " + std::to_string(n);
  const model::Vec3 lo = cell.building.min_corner;
  obstacle.shape = model::BoxShape{model::Vec3(lo.x() + 1.5, lo.y() + 1.5, lo.z() + 0.5),
                                   model::Vec3(1, 1, 1), model::Vec3::Zero()};
  cell.building.obstacles.push_back(obstacle);
  QString error;
  if (!document_->replaceCell(cell, tr("Add obstacle %1").arg(QString::fromStdString(obstacle.id)), &error)) {
    log(tr("Refused: %1").arg(error), {}, true);
    return;
  }
  selectElement({ElementKind::Obstacle, obstacle.id});
}

void MainWindow::removeSelected() {
  const ElementRef ref = tree_->selectedElement();
  model::Cell cell = document_->cell();
  bool removed = false;
  if (ref.kind == ElementKind::Obstacle) {
    removed = std::erase_if(cell.building.obstacles, [&ref](const auto& o) { return o.id == ref.id; }) > 0;
  } else if (ref.kind == ElementKind::Trajectory) {
    removed = std::erase_if(cell.trajectories, [&ref](const auto& t) { return t.id == ref.id; }) > 0;
  }
  if (!removed) {
    log(tr("Only obstacles and trajectories can be removed"), ref);
    return;
  }
  QString error;
  if (!document_->replaceCell(cell, tr("Remove %1").arg(describe(ref)), &error))
    log(tr("Refused: %1").arg(error), ref, true);
}

namespace {

// What a job needs from the cell, copied so that the worker never reads the document.
struct AnalysisInput {
  model::Cell cell;
  std::filesystem::path base_dir;
  compute::ParameterVector r;
};

AnalysisInput analysis_input(const CellDocument& document) {
  AnalysisInput in{document.cell(), {}, document.parameterValues()};
  if (!document.filePath().isEmpty()) {
    in.base_dir = std::filesystem::path(QFileInfo(document.filePath()).absolutePath().toStdString());
  }
  return in;
}

}  // namespace

int MainWindow::runFeasibilityJob() {
  AnalysisInput in = analysis_input(*document_);
  const quint64 revision = document_->revision();
  const int id = runner_->startTyped<compute::FeasibilityReport>(
      tr("Feasibility at current r"),
      [in](compute::ProgressSink& progress, std::stop_token stop) {
        const analysis::Workcell workcell(in.cell, in.base_dir);
        return analysis::check_performance_set(workcell, in.r, workcell.options().feasibility, progress,
                                               stop);
      },
      [this, revision](const compute::FeasibilityReport& report) {
        document_->setFeasibility(report, revision);
        log(tr("Feasibility: %1 cases, %2 tension failures, %3 interfering poses; tension margin %4 N, "
               "clearance %5 m")
                .arg(report.case_count)
                .arg(report.tension_failures)
                .arg(report.interference_failures)
                .arg(report.tension_margin, 0, 'f', 1)
                .arg(report.interference_margin, 0, 'f', 3),
            {ElementKind::Performance, {}}, !report.feasible());
      });
  return id;
}

int MainWindow::runBoundsJob() {
  AnalysisInput in = analysis_input(*document_);
  const quint64 revision = document_->revision();
  return runner_->startTyped<compute::BoundsResult>(
      tr("Bounds on r"),
      [in](compute::ProgressSink& progress, std::stop_token stop) {
        const analysis::Workcell workcell(in.cell, in.base_dir);
        return analysis::find_bounds(workcell, workcell.options().bounds, progress, stop);
      },
      [this, revision](const compute::BoundsResult& result) {
        document_->setBounds(result, revision);
        QStringList parts;
        const auto& cell = document_->cell();
        for (Eigen::Index k = 0;
             k < result.lower.size() && static_cast<std::size_t>(k) < cell.parameters.size(); ++k) {
          parts << QString("%1 in [%2, %3]")
                       .arg(QString::fromStdString(cell.parameters[static_cast<std::size_t>(k)].id))
                       .arg(result.lower[k], 0, 'f', 3)
                       .arg(result.upper[k], 0, 'f', 3);
        }
        log(tr("Bounds (%1, %2 evaluations, %3 s): %4")
                .arg(QString::fromLatin1(compute::to_string(result.status)))
                .arg(result.evaluations)
                .arg(result.seconds_total, 0, 'f', 2)
                .arg(parts.join("; ")),
            {}, !result.certified());
      });
}

std::shared_ptr<const TrajectoryAnalysis> MainWindow::trajectoryAnalysis() const {
  return stored_trajectory_analysis(*document_);
}

void MainWindow::syncAnalysis() {
  std::shared_ptr<const TrajectoryAnalysis> analysis = trajectoryAnalysis();
  if (analysis == playback_->sharedAnalysis()) return;
  playback_->setAnalysis(analysis);
  plots_->setAnalysis(analysis);
}

int MainWindow::runTrajectoryJob(const QString& trajectory_id) {
  AnalysisInput in = analysis_input(*document_);
  const std::string id = trajectory_id.toStdString();
  const quint64 revision = document_->revision();
  return runner_->startTyped<std::shared_ptr<const TrajectoryAnalysis>>(
      tr("Trajectory analysis"),
      [in, id](compute::ProgressSink& progress, std::stop_token stop) {
        return analysis::analyse_trajectory(in.cell, in.base_dir, id, progress, stop);
      },
      [this, revision, id](const std::shared_ptr<const TrajectoryAnalysis>& analysis) {
        document_->setTrajectoryAnalysis(analysis, revision);
        const analysis::TrajectoryStudy& report = analysis->study;
        // The analysis found certified bounds on the way: the view draws them like the bounds job's.
        if (report.bounds.certified()) document_->setBounds(report.bounds, revision);
        if (report.complete()) {
          log(tr("Trajectory \"%1\": E at r_min %2 kJ, at r_opt %3 kJ, online %4 kJ (savings %5 %, %6 %), %7 "
                 "s")
                  .arg(QString::fromStdString(report.trajectory_id))
                  .arg(report.at_r_min.total / 1e3, 0, 'f', 1)
                  .arg(report.at_r_opt.total / 1e3, 0, 'f', 1)
                  .arg(report.online.energy.total / 1e3, 0, 'f', 1)
                  .arg(report.saving_offline * 100, 0, 'f', 2)
                  .arg(report.saving_online * 100, 0, 'f', 2)
                  .arg(report.seconds.total, 0, 'f', 2),
              {ElementKind::Trajectory, report.trajectory_id});
        } else {
          log(tr("Trajectory \"%1\" %2: %3")
                  .arg(QString::fromStdString(report.trajectory_id.empty() ? id : report.trajectory_id),
                       QString::fromLatin1(analysis::to_string(report.status)),
                       QString::fromStdString(report.message)),
              {ElementKind::Trajectory, report.trajectory_id.empty() ? id : report.trajectory_id}, true);
        }
      });
}

int MainWindow::exportControllerPackage(const ControllerExportChoice& choice, QString* refusal) {
  // The analysis and a copy of the cell are taken here, on the GUI thread; the worker writes.
  ControllerExportJob job = prepare_controller_export(*document_, choice);
  if (!job.refusal.isEmpty()) {
    log(job.refusal, {}, true);
    if (refusal) *refusal = job.refusal;
    return -1;
  }
  return runner_->startTyped<ControllerExportOutcome>(
      tr("Export controller package"),
      [job = std::move(job), choice](compute::ProgressSink& progress, std::stop_token) {
        return run_controller_export(job, choice, progress);
      },
      [this](const ControllerExportOutcome& outcome) { log(outcome.message, {}, !outcome.ok); });
}

bool MainWindow::saveViewScreenshot(const QString& path, QString* error) {
  const QImage picture = view_->grabImage();
  if (picture.isNull()) {
    if (error) *error = tr("the 3D view is not available (no OpenGL)");
    return false;
  }
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || !picture.save(&file, "PNG") || !file.commit()) {
    if (error) *error = tr("%1: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

}  // namespace cablecell::widgets
