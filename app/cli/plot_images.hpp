// SPDX-License-Identifier: GPL-3.0-or-later
// Raster copies of the SVG plots. The command line has no Qt, so a build with the designer
// registers a converter (Qt's SVG renderer, app/gui/svg_to_png.cpp) at start-up; a headless
// build writes SVG only and says so.
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace cablecell::cli {

// Renders `svg` to the bytes of a PNG file in `png`; false with `error` on failure.
using SvgToPng = std::function<bool(std::string_view svg, std::string& png, std::string* error)>;

void set_svg_to_png(SvgToPng converter);
// Empty when this build cannot rasterise.
const SvgToPng& svg_to_png();

}  // namespace cablecell::cli
