// SPDX-License-Identifier: GPL-3.0-or-later
// File → Export: the controller package (docs/export-format.md) of the document's trajectory
// analysis. The export itself is a plain function of the document so that the main window runs
// it off the GUI thread and tests call it directly; the dialog only gathers the choices.
#pragma once

#include "cablecell/analysis/controller_export.hpp"
#include "cablecell/compute/progress.hpp"

#include <QDialog>
#include <QString>

class QCheckBox;
class QComboBox;
class QLineEdit;

namespace cablecell::widgets {

class CellDocument;

struct ControllerExportChoice {
  analysis::Strategy strategy = analysis::Strategy::Online;
  bool ros2 = false;
  QString folder;
};

// What the export needs, taken from the document on the GUI thread: the analysis (shared, read
// only) and a copy of the cell. Empty `refusal` when it can go ahead.
struct ControllerExportJob {
  model::Cell cell;
  std::shared_ptr<const void> keep_alive;  // holds the analysis while a worker reads it
  const analysis::TrajectoryStudy* study = nullptr;
  QString source;
  QString refusal;  // no analysis, a stale one, no folder
};
ControllerExportJob prepare_controller_export(const CellDocument& document,
                                              const ControllerExportChoice& choice);

struct ControllerExportOutcome {
  bool ok = false;
  QString message;  // what was written, or why not
};
// analysis::export_controller_package in the designer's words. Safe in a worker thread: touches
// no Qt object.
ControllerExportOutcome run_controller_export(const ControllerExportJob& job,
                                              const ControllerExportChoice& choice,
                                              compute::ProgressSink& progress);
ControllerExportOutcome run_controller_export(const ControllerExportJob& job,
                                              const ControllerExportChoice& choice);

class ControllerExportDialog : public QDialog {
  Q_OBJECT

 public:
  explicit ControllerExportDialog(QWidget* parent = nullptr);
  [[nodiscard]] ControllerExportChoice choice() const;
  void setChoice(const ControllerExportChoice& choice);

 private:
  QComboBox* mode_ = nullptr;
  QCheckBox* ros2_ = nullptr;
  QLineEdit* folder_ = nullptr;
};

}  // namespace cablecell::widgets
