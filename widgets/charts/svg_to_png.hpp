// SPDX-License-Identifier: GPL-3.0-or-later
// SVG plots to PNG with Qt's SVG renderer, for the command line of a designer build.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace cablecell::widgets {

// Renders at the SVG's own size times `scale` on white, and saves through QSaveFile. Creates a
// QGuiApplication on the offscreen platform when none exists (the command line has no window).
bool svg_to_png(std::string_view svg, const std::filesystem::path& png, std::string* error,
                double scale = 2.0);
// The same into memory: `png` receives the encoded file.
bool render_svg_to_png(std::string_view svg, std::string& png, std::string* error, double scale = 2.0);

}  // namespace cablecell::widgets
