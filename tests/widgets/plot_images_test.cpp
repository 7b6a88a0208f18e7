// SPDX-License-Identifier: GPL-3.0-or-later
// The report's SVG plots rasterised by Qt's SVG renderer (what `cablecell report --out` writes
// as PNG in designer builds): the right size, a white page with black text and axes, and the
// first series' colour drawn, not a black box where the SVG clips the curves.
#include "qt_test_app.hpp"

#include "cablecell/analysis/report.hpp"
#include "paper_cell.hpp"
#include "widgets/charts/svg_to_png.hpp"

#include <QColor>
#include <QImage>
#include <QTemporaryDir>

namespace cablecell::widgets {
namespace {

TEST(PlotImages, ReportPlotsRenderAsTheyLookInABrowser) {
  const model::Cell cell = testing::paper_cell();
  compute::NullProgress progress;
  const analysis::TrajectoryStudy report =
      analysis::study_trajectory(cell, {}, "", analysis::analysis_options(cell), progress);
  ASSERT_TRUE(report.complete()) << report.message;
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const auto plots = analysis::report_plots(report);
  ASSERT_EQ(plots.size(), 4U);
  for (const auto& [name, svg] : plots) {
    const std::filesystem::path png = dir.filePath(QString::fromStdString(name + ".png")).toStdString();
    std::string error;
    ASSERT_TRUE(svg_to_png(svg, png, &error)) << name << ": " << error;
    const QImage image(QString::fromStdString(png.string()));
    ASSERT_FALSE(image.isNull()) << name;
    const auto width_at = svg.find("width=\"") + 7;
    EXPECT_EQ(image.width(), 2 * std::stoi(svg.substr(width_at))) << name;
    long dark = 0, white = 0, first_series = 0;
    const QColor blue(0x1f, 0x77, 0xb4);
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) {
        const QColor c = image.pixelColor(x, y);
        if (c.red() < 40 && c.green() < 40 && c.blue() < 40) ++dark;
        if (c.red() > 245 && c.green() > 245 && c.blue() > 245) ++white;
        if (std::abs(c.red() - blue.red()) < 30 && std::abs(c.green() - blue.green()) < 30 &&
            std::abs(c.blue() - blue.blue()) < 30)
          ++first_series;
      }
    }
    const double pixels = static_cast<double>(image.width()) * image.height();
    EXPECT_GT(static_cast<double>(white) / pixels, 0.7) << name;  // the page and the plot box are white
    EXPECT_LT(static_cast<double>(dark) / pixels, 0.05) << name;  // text, ticks and frames only
    EXPECT_GT(dark, 2000) << name;                                // ... but they are there
    EXPECT_GT(first_series, 1000) << name;                        // the first curve is drawn in its colour
  }
  std::string error;
  EXPECT_FALSE(svg_to_png("<svg", std::filesystem::path(dir.filePath("bad.png").toStdString()), &error));
  EXPECT_NE(error.find("not valid"), std::string::npos) << error;
}

}  // namespace
}  // namespace cablecell::widgets
