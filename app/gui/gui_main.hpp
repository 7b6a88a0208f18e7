// SPDX-License-Identifier: GPL-3.0-or-later
// The designer's entry point: `cablecell` (the paper cell) or `cablecell open FILE`.
#pragma once

namespace cablecell::gui {

int run(int argc, char** argv);

}  // namespace cablecell::gui
