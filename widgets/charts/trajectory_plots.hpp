// SPDX-License-Identifier: GPL-3.0-or-later
// The trajectory analysis plotted (Qt Charts), one tab each: cable tensions against time with
// the τ_min..τ_max band (the mode played), r(t) of online reconfiguration with the bounds, the
// cumulative energy of the three modes, their instantaneous power, and the sum of tensions at
// the boundary poses for r_min and r_opt. The time plots carry the playback cursor and seek on
// click; the current tab exports to PNG or SVG.
#pragma once

#include "widgets/analysis/trajectory_analysis.hpp"

#include <QWidget>

#include <deque>
#include <functional>
#include <memory>
#include <vector>

class QLineSeries;
class QPushButton;
class QTabWidget;
class QTimer;

namespace cablecell::widgets {

class AnalysisChart;

class TrajectoryPlots : public QWidget {
  Q_OBJECT

 public:
  enum Plot { Tensions, Parameters, Energy, Power, BoundarySums, PlotCount };

  explicit TrajectoryPlots(QWidget* parent = nullptr);

  void setAnalysis(std::shared_ptr<const TrajectoryAnalysis> analysis);
  // Deferred filling (the main window's): setAnalysis and setMode only queue the work, and the
  // event loop runs it one series at a time, the tab shown first, so that no turn of the loop
  // takes long (a 4181-point series costs ~10-25 ms in Qt Charts). Off by default: the plots are
  // complete when setAnalysis returns.
  void setDeferredFilling(bool deferred) { deferred_ = deferred; }
  // Whether queued work is left; finishFilling() does it now (export, tests).
  [[nodiscard]] bool filling() const { return !steps_.empty(); }
  void finishFilling();
  // The most any one step took since the last setAnalysis (ms), for docs/performance.md.
  [[nodiscard]] double longestStepMilliseconds() const { return longest_step_ms_; }
  [[nodiscard]] AnalysisChart* chart(Plot plot) const { return charts_[plot]; }
  [[nodiscard]] QTabWidget* tabs() const { return tabs_; }
  [[nodiscard]] Strategy mode() const { return mode_; }
  // File names without extension for each plot ("tensions", "parameters", ...).
  static QString fileStem(Plot plot);

 public slots:
  void setMode(cablecell::analysis::Strategy mode);
  void setCursorTime(double time);
  void exportCurrent(const QString& format);  // asks for a file; "png" or "svg"

 signals:
  void seekRequested(double time);
  void exported(const QString& path);
  void exportFailed(const QString& reason);

 private:
  // Each fill queues its steps: clearing and axes first, then one step per series.
  void fillTensions();
  void fillTensionsNow();
  void showTensionsOfMode();
  void fillParameters();
  void fillEnergy();
  void fillPower();
  void fillBoundarySums();
  void fillBoundarySumsNow();
  void queue(std::function<void()> step) { steps_.push_back(std::move(step)); }
  void runSteps();

  bool deferred_ = false;
  std::deque<std::function<void()>> steps_;
  QTimer* step_timer_ = nullptr;
  double longest_step_ms_ = 0;
  std::shared_ptr<const TrajectoryAnalysis> analysis_;
  Strategy mode_ = Strategy::Online;
  QTabWidget* tabs_ = nullptr;
  AnalysisChart* charts_[PlotCount] = {};
  std::vector<QLineSeries*> tension_series_;  // per cable, owned by the tensions chart
};

}  // namespace cablecell::widgets
