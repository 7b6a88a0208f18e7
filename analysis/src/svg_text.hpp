// SPDX-License-Identifier: GPL-3.0-or-later
// Text as the SVG writers (svg_plot.cpp, feasibility_map.cpp) put it into a document.
#pragma once

#include <cstdio>
#include <string>

namespace cablecell::analysis::detail {

// `text` safe inside an element or a double-quoted attribute.
inline std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// A coordinate in user units, to a hundredth: finer is invisible and only grows the file.
inline std::string svg_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}

}  // namespace cablecell::analysis::detail
