// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/charts/trajectory_plots.hpp"

#include "widgets/charts/analysis_chart.hpp"

#include <QAreaSeries>
#include <QChart>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLineSeries>
#include <QPushButton>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace cablecell::widgets {

namespace {

// Qt's default series palette is lost when series are rebuilt; fixed colours keep a cable's
// colour the same in every mode.
QColor series_color(std::size_t k) {
  static const QColor colors[] = {QColor(31, 119, 180),  QColor(255, 127, 14),  QColor(44, 160, 44),
                                  QColor(214, 39, 40),   QColor(148, 103, 189), QColor(140, 86, 75),
                                  QColor(227, 119, 194), QColor(127, 127, 127), QColor(188, 189, 34),
                                  QColor(23, 190, 207)};
  return colors[k % std::size(colors)];
}

QColor mode_color(Strategy mode) {
  switch (mode) {
    case Strategy::FixedAtRMin:
      return QColor(200, 60, 40);
    case Strategy::FixedAtROpt:
      return QColor(40, 110, 200);
    case Strategy::Online:
      break;
  }
  return QColor(30, 150, 70);
}

QLineSeries* line(const QString& name, const QColor& color, qreal width = 1.2,
                  Qt::PenStyle style = Qt::SolidLine) {
  auto* series = new QLineSeries();
  series->setName(name);
  series->setPen(QPen(color, width, style));
  return series;
}

// A range with a little room, never empty.
void set_range(QValueAxis* axis, double lo, double hi, double pad = 0.05) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = 0;
    hi = 1;
  }
  if (hi <= lo) {
    const double half = std::max(std::abs(lo) * 0.05, 0.5);
    lo -= half;
    hi += half;
  }
  const double room = (hi - lo) * pad;
  axis->setRange(lo - room, hi + room);
  axis->applyNiceNumbers();
}

// Ticks every 1, 2 or 5 times a power of ten, about eight over `span`, from 0.
void set_round_ticks(QValueAxis* axis, double span) {
  const double raw = std::max(span, 1e-3) / 8.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = decade;
  for (const double factor : {1.0, 2.0, 5.0, 10.0}) {
    if (factor * decade >= raw) {
      step = factor * decade;
      break;
    }
  }
  axis->setTickType(QValueAxis::TicksDynamic);
  axis->setTickAnchor(0.0);
  axis->setTickInterval(step);
}

// [0, end] exactly (the cursor and seeking work in these seconds), ticks at round seconds.
void set_time_range(QValueAxis* axis, double end) {
  axis->setRange(0.0, end > 0 ? end : 1.0);
  set_round_ticks(axis, end);
}

}  // namespace

QString TrajectoryPlots::fileStem(Plot plot) {
  switch (plot) {
    case Tensions:
      return QStringLiteral("tensions");
    case Parameters:
      return QStringLiteral("parameters");
    case Energy:
      return QStringLiteral("energy");
    case Power:
      return QStringLiteral("power");
    case BoundarySums:
      return QStringLiteral("boundary-tension-sums");
    case PlotCount:
      break;
  }
  return QStringLiteral("plot");
}

TrajectoryPlots::TrajectoryPlots(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("trajectoryPlots"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  tabs_ = new QTabWidget(this);
  charts_[Tensions] = new AnalysisChart(QStringLiteral("tensionsPlot"), tr("Cable tensions"), tr("t (s)"),
                                        tr("τ (N)"), true, this);
  charts_[Parameters] =
      new AnalysisChart(QStringLiteral("parametersPlot"), tr("r(t), online reconfiguration"), tr("t (s)"),
                        tr("r (m)"), true, this);
  charts_[Energy] = new AnalysisChart(QStringLiteral("energyPlot"), tr("Cumulative energy"), tr("t (s)"),
                                      tr("E (kJ)"), true, this);
  charts_[Power] = new AnalysisChart(QStringLiteral("powerPlot"), tr("Instantaneous power E_on(s) / Δt"),
                                     tr("t (s)"), tr("P (kW)"), true, this);
  charts_[BoundarySums] =
      new AnalysisChart(QStringLiteral("boundarySumsPlot"), tr("Sum of tensions at the boundary poses"),
                        tr("boundary pose"), tr("Σ τ (kN)"), false, this);
  tabs_->addTab(charts_[Tensions], tr("Tensions"));
  tabs_->addTab(charts_[Parameters], tr("r(t)"));
  tabs_->addTab(charts_[Energy], tr("Energy"));
  tabs_->addTab(charts_[Power], tr("Power"));
  tabs_->addTab(charts_[BoundarySums], tr("Boundary poses"));
  layout->addWidget(tabs_, 1);
  auto* buttons = new QHBoxLayout();
  auto* png = new QPushButton(tr("Export PNG…"), this);
  auto* svg = new QPushButton(tr("Export SVG…"), this);
  png->setObjectName(QStringLiteral("exportPng"));
  svg->setObjectName(QStringLiteral("exportSvg"));
  buttons->addStretch(1);
  buttons->addWidget(png);
  buttons->addWidget(svg);
  layout->addLayout(buttons);
  connect(png, &QPushButton::clicked, this, [this] { exportCurrent(QStringLiteral("png")); });
  connect(svg, &QPushButton::clicked, this, [this] { exportCurrent(QStringLiteral("svg")); });
  for (AnalysisChart* chart : charts_)
    connect(chart, &AnalysisChart::seekRequested, this, &TrajectoryPlots::seekRequested);
  step_timer_ = new QTimer(this);
  step_timer_->setSingleShot(true);
  step_timer_->setInterval(0);
  connect(step_timer_, &QTimer::timeout, this, &TrajectoryPlots::runSteps);
}

void TrajectoryPlots::setAnalysis(std::shared_ptr<const TrajectoryAnalysis> analysis) {
  analysis_ = std::move(analysis);
  steps_.clear();
  longest_step_ms_ = 0;
  // The tab in view first: it is the one the user is looking at.
  const std::function<void()> fills[PlotCount] = {[this] { fillTensions(); }, [this] { fillParameters(); },
                                                  [this] { fillEnergy(); }, [this] { fillPower(); },
                                                  [this] { fillBoundarySums(); }};
  const int shown = std::clamp(tabs_->currentIndex(), 0, PlotCount - 1);
  fills[shown]();
  for (int p = 0; p < PlotCount; ++p) {
    if (p != shown) fills[p]();
  }
  if (deferred_) {
    step_timer_->start();
  } else {
    finishFilling();
  }
}

void TrajectoryPlots::runSteps() {
  // A few cheap steps per turn, but never a second one after 8 ms: the loop stays responsive.
  QElapsedTimer turn;
  turn.start();
  while (!steps_.empty() && turn.nsecsElapsed() < 8'000'000) {
    QElapsedTimer timer;
    timer.start();
    const std::function<void()> step = std::move(steps_.front());
    steps_.pop_front();
    step();
    longest_step_ms_ = std::max(longest_step_ms_, static_cast<double>(timer.nsecsElapsed()) * 1e-6);
  }
  if (!steps_.empty()) step_timer_->start();
}

void TrajectoryPlots::finishFilling() {
  step_timer_->stop();
  while (!steps_.empty()) runSteps();
  step_timer_->stop();
}

void TrajectoryPlots::setMode(Strategy mode) {
  if (mode == mode_) return;
  mode_ = mode;
  showTensionsOfMode();
  if (deferred_) {
    step_timer_->start();
  } else {
    finishFilling();
  }
}

void TrajectoryPlots::setCursorTime(double time) {
  for (AnalysisChart* chart : charts_) chart->setCursorTime(time);
}

void TrajectoryPlots::fillTensions() {
  queue([this] { fillTensionsNow(); });
  showTensionsOfMode();
}

void TrajectoryPlots::fillTensionsNow() {
  AnalysisChart* chart = charts_[Tensions];
  chart->clearData();
  tension_series_.clear();
  if (!analysis_) {
    chart->chart()->setTitle(tr("Cable tensions"));
    return;
  }
  const double end = analysis_->duration();
  // One band per distinct pair of limits (one for a cell with a single cable type).
  std::set<std::pair<double, double>> limits;
  for (std::size_t i = 0; i < analysis_->tension_min.size(); ++i)
    limits.emplace(analysis_->tension_min[i], analysis_->tension_max[i]);
  for (const auto& [t_min, t_max] : limits) {
    auto* lower = new QLineSeries();
    auto* upper = new QLineSeries();
    lower->append({{0.0, t_min}, {end, t_min}});
    upper->append({{0.0, t_max}, {end, t_max}});
    auto* band = new QAreaSeries(upper, lower);
    upper->setParent(band);  // the band owns its edges
    lower->setParent(band);
    band->setName(tr("τ_min..τ_max (%1..%2 N)").arg(t_min, 0, 'f', 0).arg(t_max, 0, 'f', 0));
    band->setBrush(QColor(60, 180, 90, 40));
    band->setPen(QPen(QColor(60, 150, 80), 1.0, Qt::DashLine));
    chart->addSeries(band);
  }
  const auto& ids = analysis_->study.cable_ids;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    QLineSeries* series = line(QString::fromStdString(ids[i]), series_color(i));
    chart->addSeries(series);
    tension_series_.push_back(series);
  }
  set_time_range(chart->xAxis(), end);
}

void TrajectoryPlots::showTensionsOfMode() {
  // Only the points change with the mode: replacing them is much cheaper than new series. One
  // step per cable; the range first, from the data.
  queue([this] {
    AnalysisChart* chart = charts_[Tensions];
    chart->chart()->setTitle(tr("Cable tensions, %1").arg(to_display_string(mode_)));
    if (!analysis_) return;
    double hi = 0;
    for (const double t_max : analysis_->tension_max) hi = std::max(hi, t_max);
    for (const auto& s : analysis_->energy_of(mode_).samples) {
      if (!s.feasible) break;
      for (Eigen::Index i = 0; i < s.tension.size(); ++i) hi = std::max(hi, s.tension[i]);
    }
    set_range(chart->yAxis(), 0.0, hi, 0.0);
  });
  const std::size_t cables = analysis_ ? analysis_->study.cable_ids.size() : 0;
  for (std::size_t i = 0; i < cables; ++i) {
    queue([this, i] {
      if (!analysis_ || i >= tension_series_.size()) return;
      const auto& energy = analysis_->energy_of(mode_);
      QList<QPointF> points;
      points.reserve(static_cast<qsizetype>(energy.samples.size()));
      for (const auto& s : energy.samples) {
        if (!s.feasible || static_cast<Eigen::Index>(i) >= s.tension.size()) break;
        points.append({s.time, s.tension[static_cast<Eigen::Index>(i)]});
      }
      tension_series_[i]->replace(points);
    });
  }
}

void TrajectoryPlots::fillParameters() {
  queue([this] {
    AnalysisChart* chart = charts_[Parameters];
    chart->clearData();
    if (!analysis_) return;
    const auto& report = analysis_->study;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& s : report.online.energy.samples) {
      for (Eigen::Index k = 0; k < s.r.size(); ++k) {
        lo = std::min(lo, s.r[k]);
        hi = std::max(hi, s.r[k]);
      }
    }
    if (report.bounds.certified()) {
      for (Eigen::Index k = 0; k < report.bounds.lower.size(); ++k) {
        lo = std::min(lo, report.bounds.lower[k]);
        hi = std::max(hi, report.bounds.upper[k]);
      }
    }
    set_time_range(chart->xAxis(), analysis_->duration());
    set_range(chart->yAxis(), lo, hi);
  });
  const std::size_t parameters = analysis_ ? analysis_->study.parameter_ids.size() : 0;
  for (std::size_t k = 0; k < parameters; ++k) {
    queue([this, k] {
      if (!analysis_) return;
      AnalysisChart* chart = charts_[Parameters];
      const auto& report = analysis_->study;
      const auto K = static_cast<Eigen::Index>(k);
      const QString id = QString::fromStdString(report.parameter_ids[k]);
      QList<QPointF> points;
      points.reserve(static_cast<qsizetype>(report.online.energy.samples.size()));
      for (const auto& s : report.online.energy.samples) {
        if (K >= s.r.size()) break;
        points.append({s.time, s.r[K]});
      }
      // Attached while empty, then filled: the chart lays the long series out once.
      QLineSeries* series = line(id, series_color(k), 1.6);
      chart->addSeries(series);
      series->replace(points);
      if (K < report.bounds.lower.size() && report.bounds.certified()) {
        for (const bool upper : {false, true}) {
          const double value = upper ? report.bounds.upper[K] : report.bounds.lower[K];
          QLineSeries* bound =
              line(tr("%1 %2").arg(id, upper ? QStringLiteral("max") : QStringLiteral("min")),
                   series_color(k), 1.0, Qt::DashLine);
          bound->append({{0.0, value}, {analysis_->duration(), value}});
          chart->addSeries(bound, false);
        }
      }
    });
  }
}

namespace {

QList<QPointF> cumulative_energy_points(const TrajectoryAnalysis& analysis, Strategy mode) {
  const auto& samples = analysis.energy_of(mode).samples;
  const auto& cumulative = analysis.cumulative_energy[static_cast<std::size_t>(mode)];
  QList<QPointF> points;
  points.reserve(static_cast<qsizetype>(samples.size()));
  for (std::size_t s = 0; s < samples.size() && s < cumulative.size(); ++s) {
    if (!samples[s].feasible) break;
    points.append({samples[s].time, cumulative[s] / 1e3});
  }
  return points;
}

QList<QPointF> power_points(const TrajectoryAnalysis& analysis, Strategy mode) {
  const auto& samples = analysis.energy_of(mode).samples;
  const double dt = analysis.sample_time();
  QList<QPointF> points;
  points.reserve(static_cast<qsizetype>(samples.size()));
  for (std::size_t s = 1; s < samples.size(); ++s) {
    if (!samples[s].feasible) break;
    // The last period can be shorter than dt (the final sample sits at the end time).
    const double period = samples[s].time - samples[s - 1].time;
    points.append({samples[s].time, samples[s].energy / (period > 0 ? period : dt) / 1e3});
  }
  return points;
}

double highest(const QList<QPointF>& points) {
  double hi = 0;
  for (const QPointF& p : points) hi = std::max(hi, p.y());
  return hi;
}

}  // namespace

void TrajectoryPlots::fillEnergy() {
  queue([this] {
    AnalysisChart* chart = charts_[Energy];
    chart->clearData();
    if (!analysis_) return;
    double hi = 0;
    for (const Strategy mode : analysis::kStrategies)
      hi = std::max(hi, highest(cumulative_energy_points(*analysis_, mode)));
    set_time_range(chart->xAxis(), analysis_->duration());
    set_range(chart->yAxis(), 0.0, hi, 0.0);
  });
  if (!analysis_) return;
  for (const Strategy mode : analysis::kStrategies) {
    queue([this, mode] {
      if (!analysis_) return;
      QLineSeries* series = line(to_display_string(mode), mode_color(mode), 1.6);
      charts_[Energy]->addSeries(series);
      series->replace(cumulative_energy_points(*analysis_, mode));
    });
  }
}

void TrajectoryPlots::fillPower() {
  queue([this] {
    AnalysisChart* chart = charts_[Power];
    chart->clearData();
    if (!analysis_) return;
    double hi = 0;
    for (const Strategy mode : analysis::kStrategies)
      hi = std::max(hi, highest(power_points(*analysis_, mode)));
    set_time_range(chart->xAxis(), analysis_->duration());
    set_range(chart->yAxis(), 0.0, hi, 0.0);
  });
  if (!analysis_) return;
  for (const Strategy mode : analysis::kStrategies) {
    queue([this, mode] {
      if (!analysis_) return;
      QLineSeries* series = line(to_display_string(mode), mode_color(mode), 1.0);
      charts_[Power]->addSeries(series);
      series->replace(power_points(*analysis_, mode));
    });
  }
}

void TrajectoryPlots::fillBoundarySums() {
  // A few hundred points at most: one step.
  queue([this] { fillBoundarySumsNow(); });
}

void TrajectoryPlots::fillBoundarySumsNow() {
  AnalysisChart* chart = charts_[BoundarySums];
  chart->clearData();
  if (!analysis_) return;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const auto add = [&](const std::vector<double>& sums, const QString& name, const QColor& color) {
    QLineSeries* series = line(name, color, 1.4);
    series->setPointsVisible(true);
    for (std::size_t k = 0; k < sums.size(); ++k) {
      // A pose infeasible at that configuration has no sum: a gap, not a spike to infinity.
      if (!std::isfinite(sums[k])) continue;
      series->append(static_cast<double>(k + 1), sums[k] / 1e3);
      lo = std::min(lo, sums[k] / 1e3);
      hi = std::max(hi, sums[k] / 1e3);
    }
    chart->addSeries(series);
  };
  add(analysis_->boundary_sum_r_min, tr("r_min"), mode_color(Strategy::FixedAtRMin));
  add(analysis_->boundary_sum_r_opt, tr("r_opt"), mode_color(Strategy::FixedAtROpt));
  const auto n = static_cast<double>(std::max(analysis_->boundary_sum_r_min.size(), std::size_t{1}));
  chart->xAxis()->setRange(0.5, n + 0.5);
  chart->xAxis()->setLabelFormat(QStringLiteral("%.0f"));
  set_round_ticks(chart->xAxis(), n);
  set_range(chart->yAxis(), lo, hi);
}

void TrajectoryPlots::exportCurrent(const QString& format) {
  finishFilling();
  const auto plot = static_cast<Plot>(tabs_->currentIndex());
  AnalysisChart* chart = charts_[plot];
  const bool svg = format == QLatin1String("svg");
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export plot"), fileStem(plot) + (svg ? QStringLiteral(".svg") : QStringLiteral(".png")),
      svg ? tr("SVG pictures (*.svg)") : tr("PNG pictures (*.png)"));
  if (path.isEmpty()) return;
  QString error;
  const bool ok = svg ? chart->exportSvg(path, &error) : chart->exportPng(path, &error);
  if (ok) {
    emit exported(path);
  } else {
    emit exportFailed(error);
  }
}

}  // namespace cablecell::widgets
