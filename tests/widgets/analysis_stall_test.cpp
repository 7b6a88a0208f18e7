// SPDX-License-Identifier: GPL-3.0-or-later
// The event loop while the paper cell's trajectory analysis is applied to the main window (the
// results panel, the timeline and the five plots fill, the view draws r_opt): the longest gap
// between the ticks of a 5 ms timer is printed (docs/performance.md, "Designer: the event loop
// after a trajectory analysis"), never asserted: speed targets live in benchmarks. What is
// asserted is what keeps that gap short: the main window's plots are filled series by series across
// event-loop turns, and that filling ends with exactly the series of a fill at once.
#include "qt_test_app.hpp"

#include "paper_analysis.hpp"
#include "paper_cell.hpp"
#include "paper_window.hpp"
#include "widgets/analysis/trajectory_analysis.hpp"
#include "widgets/charts/analysis_chart.hpp"
#include "widgets/charts/trajectory_plots.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/main_window/main_window.hpp"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QLineSeries>
#include <QTabWidget>
#include <QTest>
#include <QTimer>
#include <QValueAxis>

#include <algorithm>
#include <iostream>

namespace cablecell::widgets {
namespace {

using testing::paper_analysis;

// Runs the event loop for `milliseconds` with `action` posted first; returns the longest gap
// between two ticks of a 5 ms timer (ms) and, in `action_ms`, how long the action itself took.
double longest_gap(const std::function<void()>& action, int milliseconds, double* action_ms = nullptr) {
  QElapsedTimer clock;
  clock.start();
  qint64 last = 0, worst = 0;
  QTimer ticks;
  ticks.setInterval(5);
  QObject::connect(&ticks, &QTimer::timeout, [&] {
    const qint64 now = clock.nsecsElapsed();
    worst = std::max(worst, now - last);
    last = now;
  });
  QEventLoop loop;
  QTimer::singleShot(0, [&] {
    last = clock.nsecsElapsed();
    ticks.start();
    QTimer::singleShot(20, [&] {
      QElapsedTimer timer;
      timer.start();
      action();
      if (action_ms) *action_ms = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
    });
  });
  QTimer::singleShot(milliseconds, &loop, &QEventLoop::quit);
  loop.exec();
  return static_cast<double>(worst) * 1e-6;
}

TEST(AnalysisStall, ApplyingThePaperAnalysisToTheMainWindow) {
  ASSERT_TRUE(paper_analysis()->study.complete());
  MainWindow window;
  testing::show_paper_window(window);
  QTest::qWait(100);
  CellDocument* document = window.document();
  TrajectoryPlots* plots = window.trajectoryPlots();
  double apply_ms = 0;
  bool queued = false;
  const double gap = longest_gap(
      [&] {
        document->setTrajectoryAnalysis(paper_analysis(), document->revision());
        // The plots are left to the event loop.
        queued = plots->filling();
      },
      1500, &apply_ms);
  EXPECT_TRUE(queued);
  std::cout << "paper analysis applied to the main window: setTrajectoryAnalysis " << apply_ms
            << " ms, longest event-loop gap " << gap << " ms, longest plot step "
            << plots->longestStepMilliseconds() << " ms\n";
  RecordProperty("longest_gap_ms", std::to_string(gap));
  // Every plot gets filled, in full (the time it takes is measured above, not asserted).
  QTRY_VERIFY_WITH_TIMEOUT(!plots->filling(), 60000);
  for (int p = 0; p < TrajectoryPlots::PlotCount; ++p)
    EXPECT_FALSE(plots->chart(static_cast<TrajectoryPlots::Plot>(p))->dataSeries().isEmpty()) << p;
}

// Every series of every plot, as name and points, for comparing two fillings.
std::vector<std::pair<QString, QList<QPointF>>> all_series(const TrajectoryPlots& plots) {
  std::vector<std::pair<QString, QList<QPointF>>> out;
  for (int p = 0; p < TrajectoryPlots::PlotCount; ++p) {
    for (QAbstractSeries* s : plots.chart(static_cast<TrajectoryPlots::Plot>(p))->dataSeries()) {
      const auto* line = qobject_cast<QLineSeries*>(s);
      out.emplace_back(s->name(), line ? line->points() : QList<QPointF>{});
    }
  }
  return out;
}

TEST(AnalysisStall, DeferredFillingEndsWithTheSeriesOfAFillAtOnce) {
  TrajectoryPlots at_once, deferred;
  deferred.setDeferredFilling(true);
  at_once.setAnalysis(paper_analysis());
  deferred.setAnalysis(paper_analysis());
  ASSERT_TRUE(deferred.filling());
  // Nothing long yet: at most the first cheap steps ran.
  EXPECT_LT(deferred.chart(TrajectoryPlots::Tensions)->dataSeries().size(), 9);
  QTRY_VERIFY_WITH_TIMEOUT(!deferred.filling(), 60000);
  const auto expected = all_series(at_once);
  ASSERT_EQ(expected.size(), 9u + 12u + 3u + 3u + 2u);
  EXPECT_EQ(all_series(deferred), expected);
  EXPECT_EQ(deferred.chart(TrajectoryPlots::Tensions)->yAxis()->max(),
            at_once.chart(TrajectoryPlots::Tensions)->yAxis()->max());

  // A mode switch is queued the same way and ends with the same points.
  at_once.setMode(Strategy::FixedAtRMin);
  deferred.setMode(Strategy::FixedAtRMin);
  ASSERT_TRUE(deferred.filling());
  deferred.finishFilling();
  EXPECT_FALSE(deferred.filling());
  EXPECT_EQ(all_series(deferred), all_series(at_once));
  EXPECT_NE(all_series(deferred), expected);
}

}  // namespace
}  // namespace cablecell::widgets
