// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/analysis/svg_plot.hpp"

#include "svg_text.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace cablecell::analysis {
namespace {

constexpr std::array<const char*, 8> kPalette = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                                 "#9467bd", "#8c564b", "#e377c2", "#17becf"};

using detail::xml_escape;
std::string number(double v) { return detail::svg_number(v); }

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  [[nodiscard]] bool empty() const { return lo > hi; }
};

void render_panel(std::ostringstream& svg, const LinePlot& plot, int id, double top, int width, int height) {
  // Margins leave room for the tick labels, the axis labels and the title.
  const double left = 80, right = 20, title_space = 34, bottom = 52;
  const double x0 = left, x1 = width - right;
  const double y0 = top + title_space, y1 = top + height - bottom;

  Range xr, yr;
  for (const auto& s : plot.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        xr.add(s.x[i]);
        yr.add(s.y[i]);
      }
    }
  }
  if (xr.empty()) xr = {0, 1};
  if (yr.empty()) yr = {0, 1};
  const auto xt = nice_ticks(xr.lo, xr.hi);
  const auto yt = nice_ticks(yr.lo, yr.hi);
  const double xa = xt.front(), xb = xt.back(), ya = yt.front(), yb = yt.back();
  auto px = [&](double x) { return x0 + (x - xa) / (xb - xa) * (x1 - x0); };
  auto py = [&](double y) { return y1 - (y - ya) / (yb - ya) * (y1 - y0); };

  svg << "<g>\n";
  svg << "<text x=\"" << number((x0 + x1) / 2) << "\" y=\"" << number(top + 22)
      << "\" text-anchor=\"middle\" font-size=\"16\" font-weight=\"bold\">" << xml_escape(plot.title)
      << "</text>\n";
  // Grid, ticks and tick labels.
  const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
  const double ys = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (const double t : xt) {
    const double x = px(t);
    svg << "<line x1=\"" << number(x) << "\" y1=\"" << number(y0) << "\" x2=\"" << number(x) << "\" y2=\""
        << number(y1) << "\" stroke=\"#e0e0e0\"/>\n";
    svg << "<line x1=\"" << number(x) << "\" y1=\"" << number(y1) << "\" x2=\"" << number(x) << "\" y2=\""
        << number(y1 + 5) << "\" stroke=\"black\"/>\n";
    svg << "<text x=\"" << number(x) << "\" y=\"" << number(y1 + 19)
        << "\" text-anchor=\"middle\" font-size=\"12\">" << xml_escape(tick_label(t, xs)) << "</text>\n";
  }
  for (const double t : yt) {
    const double y = py(t);
    svg << "<line x1=\"" << number(x0) << "\" y1=\"" << number(y) << "\" x2=\"" << number(x1) << "\" y2=\""
        << number(y) << "\" stroke=\"#e0e0e0\"/>\n";
    svg << "<line x1=\"" << number(x0 - 5) << "\" y1=\"" << number(y) << "\" x2=\"" << number(x0)
        << "\" y2=\"" << number(y) << "\" stroke=\"black\"/>\n";
    svg << "<text x=\"" << number(x0 - 8) << "\" y=\"" << number(y + 4)
        << "\" text-anchor=\"end\" font-size=\"12\">" << xml_escape(tick_label(t, ys)) << "</text>\n";
  }
  svg << "<rect x=\"" << number(x0) << "\" y=\"" << number(y0) << "\" width=\"" << number(x1 - x0)
      << "\" height=\"" << number(y1 - y0) << "\" fill=\"none\" stroke=\"black\"/>\n";
  svg << "<text x=\"" << number((x0 + x1) / 2) << "\" y=\"" << number(y1 + 40)
      << "\" text-anchor=\"middle\" font-size=\"13\">" << xml_escape(plot.x_label) << "</text>\n";
  const double yc = (y0 + y1) / 2;
  svg << "<text x=\"18\" y=\"" << number(yc)
      << "\" text-anchor=\"middle\" font-size=\"13\" transform=\"rotate(-90 18 " << number(yc) << ")\">"
      << xml_escape(plot.y_label) << "</text>\n";

  // Series, clipped to the plot box. fill="none": QtSvg (SVG Tiny) has no clipPath and would draw
  // its rectangle filled black over the plot (the PNG copies are rendered by QtSvg).
  svg << "<clipPath id=\"clip" << id << "\"><rect x=\"" << number(x0) << "\" y=\"" << number(y0)
      << "\" width=\"" << number(x1 - x0) << "\" height=\"" << number(y1 - y0)
      << "\" fill=\"none\"/></clipPath>\n";
  std::size_t palette = 0;
  std::vector<std::pair<std::string, const PlotSeries*>> legend;
  for (const auto& s : plot.series) {
    const std::string color = s.color.empty() ? kPalette[palette++ % kPalette.size()] : s.color;
    if (!s.name.empty()) legend.emplace_back(color, &s);
    const std::size_t n = std::min(s.x.size(), s.y.size());
    std::string points;
    auto flush = [&]() {
      if (points.empty()) return;
      svg << "<polyline clip-path=\"url(#clip" << id << ")\" fill=\"none\" stroke=\"" << color
          << "\" stroke-width=\"1.8\"" << (s.dashed ? " stroke-dasharray=\"7 4\"" : "") << " points=\""
          << points << "\"/>\n";
      points.clear();
    };
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        flush();
        continue;
      }
      points += number(px(s.x[i])) + "," + number(py(s.y[i])) + " ";
    }
    flush();
  }
  // Legend in the top-right corner of the plot box.
  if (!legend.empty()) {
    std::size_t longest = 0;
    for (const auto& [color, s] : legend) longest = std::max(longest, s->name.size());
    const double box_w = 44 + 7.0 * static_cast<double>(longest);
    const double box_h = 8 + 18.0 * static_cast<double>(legend.size());
    const double bx = x1 - box_w - 8, by = y0 + 8;
    svg << "<rect x=\"" << number(bx) << "\" y=\"" << number(by) << "\" width=\"" << number(box_w)
        << "\" height=\"" << number(box_h) << "\" fill=\"white\" fill-opacity=\"0.9\" stroke=\"#888\"/>\n";
    double ly = by + 17;
    for (const auto& [color, s] : legend) {
      svg << "<line x1=\"" << number(bx + 6) << "\" y1=\"" << number(ly - 4) << "\" x2=\"" << number(bx + 32)
          << "\" y2=\"" << number(ly - 4) << "\" stroke=\"" << color << "\" stroke-width=\"2\""
          << (s->dashed ? " stroke-dasharray=\"7 4\"" : "") << "/>\n";
      svg << "<text x=\"" << number(bx + 38) << "\" y=\"" << number(ly) << "\" font-size=\"12\">"
          << xml_escape(s->name) << "</text>\n";
      ly += 18;
    }
  }
  svg << "</g>\n";
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {0.0, 1.0};
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
    const double pad = lo == 0 ? 1.0 : 0.05 * std::abs(lo);
    lo -= pad;
    hi += pad;
  }
  target = std::max(target, 1);
  const double raw = (hi - lo) / target;
  if (!std::isfinite(raw)) return {lo, hi};  // a range wider than the largest double
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double f : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = f * magnitude;
    if (step >= raw) break;
  }
  const double first = std::floor(lo / step + 1e-9) * step;
  const double last = std::ceil(hi / step - 1e-9) * step;
  std::vector<double> ticks;
  for (int k = 0; first + k * step <= last + step * 1e-9; ++k) {
    double t = first + k * step;
    if (std::abs(t) < step * 1e-9) t = 0;  // no "-0" or 1e-17 labels
    ticks.push_back(t);
  }
  if (ticks.empty()) ticks.push_back(first);
  if (ticks.size() < 2) ticks.push_back(ticks.back() + step);
  return ticks;
}

std::string tick_label(double value, double spacing) {
  char buffer[32];
  // Enough significant digits that ticks `spacing` apart print differently.
  const double scale = std::max(std::abs(value), std::abs(spacing));
  int digits = 1;
  if (spacing > 0 && scale > 0)
    digits = std::clamp(static_cast<int>(std::ceil(std::log10(scale / spacing))) + 2, 1, 12);
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

std::string render_svg(const std::vector<LinePlot>& panels, int width, int panel_height) {
  std::ostringstream svg;
  const auto count = std::max<std::size_t>(panels.size(), 1);
  const int height = panel_height * static_cast<int>(count);
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height
      << "\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (std::size_t k = 0; k < panels.size(); ++k) {
    render_panel(svg, panels[k], static_cast<int>(k),
                 static_cast<double>(panel_height) * static_cast<double>(k), width, panel_height);
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace cablecell::analysis
