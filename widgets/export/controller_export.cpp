// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/export/controller_export.hpp"

#include "widgets/analysis/trajectory_analysis.hpp"
#include "widgets/document/cell_document.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>

namespace cablecell::widgets {

ControllerExportJob prepare_controller_export(const CellDocument& document,
                                              const ControllerExportChoice& choice) {
  ControllerExportJob job;
  const std::shared_ptr<const TrajectoryAnalysis> held = stored_trajectory_analysis(document);
  if (!held) {
    job.refusal =
        QObject::tr("There is no trajectory analysis to export: run Jobs → Analyse the trajectory first.");
    return job;
  }
  if (document.isStale(document.results().trajectory)) {
    job.refusal = QObject::tr(
        "The trajectory analysis is stale: the cell changed after it was computed. "
        "Run the trajectory analysis again, then export.");
    return job;
  }
  if (choice.folder.trimmed().isEmpty()) {
    job.refusal = QObject::tr("Choose the folder to write the controller package into.");
    return job;
  }
  job.cell = document.cell();
  job.keep_alive = held;
  job.study = &held->study;
  job.source = document.filePath().isEmpty() ? document.displayName() : document.filePath();
  return job;
}

ControllerExportOutcome run_controller_export(const ControllerExportJob& job,
                                              const ControllerExportChoice& choice,
                                              compute::ProgressSink& progress) {
  ControllerExportOutcome out;
  if (!job.refusal.isEmpty() || job.study == nullptr) {
    out.message = job.refusal;
    return out;
  }
  analysis::ControllerPackageOptions options;
  options.strategy = choice.strategy;
  options.ros2 = choice.ros2;
  options.source = job.source.toStdString();
  options.generator = "cablecell designer";
  const analysis::ExportResult written = analysis::export_controller_package(
      job.cell, *job.study, options, choice.folder.toStdString(), progress);
  const QString why = QString::fromStdString(written.message);
  switch (written.status) {
    case analysis::ExportResult::Status::Refused:
      out.message = QObject::tr("Export refused: %1").arg(why);
      return out;
    case analysis::ExportResult::Status::WriteFailed:
      out.message = QObject::tr("Export failed: %1").arg(why);
      return out;
    case analysis::ExportResult::Status::Written:
      break;
  }
  out.ok = true;
  out.message = QObject::tr("Exported %1 setpoints (%2) to %3")
                    .arg(written.rows)
                    .arg(QString::fromLatin1(analysis::to_string(choice.strategy)))
                    .arg(choice.folder);
  return out;
}

ControllerExportOutcome run_controller_export(const ControllerExportJob& job,
                                              const ControllerExportChoice& choice) {
  compute::NullProgress progress;
  return run_controller_export(job, choice, progress);
}

ControllerExportDialog::ControllerExportDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Export controller package"));
  mode_ = new QComboBox(this);
  mode_->addItem(tr("Online reconfiguration (from r_opt)"), static_cast<int>(analysis::Strategy::Online));
  mode_->addItem(tr("Fixed at r_opt (offline)"), static_cast<int>(analysis::Strategy::FixedAtROpt));
  mode_->addItem(tr("Fixed at r_min"), static_cast<int>(analysis::Strategy::FixedAtRMin));
  ros2_ = new QCheckBox(tr("Also write a ROS 2 JointTrajectory (trajectory.yaml)"), this);
  folder_ = new QLineEdit(this);
  folder_->setPlaceholderText(tr("a new or empty folder, or a previous package"));
  auto* browse = new QPushButton(tr("Browse..."), this);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString dir =
        QFileDialog::getExistingDirectory(this, tr("Controller package folder"), folder_->text());
    if (!dir.isEmpty()) folder_->setText(dir);
  });
  auto* folder_row = new QHBoxLayout;
  folder_row->addWidget(folder_, 1);
  folder_row->addWidget(browse);
  auto* form = new QFormLayout(this);
  form->addRow(tr("Case"), mode_);
  form->addRow(tr("Folder"), folder_row);
  form->addRow(QString(), ros2_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

ControllerExportChoice ControllerExportDialog::choice() const {
  ControllerExportChoice c;
  c.strategy = static_cast<analysis::Strategy>(mode_->currentData().toInt());
  c.ros2 = ros2_->isChecked();
  c.folder = folder_->text().trimmed();
  return c;
}

void ControllerExportDialog::setChoice(const ControllerExportChoice& c) {
  mode_->setCurrentIndex(mode_->findData(static_cast<int>(c.strategy)));
  ros2_->setChecked(c.ros2);
  folder_->setText(c.folder);
}

}  // namespace cablecell::widgets
