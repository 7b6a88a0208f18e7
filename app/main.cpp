// SPDX-License-Identifier: GPL-3.0-or-later
// `cablecell`: without arguments opens the designer (GUI builds); otherwise the command line.
#include "cli/cli.hpp"

#include <iostream>
#include <string>
#include <vector>

#include <unistd.h>

#ifdef CABLECELL_WITH_GUI
#include "cli/plot_images.hpp"
#include "gui/gui_main.hpp"
#include "widgets/charts/svg_to_png.hpp"
#endif

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  const bool open_designer = argc == 1 || (argc >= 2 && std::string(argv[1]) == "open");
#ifdef CABLECELL_WITH_GUI
  if (open_designer) return cablecell::gui::run(argc, argv);
  cablecell::cli::set_svg_to_png([](std::string_view svg, std::string& png, std::string* error) {
    return cablecell::widgets::render_svg_to_png(svg, png, error);
  });
#else
  if (open_designer) {
    std::cerr << "cablecell: this build has no designer (configured with CABLECELL_GUI=OFF);\n"
                 "           `cablecell --help` lists the command-line tools\n";
    return cablecell::cli::kBadInput;
  }
#endif
  return cablecell::cli::run(args, std::cout, std::cerr, isatty(STDERR_FILENO) != 0);
}
