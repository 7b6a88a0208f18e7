// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/analysis/results_panel.hpp"

#include "cablecell/analysis/report.hpp"

#include "widgets/analysis/trajectory_analysis.hpp"
#include "widgets/document/cell_document.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace cablecell::widgets {

namespace {

QString kilojoules(double joules) { return QString::number(joules / 1e3, 'f', 1); }
QString percent(double fraction) { return QString::number(fraction * 100.0, 'f', 2) + QStringLiteral(" %"); }
QString seconds(double s) { return QString::number(s, 'f', 3); }

}  // namespace

ResultsPanel::ResultsPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("resultsPanel"));
  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout();
  trajectory_ = new QComboBox(this);
  trajectory_->setObjectName(QStringLiteral("trajectoryChoice"));
  analyse_ = new QPushButton(tr("Analyse"), this);
  analyse_->setToolTip(
      tr("Bounds, offline optimum r_opt, energies at r_min, at r_opt and at the trajectory's own "
         "optimum, online reconfiguration"));
  top->addWidget(new QLabel(tr("Trajectory"), this));
  top->addWidget(trajectory_, 1);
  top->addWidget(analyse_);
  layout->addLayout(top);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  table_ = new QTableWidget(0, 3, this);
  table_->setObjectName(QStringLiteral("resultsTable"));
  table_->setHorizontalHeaderLabels({tr("Quantity"), tr("Ours"), tr("Paper")});
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  layout->addWidget(table_, 1);
  connect(analyse_, &QPushButton::clicked, this, [this] { emit analyseRequested(selectedTrajectory()); });
  updateResults();
}

void ResultsPanel::setDocument(CellDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_) {
    connect(document_, &CellDocument::cellChanged, this, &ResultsPanel::updateTrajectories);
    connect(document_, &CellDocument::resultsChanged, this, &ResultsPanel::updateResults);
  }
  updateTrajectories();
  updateResults();
}

QString ResultsPanel::selectedTrajectory() const { return trajectory_->currentData().toString(); }

void ResultsPanel::updateTrajectories() {
  const QString current = selectedTrajectory();
  trajectory_->clear();
  if (document_) {
    for (const auto& t : document_->cell().trajectories) {
      const QString id = QString::fromStdString(t.id);
      trajectory_->addItem(
          t.name.empty() ? id : QStringLiteral("%1 (%2)").arg(QString::fromStdString(t.name), id), id);
    }
  }
  const int keep = trajectory_->findData(current);
  if (keep >= 0) trajectory_->setCurrentIndex(keep);
  analyse_->setEnabled(trajectory_->count() > 0);
}

void ResultsPanel::addRow(const QString& quantity, const QString& ours, const QString& paper) {
  const int row = table_->rowCount();
  table_->insertRow(row);
  table_->setItem(row, 0, new QTableWidgetItem(quantity));
  auto* value = new QTableWidgetItem(ours);
  value->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  table_->setItem(row, 1, value);
  table_->setItem(row, 2, new QTableWidgetItem(paper));
}

QString ResultsPanel::value(const QString& quantity) const {
  for (int row = 0; row < table_->rowCount(); ++row) {
    if (table_->item(row, 0)->text() == quantity) return table_->item(row, 1)->text();
  }
  return {};
}

void ResultsPanel::updateResults() {
  table_->setRowCount(0);
  const std::shared_ptr<const TrajectoryAnalysis> held =
      document_ ? stored_trajectory_analysis(*document_) : nullptr;
  if (!held) {
    status_->setText(tr("No trajectory analysed yet."));
    return;
  }
  const TrajectoryAnalysis& analysis = *held;
  const analysis::TrajectoryStudy& report = analysis.study;
  QString status = tr("Trajectory \"%1\": %2")
                       .arg(QString::fromStdString(report.trajectory_id),
                            QString::fromLatin1(analysis::to_string(report.status)));
  if (!report.message.empty()) status += QStringLiteral(" — ") + QString::fromStdString(report.message);
  if (document_->isStale(document_->results().trajectory))
    status += tr(" (stale: the cell changed after this analysis)");
  status_->setText(status);
  status_->setStyleSheet(document_->isStale(document_->results().trajectory) || !report.complete()
                             ? QStringLiteral("color: #a00020")
                             : QString());

  // The paper's column only means something for the paper's cell.
  const bool paper = report.cell_id == "paper-2014";
  using P = analysis::PaperNumbers;
  for (std::size_t k = 0; k < report.parameter_ids.size(); ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    const QString id = QString::fromStdString(report.parameter_ids[k]);
    if (K < report.bounds.lower.size()) {
      addRow(tr("%1 min (m)").arg(id), QString::number(report.bounds.lower[K], 'f', 3));
      addRow(tr("%1 max (m)").arg(id), QString::number(report.bounds.upper[K], 'f', 3));
    }
    if (report.offline.ok && K < report.offline.r_opt.size())
      addRow(tr("%1 opt (m)").arg(id), QString::number(report.offline.r_opt[K], 'f', 3));
    if (report.trajectory_optimum.ok && K < report.trajectory_optimum.r.size())
      addRow(tr("%1 trajectory opt (m)").arg(id), QString::number(report.trajectory_optimum.r[K], 'f', 3));
  }
  // The paper's r_opt minimises the sum of tensions; the cell may ask for the compliance instead.
  if (report.offline.ok)
    addRow(tr("r_opt minimises"), report.offline.pose_criterion == model::OfflineCriterion::Compliance
                                      ? tr("compliance at the boundary poses")
                                      : tr("sum of tensions at the boundary poses"));
  if (!report.at_r_min.samples.empty())
    addRow(tr("E at r_min (kJ)"), kilojoules(report.at_r_min.total),
           paper ? kilojoules(P::energy_r_min) : QString());
  if (!report.at_r_opt.samples.empty())
    addRow(tr("E at r_opt (kJ)"), kilojoules(report.at_r_opt.total),
           paper ? kilojoules(P::energy_r_opt) : QString());
  // The trajectory's own offline optimum, fixed in B_r (the application the paper's conclusion
  // names, so the paper has no number for it).
  if (report.trajectory_optimum.ok)
    addRow(tr("E at the trajectory optimum (kJ)"), kilojoules(report.trajectory_optimum.energy.total));
  else if (!report.trajectory_optimum.message.empty())
    addRow(tr("E at the trajectory optimum (kJ)"), tr("not found"));
  if (!report.online.energy.samples.empty()) {
    addRow(tr("E online (kJ)"), kilojoules(report.online.energy.total),
           paper ? kilojoules(P::energy_online) : QString());
    addRow(tr("Saving r_min → r_opt"), percent(report.saving_offline),
           paper ? percent(P::saving_offline) : QString());
    addRow(tr("Saving r_opt → online"), percent(report.saving_online),
           paper ? percent(P::saving_online) : QString());
  }
  if (report.trajectory_optimum.ok)
    addRow(tr("Saving r_opt → trajectory optimum"), percent(report.saving_trajectory_optimum));
  addRow(tr("Samples"), QString::number(analysis.sample_count()));
  addRow(tr("Duration (s)"), QString::number(analysis.duration(), 'f', 2));
  const auto& s = report.seconds;
  addRow(tr("Time: r_max (s)"), seconds(s.upper_bounds), paper ? QStringLiteral("≈ 120") : QString());
  addRow(tr("Time: bounds (s)"), seconds(s.bounds), paper ? QStringLiteral("2400–3000") : QString());
  addRow(tr("Time: offline (s)"), seconds(s.offline));
  addRow(tr("Time: trajectory (s)"), seconds(s.trajectory));
  addRow(tr("Time: energies at r_min, r_opt (s)"), seconds(s.fixed_energies));
  addRow(tr("Time: trajectory optimum (s)"), seconds(s.trajectory_optimum));
  addRow(tr("Time: online (s)"), seconds(s.online));
  addRow(tr("Time: online per sample, median (ms)"), QString::number(s.online_sample_median * 1e3, 'f', 3),
         paper ? QStringLiteral("30–40") : QString());
  addRow(tr("Time: online per sample, max (ms)"), QString::number(s.online_sample_max * 1e3, 'f', 3));
  addRow(tr("Time: total (s)"), seconds(s.total));
}

}  // namespace cablecell::widgets
