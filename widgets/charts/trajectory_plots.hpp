// The trajectory analysis plotted (Qt Charts), one tab each: cable tensions against time with
// the τ_min..τ_max band (the mode played), r(t) of online reconfiguration with the bounds, the
// cumulative energy of the three modes, their instantaneous power, and the sum of tensions at
// the boundary poses for r_min and r_opt. The time plots carry the playback cursor and seek on
// click; the current tab exports to PNG or SVG.
#pragma once

#include "widgets/analysis/trajectory_analysis.hpp"

#include <QWidget>

#include <memory>
#include <vector>

class QLineSeries;
class QPushButton;
class QTabWidget;

namespace cablecell::widgets {

class AnalysisChart;

class TrajectoryPlots : public QWidget {
  Q_OBJECT

 public:
  enum Plot { Tensions, Parameters, Energy, Power, BoundarySums, PlotCount };

  explicit TrajectoryPlots(QWidget* parent = nullptr);

  void setAnalysis(std::shared_ptr<const TrajectoryAnalysis> analysis);
  [[nodiscard]] AnalysisChart* chart(Plot plot) const { return charts_[plot]; }
  [[nodiscard]] QTabWidget* tabs() const { return tabs_; }
  [[nodiscard]] PlaybackMode mode() const { return mode_; }
  // File names without extension for each plot ("tensions", "parameters", ...).
  static QString fileStem(Plot plot);

 public slots:
  void setMode(cablecell::widgets::PlaybackMode mode);
  void setCursorTime(double time);
  void exportCurrent(const QString& format);  // asks for a file; "png" or "svg"

 signals:
  void seekRequested(double time);
  void exported(const QString& path);
  void exportFailed(const QString& reason);

 private:
  void fillTensions();
  void showTensionsOfMode();
  void fillParameters();
  void fillEnergy();
  void fillPower();
  void fillBoundarySums();

  std::shared_ptr<const TrajectoryAnalysis> analysis_;
  PlaybackMode mode_ = PlaybackMode::Online;
  QTabWidget* tabs_ = nullptr;
  AnalysisChart* charts_[PlotCount] = {};
  std::vector<QLineSeries*> tension_series_;  // per cable, owned by the tensions chart
};

}  // namespace cablecell::widgets
