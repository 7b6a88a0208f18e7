// SPDX-License-Identifier: GPL-3.0-or-later
// The trajectory plots on the paper cell: the expected series with the expected ranges, the
// cursor following playback, a click seeking, and PNG / SVG exports.
#include "qt_test_app.hpp"

#include "paper_analysis.hpp"
#include "paper_cell.hpp"
#include "widgets/analysis/playback.hpp"
#include "widgets/analysis/trajectory_analysis.hpp"
#include "widgets/charts/analysis_chart.hpp"
#include "widgets/charts/trajectory_plots.hpp"

#include <QAreaSeries>
#include <QChart>
#include <QFile>
#include <QImage>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QValueAxis>

#include <algorithm>

namespace cablecell::widgets {
namespace {

using testing::paper_analysis;

QLineSeries* line_named(AnalysisChart* chart, const QString& name) {
  for (QAbstractSeries* s : chart->dataSeries()) {
    if (s->name() == name) return qobject_cast<QLineSeries*>(s);
  }
  return nullptr;
}

QList<QLegendMarker*> energy_legend(TrajectoryPlots& plots) {
  AnalysisChart* chart = plots.chart(TrajectoryPlots::Energy);
  return chart->chart()->legend()->markers(chart->cursor());
}

class TrajectoryPlotsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(paper_analysis()->study.complete()) << paper_analysis()->study.message;
    plots_.setAnalysis(paper_analysis());
    plots_.resize(900, 600);
    plots_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&plots_));
  }
  const TrajectoryAnalysis& a() const { return *paper_analysis(); }
  TrajectoryPlots plots_;
};

TEST_F(TrajectoryPlotsTest, TensionsOfThePlayedModeWithTheLimitBand) {
  AnalysisChart* chart = plots_.chart(TrajectoryPlots::Tensions);
  const auto series = chart->dataSeries();
  ASSERT_EQ(series.size(), 9);  // one band (one cable type) and eight cables
  auto* band = qobject_cast<QAreaSeries*>(series[0]);
  ASSERT_NE(band, nullptr);
  EXPECT_DOUBLE_EQ(band->lowerSeries()->at(0).y(), 100.0);
  EXPECT_DOUBLE_EQ(band->upperSeries()->at(0).y(), 31000.0);
  EXPECT_DOUBLE_EQ(chart->xAxis()->min(), 0.0);
  EXPECT_DOUBLE_EQ(chart->xAxis()->max(), a().duration());
  EXPECT_LE(chart->yAxis()->min(), 0.0);
  EXPECT_GE(chart->yAxis()->max(), 31000.0);
  const auto& online = a().study.online.energy.samples;
  for (int i = 0; i < 8; ++i) {
    QLineSeries* cable = line_named(chart, QString("cable-%1").arg(i + 1));
    ASSERT_NE(cable, nullptr) << i;
    ASSERT_EQ(cable->count(), 4181);
    EXPECT_DOUBLE_EQ(cable->at(2500).x(), online[2500].time);
    EXPECT_DOUBLE_EQ(cable->at(2500).y(), online[2500].tension[i]);
    // Every tension of a complete report is within the band the chart shows.
    for (const QPointF& p : cable->points()) {
      ASSERT_GE(p.y(), 100.0 - 1e-6);
      ASSERT_LE(p.y(), 31000.0 + 1e-6);
    }
  }
  // The mode played changes the tensions shown.
  plots_.setMode(Strategy::FixedAtRMin);
  QLineSeries* cable = line_named(plots_.chart(TrajectoryPlots::Tensions), "cable-3");
  ASSERT_NE(cable, nullptr);
  EXPECT_DOUBLE_EQ(cable->at(2500).y(), a().study.at_r_min.samples[2500].tension[2]);
  EXPECT_TRUE(plots_.chart(TrajectoryPlots::Tensions)->chart()->title().contains("r_min"));
}

TEST_F(TrajectoryPlotsTest, ParametersWithTheirBounds) {
  AnalysisChart* chart = plots_.chart(TrajectoryPlots::Parameters);
  EXPECT_EQ(chart->dataSeries().size(), 4 + 8);  // r1..r4 online, and each one's min and max
  const auto& r = a().study;
  double lo = 1e9, hi = -1e9;
  for (int k = 0; k < 4; ++k) {
    QLineSeries* online = line_named(chart, QString("r%1").arg(k + 1));
    ASSERT_NE(online, nullptr);
    ASSERT_EQ(online->count(), 4181);
    EXPECT_DOUBLE_EQ(online->at(0).y(), r.offline.r_opt[k]);  // online starts at r_opt
    EXPECT_DOUBLE_EQ(online->at(4000).y(), r.online.energy.samples[4000].r[k]);
    QLineSeries* lower = line_named(chart, QString("r%1 min").arg(k + 1));
    QLineSeries* upper = line_named(chart, QString("r%1 max").arg(k + 1));
    ASSERT_NE(lower, nullptr);
    ASSERT_NE(upper, nullptr);
    EXPECT_DOUBLE_EQ(lower->at(1).y(), r.bounds.lower[k]);
    EXPECT_DOUBLE_EQ(upper->at(1).y(), r.bounds.upper[k]);
    EXPECT_DOUBLE_EQ(upper->at(1).x(), a().duration());
    for (const QPointF& p : online->points()) {
      ASSERT_GE(p.y(), r.bounds.lower[k] - 1e-9);
      ASSERT_LE(p.y(), r.bounds.upper[k] + 1e-9);
    }
    lo = std::min(lo, r.bounds.lower[k]);
    hi = std::max(hi, r.bounds.upper[k]);
  }
  EXPECT_LT(chart->yAxis()->min(), lo);
  EXPECT_GT(chart->yAxis()->max(), hi);
}

TEST_F(TrajectoryPlotsTest, EnergyAndPowerOfTheThreeModes) {
  AnalysisChart* energy = plots_.chart(TrajectoryPlots::Energy);
  ASSERT_EQ(energy->dataSeries().size(), 3);
  const double totals[3] = {a().study.at_r_min.total, a().study.at_r_opt.total,
                            a().study.online.energy.total};
  for (const Strategy mode : analysis::kStrategies) {
    QLineSeries* s = line_named(energy, to_display_string(mode));
    ASSERT_NE(s, nullptr);
    ASSERT_EQ(s->count(), 4181);
    EXPECT_DOUBLE_EQ(s->at(0).y(), 0.0);
    EXPECT_NEAR(s->at(4180).y(), totals[static_cast<int>(mode)] / 1e3, 1e-9);
    for (int i = 1; i < s->count(); ++i) ASSERT_GE(s->at(i).y(), s->at(i - 1).y());  // cumulative
  }
  // The paper's ordering E_OffM > E_Offline > E_Online shows at the end of the plot.
  EXPECT_GT(totals[0], totals[1]);
  EXPECT_GT(totals[1], totals[2]);
  EXPECT_GE(energy->yAxis()->max(), totals[0] / 1e3);

  AnalysisChart* power = plots_.chart(TrajectoryPlots::Power);
  ASSERT_EQ(power->dataSeries().size(), 3);
  QLineSeries* online = line_named(power, to_display_string(Strategy::Online));
  ASSERT_NE(online, nullptr);
  ASSERT_EQ(online->count(), 4180);
  const auto& samples = a().study.online.energy.samples;
  EXPECT_NEAR(online->at(999).y(), samples[1000].energy / 0.01 / 1e3, 1e-9);
  // Σ P·Δt over the plot is the total energy again.
  double sum = 0;
  for (int i = 0; i < online->count(); ++i) {
    const auto u = static_cast<std::size_t>(i);
    sum += online->at(i).y() * (samples[u + 1].time - samples[u].time);
  }
  EXPECT_NEAR(sum, totals[2] / 1e3, 1e-6 * totals[2]);
  double peak = 0;
  for (const QPointF& p : online->points()) peak = std::max(peak, p.y());
  EXPECT_GT(peak, 0.0);
  EXPECT_GE(power->yAxis()->max(), peak);
}

TEST_F(TrajectoryPlotsTest, BoundaryPoseSumsForRMinAndROpt) {
  AnalysisChart* chart = plots_.chart(TrajectoryPlots::BoundarySums);
  EXPECT_FALSE(chart->onTimeAxis());
  EXPECT_EQ(chart->cursor(), nullptr);
  QLineSeries* at_min = line_named(chart, "r_min");
  QLineSeries* at_opt = line_named(chart, "r_opt");
  ASSERT_NE(at_min, nullptr);
  ASSERT_NE(at_opt, nullptr);
  const auto n = static_cast<int>(a().study.offline.poses.size());
  ASSERT_EQ(at_min->count(), n);
  ASSERT_EQ(at_opt->count(), n);
  EXPECT_DOUBLE_EQ(at_opt->at(0).x(), 1.0);
  EXPECT_NEAR(at_opt->at(n - 1).y(), a().study.offline.f_opt.back() / 1e3, 1e-9);
  EXPECT_NEAR(at_min->at(0).y(), a().boundary_sum_r_min.front() / 1e3, 1e-9);
  EXPECT_DOUBLE_EQ(chart->xAxis()->min(), 0.5);
  EXPECT_DOUBLE_EQ(chart->xAxis()->max(), n + 0.5);
  for (int k = 0; k < n; ++k) {
    ASSERT_GT(at_min->at(k).y(), chart->yAxis()->min());
    ASSERT_LT(at_min->at(k).y(), chart->yAxis()->max());
  }
}

TEST_F(TrajectoryPlotsTest, CursorFollowsPlaybackAndAClickSeeks) {
  Playback playback;
  playback.setAnalysis(paper_analysis());
  QObject::connect(&playback, &Playback::frameChanged, &plots_,
                   [this](const PlaybackFrame& f) { plots_.setCursorTime(f.time); });
  QObject::connect(&plots_, &TrajectoryPlots::seekRequested, &playback, &Playback::seek);
  playback.seek(12.5);
  for (const auto plot : {TrajectoryPlots::Tensions, TrajectoryPlots::Parameters, TrajectoryPlots::Energy,
                          TrajectoryPlots::Power}) {
    AnalysisChart* chart = plots_.chart(plot);
    ASSERT_TRUE(chart->cursorTime());
    EXPECT_DOUBLE_EQ(*chart->cursorTime(), 12.5);
    ASSERT_EQ(chart->cursor()->count(), 2);
    EXPECT_DOUBLE_EQ(chart->cursor()->at(0).x(), 12.5);
    EXPECT_DOUBLE_EQ(chart->cursor()->at(0).y(), chart->yAxis()->min());
    EXPECT_DOUBLE_EQ(chart->cursor()->at(1).y(), chart->yAxis()->max());
  }
  // The cursor has no legend entry.
  for (QLegendMarker* marker : energy_legend(plots_)) EXPECT_FALSE(marker->isVisible());
  // Clicking the energy plot at t = 30 s seeks there (to within a pixel of the time axis).
  plots_.tabs()->setCurrentIndex(TrajectoryPlots::Energy);
  AnalysisChart* energy = plots_.chart(TrajectoryPlots::Energy);
  QTest::qWait(20);
  const QPointF at =
      energy->chart()->mapToPosition(QPointF(30.0, energy->yAxis()->min() + 1.0), energy->cursor());
  const double seconds_per_pixel = a().duration() / energy->chart()->plotArea().width();
  QTest::mouseClick(energy->viewport(), Qt::LeftButton, {}, at.toPoint());
  EXPECT_NEAR(playback.time(), 30.0, 1.5 * seconds_per_pixel);
  EXPECT_NEAR(*energy->cursorTime(), playback.time(), 1e-12);
  // Outside the plot area (the title) nothing seeks.
  const double before = playback.time();
  QTest::mouseClick(energy->viewport(), Qt::LeftButton, {}, QPoint(energy->width() / 2, 3));
  EXPECT_DOUBLE_EQ(playback.time(), before);
}

TEST_F(TrajectoryPlotsTest, EveryPlotExportsToPngAndSvg) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  for (int p = 0; p < TrajectoryPlots::PlotCount; ++p) {
    const auto plot = static_cast<TrajectoryPlots::Plot>(p);
    AnalysisChart* chart = plots_.chart(plot);
    // Every plot but the first is in a hidden tab: exported at a full size all the same.
    const QString png = dir.filePath(TrajectoryPlots::fileStem(plot) + ".png");
    const QString svg = dir.filePath(TrajectoryPlots::fileStem(plot) + ".svg");
    QString error;
    ASSERT_TRUE(chart->exportPng(png, &error)) << error.toStdString();
    ASSERT_TRUE(chart->exportSvg(svg, &error)) << error.toStdString();
    const QImage image(png);
    ASSERT_FALSE(image.isNull()) << png.toStdString();
    EXPECT_GE(image.width(), 400);
    EXPECT_GE(image.height(), 300);
    EXPECT_EQ(image.size(), chart->size().expandedTo(QSize(400, 300)));
    // Drawn, not blank: the series' colours are there beside the white background.
    int coloured = 0;
    for (int y = 0; y < image.height(); y += 2) {
      for (int x = 0; x < image.width(); x += 2) {
        const QRgb c = image.pixel(x, y);
        if (std::abs(qRed(c) - qBlue(c)) > 60 || std::abs(qGreen(c) - qBlue(c)) > 60) ++coloured;
      }
    }
    EXPECT_GT(coloured, 50) << TrajectoryPlots::fileStem(plot).toStdString();
    QFile file(svg);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QByteArray text = file.readAll();
    EXPECT_TRUE(text.contains("<svg")) << svg.toStdString();
    EXPECT_TRUE(text.contains("</svg>"));
    EXPECT_TRUE(text.contains("<title>")) << "the plot's title in " << svg.toStdString();
    EXPECT_TRUE(text.contains("<path") || text.contains("<polyline"))
        << "vector lines in " << svg.toStdString();
  }
  // A failed write says which file.
  QString error;
  EXPECT_FALSE(
      plots_.chart(TrajectoryPlots::Energy)->exportPng(dir.filePath("missing/dir/energy.png"), &error));
  EXPECT_TRUE(error.contains("energy.png")) << error.toStdString();
}

}  // namespace
}  // namespace cablecell::widgets
