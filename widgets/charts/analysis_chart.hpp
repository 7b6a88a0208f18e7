// SPDX-License-Identifier: GPL-3.0-or-later
// One Qt Charts plot of the trajectory analysis: value axes, a vertical cursor at the playback
// time (plots on the trajectory's clock), click or drag in the plot area to seek, and export to
// PNG and SVG (written atomically).
#pragma once

#include <QChartView>
#include <QString>

#include <optional>

class QLineSeries;
class QValueAxis;

namespace cablecell::widgets {

class AnalysisChart : public QChartView {
  Q_OBJECT

 public:
  // `on_time_axis`: x is the trajectory's time (cursor and seeking); otherwise x is anything.
  AnalysisChart(const QString& object_name, const QString& title, const QString& x_title,
                const QString& y_title, bool on_time_axis, QWidget* parent = nullptr);

  [[nodiscard]] QValueAxis* xAxis() const { return x_; }
  [[nodiscard]] QValueAxis* yAxis() const { return y_; }
  [[nodiscard]] bool onTimeAxis() const { return on_time_axis_; }
  // Adds a series on both axes (the chart owns it); `in_legend` false hides its marker.
  void addSeries(QAbstractSeries* series, bool in_legend = true);
  // Every series but the cursor.
  [[nodiscard]] QList<QAbstractSeries*> dataSeries() const;
  // Removes every series but the cursor.
  void clearData();

  void setCursorTime(double time);
  [[nodiscard]] std::optional<double> cursorTime() const { return cursor_time_; }
  [[nodiscard]] QLineSeries* cursor() const { return cursor_; }
  // Keeps the cursor spanning the y range after the range changed.
  void updateCursor();

  // The chart drawn at the widget's size (a hidden tab has its tab widget's), at least 400 x 300.
  [[nodiscard]] QImage image();
  bool exportPng(const QString& path, QString* error = nullptr);
  bool exportSvg(const QString& path, QString* error = nullptr);

 signals:
  void seekRequested(double time);

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;

 private:
  bool seekAt(const QPointF& position);
  void hideLegendMarkers();

  QValueAxis* x_ = nullptr;
  QValueAxis* y_ = nullptr;
  QLineSeries* cursor_ = nullptr;
  std::optional<double> cursor_time_;
  QList<QAbstractSeries*> unlisted_;  // series without a legend entry
  bool on_time_axis_ = false;
};

}  // namespace cablecell::widgets
