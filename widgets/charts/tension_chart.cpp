// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/charts/tension_chart.hpp"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QValueAxis>

#include <algorithm>

namespace cablecell::widgets {

TensionChart::TensionChart(QWidget* parent) : QChartView(parent) {
  setObjectName(QStringLiteral("tensionChart"));
  auto* chart = new QChart();
  chart->legend()->hide();
  chart->setTitle(tr("Cable tensions"));
  chart->setAnimationOptions(QChart::NoAnimation);  // the chart follows a drag
  chart->setMargins(QMargins(4, 4, 4, 4));
  bars_ = new QBarSet(tr("τ"));
  series_ = new QBarSeries();
  series_->append(bars_);
  chart->addSeries(series_);
  categories_ = new QBarCategoryAxis();
  values_ = new QValueAxis();
  values_->setTitleText(tr("N"));
  values_->setLabelFormat(QStringLiteral("%.0f"));
  chart->addAxis(categories_, Qt::AlignBottom);
  chart->addAxis(values_, Qt::AlignLeft);
  series_->attachAxis(categories_);
  series_->attachAxis(values_);
  setChart(chart);
  setRenderHint(QPainter::Antialiasing);
  setMinimumHeight(160);
}

void TensionChart::setCableIds(const QStringList& ids) {
  if (ids == ids_) return;
  ids_ = ids;
  categories_->clear();
  QStringList shortened;
  for (const QString& id : ids) shortened << QString(id).remove(QStringLiteral("cable-"));
  categories_->append(shortened);
  bars_->remove(0, bars_->count());
  for (int i = 0; i < ids.size(); ++i) bars_->append(0.0);
}

void TensionChart::setEvaluation(const PoseEvaluation& evaluation) {
  const int n = static_cast<int>(evaluation.tension_min.size());
  if (bars_->count() != n) {
    bars_->remove(0, bars_->count());
    for (int i = 0; i < n; ++i) bars_->append(0.0);
  }
  double top = 0;
  for (double t : evaluation.tension_max) top = std::max(top, t);
  values_->setRange(0.0, top > 0 ? top * 1.05 : 1.0);
  const bool feasible = evaluation.status == PoseEvaluation::Status::Feasible;
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    bars_->replace(i, feasible && u < evaluation.tension.size() ? evaluation.tension[u] : 0.0);
  }
  QChart* c = chart();
  switch (evaluation.status) {
    case PoseEvaluation::Status::Feasible:
      bars_->setColor(QColor(60, 110, 200));
      c->setTitle(evaluation.stiffness.isEmpty()
                      ? tr("Cable tensions (%1)").arg(evaluation.message)
                      : tr("Cable tensions (%1); %2").arg(evaluation.message, evaluation.stiffness));
      c->setTitleBrush(QBrush(Qt::black));
      break;
    case PoseEvaluation::Status::Infeasible:
      bars_->setColor(QColor(220, 20, 20));
      c->setTitle(tr("Infeasible: %1").arg(evaluation.message));
      c->setTitleBrush(QBrush(QColor(180, 0, 0)));
      break;
    case PoseEvaluation::Status::NotComputed:
      bars_->setColor(QColor(140, 140, 140));
      c->setTitle(tr("Not computed: %1").arg(evaluation.message));
      c->setTitleBrush(QBrush(QColor(90, 90, 90)));
      break;
  }
}

}  // namespace cablecell::widgets
