// SPDX-License-Identifier: GPL-3.0-or-later
// A designer process that opens a cell file, edits it, autosaves and dies without cleaning up,
// as a crash would. autosave_test.cpp runs it and recovers what it left.
// Arguments: organisation name, application name (the test program's, so that both use the same
// autosave folder), cell file, platform mass. Prints the autosave's path.
#include "widgets/document/cell_document.hpp"
#include "widgets/main_window/main_window.hpp"

#include <QApplication>
#include <QStandardPaths>

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: autosave_writer ORGANISATION APPLICATION CELL_FILE MASS\n");
    return 2;
  }
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QStandardPaths::setTestModeEnabled(true);
  QApplication::setOrganizationName(QString::fromLocal8Bit(argv[1]));
  QApplication::setApplicationName(QString::fromLocal8Bit(argv[2]));
  QApplication app(argc, argv);
  cablecell::widgets::MainWindow window;
  if (!window.openFile(QString::fromLocal8Bit(argv[3]))) return 3;
  if (!window.document()->setProperty({cablecell::widgets::ElementKind::Platform, {}}, "mass",
                                      QString::fromLocal8Bit(argv[4]).toDouble()))
    return 4;
  window.autosaveNow();
  std::printf("%s\n", window.autosavePath().toLocal8Bit().constData());
  std::fflush(stdout);
  // No destructor, no close: whatever a crash would leave stays.
  std::_Exit(0);
}
