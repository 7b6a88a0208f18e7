// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the argument parser of every subcommand, and the number lists, on arbitrary
// argument vectors (NUL-separated in the input). Nothing is run: only parsed.
#include "cli/cli.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::vector<std::string> args;
  std::string current;
  for (std::size_t i = 1; i < size; ++i) {
    if (data[i] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(static_cast<char>(data[i]));
    }
  }
  args.push_back(current);
  const auto& commands = cablecell::cli::commands();
  const auto& command = commands[data[0] % commands.size()];
  const auto outcome = cablecell::cli::parse_arguments(command, args);
  if (!outcome.help && !outcome.arguments && outcome.error.empty()) std::abort();
  std::ostringstream out, err;
  cablecell::cli::Context ctx{out, err, false};
  for (const auto& a : args) {
    const auto numbers = cablecell::cli::parse_numbers("--fuzz", a, -1, ctx);
    if (!numbers && err.str().empty()) std::abort();  // a refusal must say why
  }
  return 0;
}
