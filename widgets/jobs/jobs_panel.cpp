// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/jobs/jobs_panel.hpp"

#include "widgets/jobs/job_runner.hpp"

#include <QHeaderView>
#include <QProgressBar>
#include <QPushButton>

#include <cmath>

namespace cablecell::widgets {

JobsPanel::JobsPanel(QWidget* parent) : QTreeWidget(parent) {
  setObjectName(QStringLiteral("jobsPanel"));
  setColumnCount(4);
  setHeaderLabels({tr("Job"), tr("Progress"), tr("State"), QString()});
  setRootIsDecorated(false);
  header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  header()->setSectionResizeMode(1, QHeaderView::Stretch);
  header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  header()->setSectionResizeMode(3, QHeaderView::ResizeToContents);
}

void JobsPanel::setRunner(JobRunner* runner) {
  if (runner_) disconnect(runner_, nullptr, this, nullptr);
  runner_ = runner;
  if (!runner_) return;
  connect(runner_, &JobRunner::jobStarted, this, &JobsPanel::addJob);
  connect(runner_, &JobRunner::jobProgress, this, [this](int id, double, const QString&) { updateJob(id); });
  connect(runner_, &JobRunner::jobFinished, this, &JobsPanel::updateJob);
  connect(runner_, &JobRunner::staleChanged, this, &JobsPanel::updateStale);
}

void JobsPanel::addJob(int id) {
  Row row;
  row.item = new QTreeWidgetItem(this);
  row.bar = new QProgressBar(this);
  row.bar->setRange(0, 1000);
  row.bar->setTextVisible(true);
  row.cancel = new QPushButton(tr("Cancel"), this);
  row.cancel->setObjectName(QString("cancelJob%1").arg(id));
  connect(row.cancel, &QPushButton::clicked, this, [this, id] {
    if (runner_) runner_->cancel(id);
  });
  setItemWidget(row.item, 1, row.bar);
  setItemWidget(row.item, 3, row.cancel);
  rows_[id] = row;
  updateJob(id);
  scrollToItem(row.item);
}

void JobsPanel::updateJob(int id) {
  const auto it = rows_.find(id);
  if (it == rows_.end() || !runner_) return;
  const JobInfo* info = runner_->info(id);
  if (!info) return;
  Row& row = it->second;
  row.item->setText(0, info->name);
  row.bar->setValue(static_cast<int>(std::lround(info->progress * 1000)));
  row.bar->setFormat(info->stage.isEmpty() ? QStringLiteral("%p%") : info->stage + QStringLiteral(" %p%"));
  QString state = QString::fromLatin1(to_string(info->state));
  if (info->state != JobState::Running) state += QString(" (%1 s)").arg(info->seconds, 0, 'f', 2);
  if (info->state == JobState::Failed) state += ": " + info->error;
  if (runner_->isStale(id)) state += tr(", stale: the cell changed");
  row.item->setText(2, state);
  row.item->setToolTip(2, state);
  row.cancel->setEnabled(info->state == JobState::Running);
}

void JobsPanel::updateStale() {
  for (const auto& [id, row] : rows_) updateJob(id);
}

QProgressBar* JobsPanel::progressBar(int id) const {
  const auto it = rows_.find(id);
  return it == rows_.end() ? nullptr : it->second.bar;
}

QPushButton* JobsPanel::cancelButton(int id) const {
  const auto it = rows_.find(id);
  return it == rows_.end() ? nullptr : it->second.cancel;
}

QString JobsPanel::stateText(int id) const {
  const auto it = rows_.find(id);
  return it == rows_.end() ? QString() : it->second.item->text(2);
}

}  // namespace cablecell::widgets
