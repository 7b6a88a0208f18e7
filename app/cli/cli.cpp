// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli/cli.hpp"
#include "cli/terminal_text.hpp"

#include "cablecell/model/cell_io.hpp"
#include "cli/commands.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <ostream>
#include <sstream>

#ifndef CABLECELL_VERSION
#define CABLECELL_VERSION "0.0.0"
#endif

namespace cablecell::cli {

std::optional<std::string> Arguments::value(std::string_view option) const {
  const auto it = values.find(option);
  if (it == values.end()) return std::nullopt;
  return it->second;
}

std::string_view version() { return CABLECELL_VERSION; }

const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
      make_validate_command(),    make_example_command(), make_info_command(),    make_tensions_command(),
      make_feasibility_command(), make_bounds_command(),  make_offline_command(), make_map_command(),
      make_report_command(),      make_export_command(),
  };
  return all;
}

std::vector<std::pair<int, std::string>> exit_statuses(const Command& command) {
  if (!command.exit_statuses.empty()) return command.exit_statuses;
  return {{kOk, "success"}, {kInfeasible, "the analysis says infeasible"}, {kBadInput, "bad input or usage"}};
}

namespace {

// Rows of two columns: the left padded by display width, the right wrapped beside it; a left
// wider than `max_left` puts its text on the next line.
std::string two_columns(const std::vector<std::pair<std::string, std::string>>& rows, std::size_t max_left) {
  std::size_t left_width = 0;
  for (const auto& [left, right] : rows) {
    if (const std::size_t w = display_width(left); w <= max_left) left_width = std::max(left_width, w);
  }
  const std::size_t column = left_width + 2;
  std::string s;
  for (const auto& [left, right] : rows) {
    if (display_width(left) > left_width) {
      s += left + '\n';
      s += std::string(column, ' ') + wrap_text(right, kHelpWidth, column, column);
    } else {
      s += pad_to_width(left, column) + wrap_text(right, kHelpWidth, column, column);
    }
  }
  return s;
}

}  // namespace

std::string help_text(const Command& command) {
  std::string s = "Usage: cablecell " + command.name;
  const std::size_t usage_indent = display_width(s) + 1;
  s += command.synopsis.empty() ? "\n"
                                : " " + wrap_text(command.synopsis, kHelpWidth, usage_indent, usage_indent);
  s += '\n' + wrap_text(command.description, kHelpWidth, 0, 0);
  std::vector<std::pair<std::string, std::string>> rows;
  for (const auto& o : command.options)
    rows.emplace_back("  " + o.name + (o.value_name.empty() ? "" : " " + o.value_name), o.help);
  rows.emplace_back("  --help", "this text");
  s += "\nOptions:\n" + two_columns(rows, 30);
  std::vector<std::pair<std::string, std::string>> statuses;
  for (const auto& [code, meaning] : exit_statuses(command))
    statuses.emplace_back("  " + std::to_string(code), meaning);
  s += "\nExit status:\n" + two_columns(statuses, 6);
  return s;
}

std::string program_help() {
  std::string s =
      "Usage: cablecell [COMMAND] [ARGS...]\n\n" +
      wrap_text(
          "Cablecell designs workcells for reconfigurable suspended cable-driven parallel robots. "
          "Without a command it opens the designer on the bundled paper cell (GUI builds).",
          kHelpWidth, 0, 0) +
      "\nCommands:\n";
  std::vector<std::pair<std::string, std::string>> rows;
  for (const auto& c : commands()) {
    // The first sentence.
    const auto end = c.description.find(". ");
    rows.emplace_back("  " + c.name,
                      end == std::string::npos ? c.description : c.description.substr(0, end + 1));
  }
  s += two_columns(rows, 16);
  s += "\nGeneral options:\n" +
       two_columns({{"  --help", "this text; `cablecell COMMAND --help` for one command"},
                    {"  --version", "the program version"}},
                   16);
  s += "\nExit status:\n" +
       two_columns(
           {{"  0", "success"}, {"  1", "the analysis says infeasible"}, {"  2", "bad input or usage"}}, 6);
  s += "\nEach command's --help says which of these it returns and when.\n";
  return s;
}

std::optional<std::vector<double>> parse_numbers(std::string_view option, std::string_view text, int count,
                                                 Context& ctx) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto end = std::min(text.find(',', start), text.size());
    const auto item = text.substr(start, end - start);
    double v = 0;
    const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(v)) {
      ctx.err << "cablecell: " << option << ": '" << std::string(item) << "' in '" << std::string(text)
              << "' is not a finite number\n";
      return std::nullopt;
    }
    values.push_back(v);
    start = end + 1;
  }
  if (count >= 0 && static_cast<int>(values.size()) != count) {
    ctx.err << "cablecell: " << option << ": '" << std::string(text) << "' has " << values.size()
            << " values, expected " << count << '\n';
    return std::nullopt;
  }
  return values;
}

model::Loaded<model::Cell> load_cell_source(const std::string& path, Context& ctx) {
  if (path != kStandardInput) return model::load_cell(path);
  // Relative mesh paths of a cell piped in are read from the current folder.
  std::error_code ec;
  return model::load_cell(ctx.in != nullptr ? *ctx.in : std::cin, std::filesystem::current_path(ec));
}

std::optional<model::Cell> load_cell_argument(const std::string& path, Context& ctx,
                                              std::filesystem::path* base_dir) {
  auto loaded = load_cell_source(path, ctx);
  if (!loaded.ok()) {
    ctx.err << "cablecell: " << path << ": " << loaded.problems.size() << " problem"
            << (loaded.problems.size() == 1 ? "" : "s") << ":\n";
    for (const auto& p : loaded.problems) ctx.err << "  " << p.to_string() << '\n';
    return std::nullopt;
  }
  if (base_dir != nullptr) {
    std::error_code ec;
    *base_dir = path == kStandardInput ? std::filesystem::current_path(ec)
                                       : std::filesystem::path(path).parent_path();
  }
  return std::move(loaded.value);
}

namespace {

const Command* find_command(std::string_view name) {
  for (const auto& c : commands()) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

const OptionSpec* find_option(const Command& c, std::string_view name) {
  for (const auto& o : c.options) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

}  // namespace

ParseOutcome parse_arguments(const Command& command, const std::vector<std::string>& args) {
  ParseOutcome outcome;
  Arguments parsed;
  bool options_ended = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    // After "--" every argument is positional: a cell file named "-x.json", say.
    if (options_ended) {
      parsed.positional.push_back(a);
      continue;
    }
    if (a == "--") {
      options_ended = true;
      continue;
    }
    if (a == "--help" || a == "-h") {
      outcome.help = true;
      return outcome;
    }
    // "-4.5" is a number (a negative coordinate), not an option.
    const bool looks_numeric =
        a.size() > 1 && (std::isdigit(static_cast<unsigned char>(a[1])) != 0 || a[1] == '.');
    if (a.size() > 1 && a[0] == '-' && !looks_numeric) {
      std::string option = a;
      std::optional<std::string> inline_value;
      if (const auto eq = a.find('='); eq != std::string::npos) {
        option = a.substr(0, eq);
        inline_value = a.substr(eq + 1);
      }
      const OptionSpec* spec = find_option(command, option);
      if (spec == nullptr) {
        for (const auto& [old_name, new_name] : command.renamed_options) {
          if (option == old_name) {
            outcome.error = "option '" + option + "' is now '" + new_name + "' (one name per meaning: " +
                            "--energy counts energy, --mode picks what `export` plays)";
            return outcome;
          }
        }
        outcome.error = "unknown option '" + option + "'; see `cablecell " + command.name + " --help`";
        return outcome;
      }
      if (spec->value_name.empty()) {
        if (inline_value) {
          outcome.error = "option '" + option + "' takes no value";
          return outcome;
        }
        parsed.values[option] = "";
      } else if (inline_value) {
        parsed.values[option] = *inline_value;
      } else {
        if (i + 1 >= args.size()) {
          outcome.error = "option '" + option + "' needs a value (" + spec->value_name + ")";
          return outcome;
        }
        parsed.values[option] = args[++i];
      }
      continue;
    }
    parsed.positional.push_back(a);
  }
  const auto count = static_cast<int>(parsed.positional.size());
  if (count < command.positional_min || count > command.positional_max) {
    outcome.error = "expected " + command.synopsis + "; see `cablecell " + command.name + " --help`";
    return outcome;
  }
  outcome.arguments = std::move(parsed);
  return outcome;
}

int run(const std::vector<std::string>& args, std::ostream& raw_out, std::ostream& raw_err, bool terminal) {
  std::string errors;
  ControlEscapingBuffer out_buffer(raw_out.rdbuf());
  ControlEscapingBuffer err_buffer(raw_err.rdbuf(), &errors);
  std::ostream out(&out_buffer);
  std::ostream err(&err_buffer);
  Context ctx{out, err, terminal, &raw_err};
  const Command* command = nullptr;
  bool json = false;
  const auto finish = [&](int code) {
    // A script that asked for JSON gets JSON on stdout whatever happened.
    if (command != nullptr && json && code != kOk && out_buffer.written() == 0)
      out << json_text(error_json(command->name, code, errors)) << '\n';
    raw_out.flush();
    // A result that could not be written (a full disk, a closed stdout) is no success.
    if (!out || !raw_out) {
      err << "cablecell" << (command != nullptr ? " " + command->name : std::string())
          << ": cannot write standard output\n";
      code = kBadInput;
    }
    err.flush();
    return code;
  };
  if (args.size() < 2) {
    err << program_help();
    return finish(kBadInput);
  }
  const std::string& name = args[1];
  if (name == "--help" || name == "-h" || name == "help") {
    out << program_help();
    return finish(kOk);
  }
  if (name == "--version") {
    out << "cablecell " << version() << '\n';
    return finish(kOk);
  }
  command = find_command(name);
  if (command == nullptr) {
    err << "cablecell: unknown command '" << name << "'; `cablecell --help` lists the commands\n";
    return finish(kBadInput);
  }
  const std::vector<std::string> rest(args.begin() + 2, args.end());
  const auto options_end = std::find(rest.begin(), rest.end(), "--");
  json = std::find(rest.begin(), options_end, "--json") != options_end;
  ParseOutcome outcome = parse_arguments(*command, rest);
  if (outcome.help) {
    out << help_text(*command);
    return finish(kOk);
  }
  if (!outcome.arguments) {
    err << "cablecell " << command->name << ": " << outcome.error << '\n';
    return finish(kBadInput);
  }
  const Arguments& parsed = *outcome.arguments;
  try {
    return finish(command->run(parsed, ctx));
  } catch (const std::exception& e) {
    // Exceptions mean a broken invariant; report and fail without a crash.
    err << "cablecell " << command->name << ": internal error: " << e.what() << '\n';
    return finish(kBadInput);
  }
}

}  // namespace cablecell::cli
