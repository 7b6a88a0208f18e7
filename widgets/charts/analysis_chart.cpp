// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/charts/analysis_chart.hpp"

#include <QChart>
#include <QFileInfo>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QImage>
#include <QLegendMarker>
#include <QLineSeries>
#include <QMouseEvent>
#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QValueAxis>

namespace cablecell::widgets {

AnalysisChart::AnalysisChart(const QString& object_name, const QString& title, const QString& x_title,
                             const QString& y_title, bool on_time_axis, QWidget* parent)
    : QChartView(parent), on_time_axis_(on_time_axis) {
  setObjectName(object_name);
  auto* chart = new QChart();
  chart->setTitle(title);
  // Playback moves the cursor every frame: animations would lag behind it.
  chart->setAnimationOptions(QChart::NoAnimation);
  chart->setMargins(QMargins(4, 4, 4, 4));
  chart->legend()->setAlignment(Qt::AlignRight);
  x_ = new QValueAxis();
  x_->setTitleText(x_title);
  x_->setLabelFormat(QStringLiteral("%g"));
  y_ = new QValueAxis();
  y_->setTitleText(y_title);
  y_->setLabelFormat(QStringLiteral("%g"));
  chart->addAxis(x_, Qt::AlignBottom);
  chart->addAxis(y_, Qt::AlignLeft);
  setChart(chart);
  setRenderHint(QPainter::Antialiasing);
  setMinimumSize(320, 200);
  if (on_time_axis_) {
    cursor_ = new QLineSeries();
    cursor_->setName(tr("now"));
    cursor_->setPen(QPen(QColor(220, 30, 120), 1.5));
    // Always visible (a hidden series' legend marker reappears when it is shown again);
    // empty until there is a time.
    addSeries(cursor_, false);
  }
  connect(y_, &QValueAxis::rangeChanged, this, &AnalysisChart::updateCursor);
}

void AnalysisChart::addSeries(QAbstractSeries* series, bool in_legend) {
  chart()->addSeries(series);
  series->attachAxis(x_);
  series->attachAxis(y_);
  if (!in_legend) unlisted_ << series;
  hideLegendMarkers();
}

void AnalysisChart::hideLegendMarkers() {
  // The legend makes new markers for every series whenever the series list changes.
  for (QAbstractSeries* series : unlisted_) {
    for (QLegendMarker* marker : chart()->legend()->markers(series)) marker->setVisible(false);
  }
}

QList<QAbstractSeries*> AnalysisChart::dataSeries() const {
  QList<QAbstractSeries*> out;
  for (QAbstractSeries* s : chart()->series()) {
    if (s != cursor_) out << s;
  }
  return out;
}

void AnalysisChart::clearData() {
  for (QAbstractSeries* s : dataSeries()) {
    unlisted_.removeAll(s);
    chart()->removeSeries(s);
    delete s;
  }
  hideLegendMarkers();
}

void AnalysisChart::setCursorTime(double time) {
  if (!cursor_) return;
  cursor_time_ = time;
  updateCursor();
}

void AnalysisChart::updateCursor() {
  if (!cursor_ || !cursor_time_) return;
  const double t = *cursor_time_;
  const QList<QPointF> points{{t, y_->min()}, {t, y_->max()}};
  cursor_->replace(points);
}

bool AnalysisChart::seekAt(const QPointF& position) {
  if (!on_time_axis_ || !chart()->plotArea().contains(position)) return false;
  const double t = chart()->mapToValue(position, cursor_).x();
  emit seekRequested(std::clamp(t, x_->min(), x_->max()));
  return true;
}

void AnalysisChart::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && seekAt(event->position())) {
    event->accept();
    return;
  }
  QChartView::mousePressEvent(event);
}

void AnalysisChart::mouseMoveEvent(QMouseEvent* event) {
  if ((event->buttons() & Qt::LeftButton) && seekAt(event->position())) {
    event->accept();
    return;
  }
  QChartView::mouseMoveEvent(event);
}

namespace {

// The chart laid out at an export size for as long as it lives, then as it was. A chart in a
// hidden tab has never been laid out for its view, so the view's size is no guide.
class ExportLayout {
 public:
  ExportLayout(QChart* chart, QSize view_size)
      : chart_(chart), old_(chart->size()), size_(view_size.expandedTo(QSize(400, 300))) {
    apply(QSizeF(size_));
  }
  ~ExportLayout() { apply(old_); }
  ExportLayout(const ExportLayout&) = delete;
  ExportLayout& operator=(const ExportLayout&) = delete;
  [[nodiscard]] QSize size() const { return size_; }
  void render(QPainter& painter) const {
    chart_->scene()->render(&painter, QRectF(QPointF(0, 0), QSizeF(size_)), chart_->geometry());
  }

 private:
  void apply(const QSizeF& size) {
    if (chart_->size() == size) return;
    chart_->resize(size);
    if (chart_->layout()) chart_->layout()->activate();
  }
  QChart* chart_;
  QSizeF old_;
  QSize size_;
};

}  // namespace

QImage AnalysisChart::image() {
  const ExportLayout layout(chart(), size());
  QImage picture(layout.size(), QImage::Format_ARGB32_Premultiplied);
  picture.fill(Qt::white);
  QPainter painter(&picture);
  painter.setRenderHint(QPainter::Antialiasing);
  layout.render(painter);
  painter.end();
  return picture;
}

bool AnalysisChart::exportPng(const QString& path, QString* error) {
  const QImage picture = image();
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || !picture.save(&file, "PNG") || !file.commit()) {
    if (error) *error = tr("%1: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

bool AnalysisChart::exportSvg(const QString& path, QString* error) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    if (error) *error = tr("%1: %2").arg(path, file.errorString());
    return false;
  }
  {
    const ExportLayout layout(chart(), size());
    QSvgGenerator generator;
    generator.setOutputDevice(&file);
    generator.setSize(layout.size());
    generator.setViewBox(QRect(QPoint(0, 0), layout.size()));
    generator.setTitle(chart()->title());
    generator.setDescription(tr("Cablecell trajectory plot"));
    QPainter painter(&generator);
    layout.render(painter);
  }
  if (!file.commit()) {
    if (error) *error = tr("%1: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

}  // namespace cablecell::widgets
