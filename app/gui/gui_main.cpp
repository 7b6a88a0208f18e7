// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/gui_main.hpp"

#include "widgets/analysis/playback.hpp"
#include "widgets/jobs/job_runner.hpp"
#include "widgets/main_window/autosave.hpp"
#include "widgets/main_window/main_window.hpp"
#include "widgets/view/vtk_opengl_widget.hpp"

#include <QApplication>
#include <QMessageBox>
#include <QPushButton>
#include <QSurfaceFormat>
#include <QTimer>

#include <exception>
#include <iostream>

namespace cablecell::gui {

int run(int argc, char** argv) {
  // VTK 9.1 initialises GL through GLEW on GLX: a native Wayland context fails, so prefer xcb
  // (XWayland) unless the user chose a platform.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && !qEnvironmentVariableIsEmpty("DISPLAY")) {
    qputenv("QT_QPA_PLATFORM", "xcb");
  }
  QSurfaceFormat::setDefaultFormat(widgets::VtkOpenGLWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("Cablecell"));
  QApplication::setApplicationName(QStringLiteral("cablecell"));
  QApplication::setApplicationDisplayName(QStringLiteral("Cablecell"));
  try {
    widgets::MainWindow window;
    const QStringList args = QApplication::arguments();
    bool opened = false;
    // Only autosaves whose window's process is gone: those of open windows are not offered.
    const QStringList recoveries = widgets::MainWindow::pendingRecoveries();
    if (!recoveries.isEmpty()) {
      const bool several = recoveries.size() > 1;
      QMessageBox box(
          QMessageBox::Question, QStringLiteral("Cablecell"),
          QStringLiteral("Cablecell did not close cleanly last time. Recover %1? Later keeps "
                         "everything for the next start; Discard deletes %2 for good.")
              .arg(several ? QStringLiteral("the most recent of the %1 unsaved cells").arg(recoveries.size())
                           : QStringLiteral("the unsaved cell"),
                   several ? QStringLiteral("all of them") : QStringLiteral("it")));
      QPushButton* recover = box.addButton(QStringLiteral("Recover"), QMessageBox::AcceptRole);
      box.addButton(QStringLiteral("Later"), QMessageBox::RejectRole);
      QPushButton* discard = box.addButton(QStringLiteral("Discard"), QMessageBox::DestructiveRole);
      box.setDefaultButton(recover);
      box.exec();
      if (box.clickedButton() == recover) {
        opened = window.recover(recoveries.front());
        if (!opened) {
          QMessageBox::warning(
              nullptr, QStringLiteral("Cablecell"),
              QStringLiteral("The unsaved cell could not be recovered (the log says why). It "
                             "is kept in %1 and offered again at the next start.")
                  .arg(widgets::Autosave::folder()));
        }
      } else if (box.clickedButton() == discard) {
        for (const QString& file : recoveries) widgets::Autosave::discard(file);
      }
    }
    if (!opened && args.size() >= 3 && args.at(1) == QLatin1String("open"))
      opened = window.openFile(args.at(2));
    if (!opened) window.openExample(QStringLiteral("paper-2014"));
    window.show();
    // For scripts/screenshot.sh: run a job (the bounds by default), then save a picture of the
    // window and quit.
    const QString screenshot = qEnvironmentVariable("CABLECELL_SCREENSHOT");
    if (!screenshot.isEmpty()) {
      window.askSaveChanges = [] { return QMessageBox::Discard; };
      window.resize(1600, 1000);
      QTimer::singleShot(500, &window, [&window, screenshot] {
        // CABLECELL_SCREENSHOT_JOB=feasibility checks the performance set instead of the bounds;
        // =trajectory analyses the first trajectory and shows the animation half way through.
        const QString which = qEnvironmentVariable("CABLECELL_SCREENSHOT_JOB");
        const bool trajectory = which == QLatin1String("trajectory");
        const int job = trajectory                              ? window.runTrajectoryJob()
                        : which == QLatin1String("feasibility") ? window.runFeasibilityJob()
                                                                : window.runBoundsJob();
        QObject::connect(window.jobRunner(), &widgets::JobRunner::jobFinished, &window,
                         [&window, screenshot, job, trajectory](int id) {
                           if (id != job) return;
                           if (trajectory) window.playback()->seek(0.5 * window.playback()->duration());
                           QTimer::singleShot(800, &window, [&window, screenshot] {
                             const bool saved = window.grab().save(screenshot);
                             std::cerr << (saved ? "saved " : "could not save ") << screenshot.toStdString()
                                       << '\n';
                             QApplication::exit(saved ? 0 : 1);
                           });
                         });
      });
    }
    return QApplication::exec();
  } catch (const std::exception& e) {
    std::cerr << "cablecell: " << e.what() << '\n';
    return 3;
  }
}

}  // namespace cablecell::gui
