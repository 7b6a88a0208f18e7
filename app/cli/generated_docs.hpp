// SPDX-License-Identifier: GPL-3.0-or-later
// The man page and the shell completions, written from the same tables as `--help` (commands(),
// their options and exit statuses, the example names), so that none of them can say something
// the program does not do. The repository keeps their output under packaging/ (the build
// installs those files and never runs the program it builds, so a cross build works);
// tests/cli/generated_files_test.cpp checks that they equal what these functions give, and the
// `update-generated-files` target rewrites them (docs/cli.md, "Man page and completion").
#pragma once

#include <string>

namespace cablecell::cli {

// cablecell(1) in man(7) roff: NAME, SYNOPSIS, DESCRIPTION, OPTIONS, COMMANDS, EXIT STATUS,
// FILES, ENVIRONMENT, EXAMPLES, SEE ALSO.
std::string man_page();

// A bash completion script (complete -F _cablecell cablecell): commands, each command's options,
// the values of options that take one of a few words, example names, files and folders.
std::string bash_completion();

// The same for zsh (#compdef cablecell, _arguments).
std::string zsh_completion();

}  // namespace cablecell::cli
