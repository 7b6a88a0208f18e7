// SPDX-License-Identifier: GPL-3.0-or-later
// A small SVG line-plot writer for reports: axes with "nice" ticks, labels, a legend, several
// series per panel and several panels stacked in one figure. Plain C++, no plotting library,
// so the command line can draw its figures without Qt or a display.
#pragma once

#include <string>
#include <vector>

namespace cablecell::analysis {

struct PlotSeries {
  std::string name;       // legend entry; empty: not listed
  std::vector<double> x;  // same length as y; non-finite points break the line
  std::vector<double> y;
  std::string color;  // any SVG colour; empty: the next colour of the palette
  bool dashed = false;
};

struct LinePlot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<PlotSeries> series;
};

// Ticks at multiples of 1, 2, 2.5 or 5 × 10^k covering [lo, hi] with at most about `target`
// intervals; the first tick is <= lo and the last >= hi. lo == hi is widened so that the axis is
// never empty; non-finite ends give {0, 1}, a range wider than the largest double {lo, hi}.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

// Tick label: the shortest of %g-style text that tells neighbouring ticks apart.
std::string tick_label(double value, double spacing);

// One figure of `panels` stacked vertically, each `panel_height` px high, `width` px wide.
std::string render_svg(const std::vector<LinePlot>& panels, int width = 900, int panel_height = 420);
inline std::string render_svg(const LinePlot& plot, int width = 900, int height = 480) {
  return render_svg(std::vector<LinePlot>{plot}, width, height);
}

}  // namespace cablecell::analysis
