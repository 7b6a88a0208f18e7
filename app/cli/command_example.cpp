// SPDX-License-Identifier: GPL-3.0-or-later
// `cablecell example [NAME] [-o FILE]`: the bundled example cells.
#include "cablecell/model/cell_io.hpp"
#include "cablecell/model/examples.hpp"
#include "cli/commands.hpp"
#include "cli/terminal_text.hpp"

#include <nlohmann/json.hpp>

#include <ostream>

namespace cablecell::cli {
namespace {

void list_examples(std::ostream& s) {
  for (const auto& name : model::example_names()) s << "  " << name << '\n';
}

int run_example(const Arguments& args, Context& ctx) {
  const auto output = args.has("-o") ? args.value("-o") : args.value("--output");
  if (args.positional.empty()) {
    if (output) {
      ctx.err << "cablecell example: -o needs an example NAME; the examples are:\n";
      list_examples(ctx.err);
      return kBadInput;
    }
    if (args.has("--json")) {
      nlohmann::json j = json_document("examples", 1);
      j["examples"] = model::example_names();
      ctx.out << json_text(j) << '\n';
    } else {
      ctx.out << "Example cells (`cablecell example NAME [-o FILE]` writes one):\n";
      list_examples(ctx.out);
    }
    return kOk;
  }
  const std::string& name = args.positional.front();
  const auto text = model::example_json(name);
  if (text.empty()) {
    ctx.err << "cablecell example: unknown example '" << name << "'; the examples are:\n";
    list_examples(ctx.err);
    return kBadInput;
  }
  if (!output) {
    ctx.out << text;
    return kOk;
  }
  if (output->empty()) {
    ctx.err << "cablecell example: -o needs a file name\n";
    return kBadInput;
  }
  std::string error;
  if (!model::write_file_atomically(*output, text, &error)) {
    ctx.err << "cablecell example: " << error << '\n';
    return kBadInput;
  }
  if (args.has("--json")) {
    nlohmann::json j = json_document("example-written", 1);
    j["example"] = name;
    j["file"] = *output;
    j["bytes"] = text.size();
    ctx.out << json_text(j) << '\n';
  } else {
    ctx.out << "wrote example '" << name << "' to " << *output << '\n';
  }
  return kOk;
}

}  // namespace

Command make_example_command() {
  Command c;
  c.name = "example";
  c.synopsis = "[NAME] [-o FILE]";
  c.description =
      "Writes a bundled example cell as JSON to standard output, or atomically to FILE with -o. "
      "Without NAME it lists the examples (paper-2014: the ICRA 2014 cell; paper-2014-movable-cranes: "
      "the same with both bridge cranes movable, six parameters).";
  c.options = {{"-o", "FILE", "write to FILE instead of standard output"},
               {"--output", "FILE", "the same as -o"},
               {"--json", "", "list the names, or report the written file, as JSON"}};
  c.positional_min = 0;
  c.positional_max = 1;
  c.run = run_example;
  c.exit_statuses = {{kOk, "listed, printed or written"},
                     {kBadInput, "an unknown example, a file that cannot be written, or bad usage"}};
  return c;
}

}  // namespace cablecell::cli
