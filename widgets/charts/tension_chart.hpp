// SPDX-License-Identifier: GPL-3.0-or-later
// Per-cable tension bars at the shown pose, with the cable limits as the axis range.
// Grey bars: not computed; red title: infeasible.
#pragma once

#include "widgets/document/pose_evaluation.hpp"

#include <QChartView>
#include <QStringList>

class QBarSet;
class QBarSeries;
class QBarCategoryAxis;
class QValueAxis;

namespace cablecell::widgets {

class TensionChart : public QChartView {
  Q_OBJECT

 public:
  explicit TensionChart(QWidget* parent = nullptr);
  void setCableIds(const QStringList& ids);
  [[nodiscard]] const QBarSet* bars() const { return bars_; }

 public slots:
  void setEvaluation(const cablecell::widgets::PoseEvaluation& evaluation);

 private:
  QBarSet* bars_ = nullptr;
  QBarSeries* series_ = nullptr;
  QBarCategoryAxis* categories_ = nullptr;
  QValueAxis* values_ = nullptr;
  QStringList ids_;
};

}  // namespace cablecell::widgets
