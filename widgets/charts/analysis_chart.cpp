#include "widgets/charts/analysis_chart.hpp"

#include <QChart>
#include <QFileInfo>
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
  y_ = new QValueAxis();
  y_->setTitleText(y_title);
  chart->addAxis(x_, Qt::AlignBottom);
  chart->addAxis(y_, Qt::AlignLeft);
  setChart(chart);
  setRenderHint(QPainter::Antialiasing);
  setMinimumSize(320, 200);
  if (on_time_axis_) {
    cursor_ = new QLineSeries();
    cursor_->setName(tr("now"));
    cursor_->setPen(QPen(QColor(220, 30, 120), 1.5));
    addSeries(cursor_, false);
    cursor_->setVisible(false);
  }
  connect(y_, &QValueAxis::rangeChanged, this, &AnalysisChart::updateCursor);
}

void AnalysisChart::addSeries(QAbstractSeries* series, bool in_legend) {
  chart()->addSeries(series);
  series->attachAxis(x_);
  series->attachAxis(y_);
  if (!in_legend) {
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
    chart()->removeSeries(s);
    delete s;
  }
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
  cursor_->setVisible(true);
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

QSize AnalysisChart::exportSize() {
  // A docked, collapsed chart would export as a thumbnail: never smaller than 400 x 300.
  const QSize wanted = size().expandedTo(QSize(400, 300));
  if (wanted != size()) resize(wanted);
  return wanted;
}

QImage AnalysisChart::image() {
  const QSize size = exportSize();
  QImage picture(size, QImage::Format_ARGB32_Premultiplied);
  picture.fill(Qt::white);
  QPainter painter(&picture);
  painter.setRenderHint(QPainter::Antialiasing);
  render(&painter, QRectF(QPointF(0, 0), QSizeF(size)), rect());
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
  const QSize size = exportSize();
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    if (error) *error = tr("%1: %2").arg(path, file.errorString());
    return false;
  }
  {
    QSvgGenerator generator;
    generator.setOutputDevice(&file);
    generator.setSize(size);
    generator.setViewBox(QRect(QPoint(0, 0), size));
    generator.setTitle(chart()->title());
    generator.setDescription(tr("Cablecell trajectory plot"));
    QPainter painter(&generator);
    render(&painter, QRectF(QPointF(0, 0), QSizeF(size)), rect());
  }
  if (!file.commit()) {
    if (error) *error = tr("%1: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

}  // namespace cablecell::widgets
