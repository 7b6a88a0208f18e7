// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/analysis/svg_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace cablecell::analysis {
namespace {

TEST(SvgPlot, NiceTicksAreRoundAndCoverTheRange) {
  EXPECT_EQ(nice_ticks(0, 10), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(nice_ticks(10, 0), nice_ticks(0, 10));  // either order
  EXPECT_EQ(nice_ticks(-0.3, 0.95), (std::vector<double>{-0.5, -0.25, 0, 0.25, 0.5, 0.75, 1}));
  // The paper report's energies: 25 kJ apart, from the multiple below to the one above.
  const std::vector<double> energy = nice_ticks(3.7955e5, 5.2738e5);
  EXPECT_EQ(energy.front(), 3.75e5);
  EXPECT_EQ(energy.back(), 5.5e5);
  EXPECT_EQ(energy.size(), 8u);
}

TEST(SvgPlot, NiceTicksNeverLeaveAnEmptyAxis) {
  const std::vector<double> flat = nice_ticks(3, 3);  // one value: widened
  ASSERT_GE(flat.size(), 2u);
  EXPECT_LT(flat.front(), 3);
  EXPECT_GT(flat.back(), 3);
  EXPECT_EQ(nice_ticks(std::nan(""), 1), (std::vector<double>{0, 1}));
  EXPECT_EQ(nice_ticks(0, std::numeric_limits<double>::infinity()), (std::vector<double>{0, 1}));
  // Wider than the largest double: the two ends, not an empty list.
  const double big = 1e308;
  EXPECT_EQ(nice_ticks(-big, big), (std::vector<double>{-big, big}));
}

TEST(SvgPlot, TickLabelsTellNeighboursApart) {
  EXPECT_EQ(tick_label(0.5, 0.5), "0.5");
  EXPECT_EQ(tick_label(350000, 50000), "3.5e+05");
  EXPECT_NE(tick_label(2.6889, 0.0005), tick_label(2.6894, 0.0005));
  EXPECT_EQ(tick_label(0, 2), "0");
}

TEST(SvgPlot, RendersPanelsSeriesAndLegend) {
  LinePlot plot;
  plot.title = "Energy <per> sample";
  plot.x_label = "t (s)";
  plot.y_label = "E (J)";
  plot.series.push_back({"online", {0, 1, 2, 3}, {1, 2, std::nan(""), 4}, "", false});
  plot.series.push_back({"offline", {0, 3}, {1, 4}, "#ff0000", true});
  const std::string svg = render_svg(std::vector<LinePlot>{plot, plot}, 800, 300);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("width=\"800\" height=\"600\""), std::string::npos);  // two panels of 300 px
  EXPECT_NE(svg.find("Energy &lt;per&gt; sample"), std::string::npos);     // escaped title
  EXPECT_NE(svg.find(">online</text>"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);  // the dashed series
  EXPECT_NE(svg.find("#ff0000"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);  // the NaN point breaks the line, is not drawn
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}

}  // namespace
}  // namespace cablecell::analysis
