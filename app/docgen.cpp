// SPDX-License-Identifier: GPL-3.0-or-later
// `cablecell-docgen man|bash|zsh`: prints the man page or a completion script from the option
// tables (cli/generated_docs.hpp). Not installed: the `update-generated-files` target runs it to
// rewrite the copies kept under packaging/, which the build installs as they are.
#include "cli/generated_docs.hpp"

#include <iostream>
#include <string_view>

int main(int argc, char** argv) {
  const std::string_view what = argc == 2 ? argv[1] : "";
  if (what == "man") {
    std::cout << cablecell::cli::man_page();
  } else if (what == "bash") {
    std::cout << cablecell::cli::bash_completion();
  } else if (what == "zsh") {
    std::cout << cablecell::cli::zsh_completion();
  } else {
    std::cerr << "usage: cablecell-docgen man|bash|zsh\n";
    return 2;
  }
  return std::cout.flush() ? 0 : 2;
}
