// SPDX-License-Identifier: GPL-3.0-or-later
// The `cablecell` command line: subcommands that print human text or JSON (--json) and exit
// 0 on success, 1 when the analysis says "infeasible", 2 on bad input or usage.
#pragma once

#include <functional>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cablecell::cli {

enum ExitCode : int { kOk = 0, kInfeasible = 1, kBadInput = 2 };

struct OptionSpec {
  std::string name;        // "--r"
  std::string value_name;  // "r1,...,rp"; empty for a flag
  std::string help;
};

// Parsed arguments of one subcommand.
class Arguments {
 public:
  std::vector<std::string> positional;
  std::map<std::string, std::string, std::less<>> values;  // option -> value ("" for flags)
  [[nodiscard]] bool has(std::string_view option) const { return values.find(option) != values.end(); }
  [[nodiscard]] std::optional<std::string> value(std::string_view option) const;
};

struct Context {
  std::ostream& out;
  std::ostream& err;
  bool terminal = false;             // stderr is a terminal: progress bars are drawn
  std::ostream* progress = nullptr;  // where bars are drawn (their \r kept); err when null
  std::istream* in = nullptr;        // where a cell given as `-` is read from; std::cin when null
  [[nodiscard]] std::ostream& progress_stream() const { return progress != nullptr ? *progress : err; }
};

struct Command {
  std::string name;
  std::string synopsis;     // "CELL.json --r r1,...,rp --pose x,y,z,θx,θy,θz"
  std::string description;  // one paragraph
  std::vector<OptionSpec> options;
  int positional_min = 0;
  int positional_max = 0;
  std::function<int(const Arguments&, Context&)> run;
  // Options this command knew by another name (old, new): refused with a hint to the new one.
  std::vector<std::pair<std::string, std::string>> renamed_options = {};
  // The exit statuses this command returns and when; empty: kOk, kInfeasible, kBadInput in general.
  std::vector<std::pair<int, std::string>> exit_statuses = {};
};

// Help, man page and completion lay text out for a terminal of this many columns.
inline constexpr std::size_t kHelpWidth = 80;

// `command.exit_statuses`, or the general ones.
std::vector<std::pair<int, std::string>> exit_statuses(const Command& command);

// Every subcommand, in the order `--help` lists them.
const std::vector<Command>& commands();

// Parses the arguments of one subcommand (args after the command name). Returns the parsed
// arguments, or the usage error to print; `help` is set when --help was asked for.
struct ParseOutcome {
  std::optional<Arguments> arguments;
  std::string error;
  bool help = false;
};
ParseOutcome parse_arguments(const Command& command, const std::vector<std::string>& args);

// Runs the command line; argv[0] is the program name.
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, bool terminal = false);

// Shared helpers for subcommands -------------------------------------------------------------

// Parses "a,b,c" into exactly `count` finite numbers (count < 0: any number >= 1); on error
// writes a message naming the option and the value to ctx.err and returns nullopt.
std::optional<std::vector<double>> parse_numbers(std::string_view option, std::string_view text, int count,
                                                 Context& ctx);

std::string help_text(const Command& command);
std::string program_help();
std::string_view version();

}  // namespace cablecell::cli
