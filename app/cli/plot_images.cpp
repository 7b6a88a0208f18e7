// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli/plot_images.hpp"

namespace cablecell::cli {
namespace {

SvgToPng& converter() {
  static SvgToPng c;
  return c;
}

}  // namespace

void set_svg_to_png(SvgToPng c) { converter() = std::move(c); }

const SvgToPng& svg_to_png() { return converter(); }

}  // namespace cablecell::cli
