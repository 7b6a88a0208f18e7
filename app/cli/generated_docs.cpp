// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli/generated_docs.hpp"

#include "cablecell/model/examples.hpp"
#include "cli/cli.hpp"

#include <sstream>
#include <string_view>
#include <vector>

namespace cablecell::cli {
namespace {

// The words an option's value is one of ("straight|hefty|catenary"), or none.
std::vector<std::string> value_words(const OptionSpec& o) {
  std::vector<std::string> words;
  if (o.value_name.find('|') == std::string::npos) return words;
  std::size_t start = 0;
  while (start <= o.value_name.size()) {
    const auto end = std::min(o.value_name.find('|', start), o.value_name.size());
    words.push_back(o.value_name.substr(start, end - start));
    start = end + 1;
  }
  return words;
}

enum class ValueKind { None, Words, Example, File, Folder, Free };

ValueKind value_kind(const OptionSpec& o) {
  if (o.value_name.empty()) return ValueKind::None;
  if (o.name == "--example") return ValueKind::Example;
  if (!value_words(o).empty()) return ValueKind::Words;
  if (o.value_name == "FILE") return ValueKind::File;
  if (o.value_name == "DIR") return ValueKind::Folder;
  return ValueKind::Free;
}

// Whether the command's positional argument is a cell file (else, for `example`, a name).
bool takes_cell(const Command& c) { return c.positional_max > 0 && c.synopsis.rfind("CELL.json", 0) == 0; }

std::string joined(const std::vector<std::string>& words, const char* separator = " ") {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : separator) + w;
  return s;
}

// ------------------------------------------------------------------------------- man page

// Text for a roff line: backslashes escaped, a leading control character neutralised.
std::string roff(std::string_view text) {
  std::string s;
  for (const char c : text) {
    if (c == '\\') {
      s += "\\e";
    } else {
      s += c;
    }
  }
  if (!s.empty() && (s[0] == '.' || s[0] == '\'')) s.insert(0, "\\&");
  return s;
}

// An option or command word: its hyphens are minus signs (what one types), not hyphens.
std::string roff_literal(std::string_view text) {
  std::string s;
  for (const char c : roff(text)) {
    if (c == '-') {
      s += "\\-";
    } else {
      s += c;
    }
  }
  return s;
}

struct Example {
  const char* command;
  const char* what;
};

constexpr Example kExamples[] = {
    {"cablecell example paper-2014 -o cell.json", "Write the bundled paper cell to cell.json."},
    {"cablecell validate cell.json", "List every problem of a cell file, one a line, with its JSON pointer."},
    {"cablecell example paper-2014 | cablecell validate -", "Check a cell read from standard input."},
    {"cablecell tensions cell.json --pose 0,-1,1,0,0,30 --json",
     "The cable tensions at one pose (m and degrees), as JSON."},
    {"cablecell feasibility --example paper-2014 --r 3,3,3,3 --max-failures 5",
     "Check one configuration over the performance set; list the five worst failures of each kind."},
    {"cablecell bounds --example paper-2014 --json > bounds.json",
     "The certified bounds of the reconfiguration parameters, as JSON."},
    {"cablecell report --example paper-2014 --out paper-report",
     "Reproduce the paper's section V and write report.json, samples.csv and the plots."},
    {"cablecell export --example paper-2014 --ros2 --out controller",
     "Write the controller package of the online case, with a ROS 2 trajectory."},
};

}  // namespace

std::string man_page() {
  std::ostringstream m;
  m << ".\\\" SPDX-License-Identifier: GPL-3.0-or-later\n"
    << ".\\\" cablecell(1), written by `cablecell-docgen man` from the program's option tables.\n"
    << ".TH CABLECELL 1 \"\" \"cablecell " << version() << "\" \"User Commands\"\n"
    << ".SH NAME\n"
    << "cablecell \\- design and analyse reconfigurable suspended cable-driven parallel robot cells\n"
    << ".SH SYNOPSIS\n"
    << ".B cablecell\n"
    << "[\\fBopen\\fR [\\fICELL.json\\fR]]\n"
    << ".br\n"
    << ".B cablecell\n"
    << "\\fICOMMAND\\fR [\\fIARGS\\fR...]\n"
    << ".br\n"
    << ".B cablecell\n"
    << "\\fICOMMAND\\fR \\fB\\-\\-help\\fR\n"
    << ".br\n"
    << ".B cablecell\n"
    << "\\fB\\-\\-help\\fR | \\fB\\-\\-version\\fR\n"
    << ".SH DESCRIPTION\n"
    << "Cablecell designs workcells for reconfigurable suspended cable-driven parallel robots: cable exit "
       "points ride in pairs on mobile bases along overhead bridge cranes. Without a command, or with "
    << "\\fBopen\\fR, it opens the designer (builds with the designer), on \\fICELL.json\\fR or the bundled "
       "paper cell.\n"
    << ".PP\n"
    << "With a command it works headless: human-readable text by default, and with \\fB\\-\\-json\\fR one "
       "JSON "
       "document on standard output whose first keys are \\fBformat\\fR (\\(lqcablecell-\\fIkind\\fR\\(rq) "
       "and "
       "\\fBversion\\fR. A command that fails with \\fB\\-\\-json\\fR prints a \\(lqcablecell-error\\(rq "
       "object. Messages about bad input go to standard error and name the option or the JSON pointer of "
       "the field and the value.\n"
    << ".PP\n"
    << "\\fICELL.json\\fR may be \\fB\\-\\fR to read the cell from standard input; \\fB\\-\\-\\fR ends the "
       "options. Options take their value as the next argument or after \\fB=\\fR.\n"
    << ".SH OPTIONS\n"
    << ".TP\n.B \\-\\-help\nThe commands; with a command, that command's usage, options and exit statuses.\n"
    << ".TP\n.B \\-\\-version\nThe program's version.\n"
    << ".SH COMMANDS\n";
  for (const auto& c : commands()) {
    m << ".SS " << roff(c.name) << "\n"
      << ".B cablecell " << roff_literal(c.name) << "\n"
      << roff(c.synopsis) << "\n"
      << ".PP\n"
      << roff(c.description) << "\n";
    for (const auto& o : c.options) {
      m << ".TP\n"
        << ".B " << roff_literal(o.name);
      if (!o.value_name.empty()) m << " \\fI" << roff(o.value_name) << "\\fR";
      m << "\n" << roff(o.help) << "\n";
    }
    m << ".PP\nExit status:\n";
    for (const auto& [code, meaning] : exit_statuses(c))
      m << ".TP\n.B " << code << "\n" << roff(meaning) << "\n";
  }
  m << ".SH EXIT STATUS\n"
    << ".TP\n.B 0\nSuccess: the cell is valid, the analysis is feasible, the file was written.\n"
    << ".TP\n.B 1\nThe analysis says infeasible (no certified bounds, an infeasible case or sample).\n"
    << ".TP\n.B 2\nBad input or usage: an invalid cell, an unknown option or value, a file that cannot be "
       "written, standard output that cannot be written.\n"
    << ".PP\nEach command's section above says which of them it returns and when.\n"
    << ".SH FILES\n"
    << ".TP\n.I /usr/share/cablecell/cells/\nThe example cells (also built into the program: \\fBcablecell "
       "example\\fR).\n"
    << ".TP\n.I /usr/share/doc/cablecell/\nThe user guide, the command line (cli.md), the cell file format "
       "(file-format.md), the controller package and report formats (export-format.md) and the "
       "messages (errors.md).\n"
    << ".TP\n.I DIR/report.json\\fR, \\fIDIR/samples.csv\\fR, \\fIDIR/*.svg\nWritten by \\fBreport "
       "\\-\\-out\\fR \\fIDIR\\fR; the folder is replaced as a whole.\n"
    << ".TP\n.I DIR/config.json\\fR, \\fIDIR/setpoints.csv\\fR, \\fIDIR/trajectory.yaml\nThe controller "
       "package written by \\fBexport \\-\\-out\\fR \\fIDIR\\fR; with \\fIDIR/.cablecell-files\\fR, the list "
       "of the files written.\n"
    << ".SH ENVIRONMENT\n"
    << "The command line reads no environment variable of its own. The designer is a Qt program and reads "
       "Qt's, among them:\n"
    << ".TP\n.B DISPLAY\\fR, \\fBWAYLAND_DISPLAY\nThe display to open the designer on.\n"
    << ".TP\n.B QT_QPA_PLATFORM\nQt's platform plugin, e.g. \\fBoffscreen\\fR to run without a display.\n"
    << ".SH EXAMPLES\n";
  for (const auto& e : kExamples) m << ".TP\n.B " << roff_literal(e.command) << "\n" << roff(e.what) << "\n";
  m << ".SH SEE ALSO\n"
    << "The user guide and the formats in \\fI/usr/share/doc/cablecell/\\fR.\n";
  return m.str();
}

// --------------------------------------------------------------------------- completions

std::string bash_completion() {
  const std::string examples = joined(model::example_names());
  std::string names;
  for (const auto& c : commands()) names += (names.empty() ? "" : " ") + c.name;
  std::ostringstream b;
  b << "# bash completion for cablecell(1)                           -*- shell-script -*-\n"
       "# SPDX-License-Identifier: GPL-3.0-or-later\n"
       "# Written by `cablecell-docgen bash` from the program's option tables; do not edit.\n"
       "_cablecell() {\n"
       "  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD - 1]}\n"
       "  COMPREPLY=()\n"
       "  if ((COMP_CWORD == 1)); then\n"
       "    COMPREPLY=($(compgen -W '"
    << names
    << " open --help --version' -- \"$cur\"))\n"
       "    return\n"
       "  fi\n"
       "  local command=${COMP_WORDS[1]}\n"
       "  # The value of the option before the cursor.\n"
       "  case \"$command $prev\" in\n";
  for (const auto& c : commands()) {
    for (const auto& o : c.options) {
      b << "    '" << c.name << ' ' << o.name << "') ";
      switch (value_kind(o)) {
        case ValueKind::None:
          b << ";;\n";
          continue;
        case ValueKind::Words:
          b << "COMPREPLY=($(compgen -W '" << joined(value_words(o)) << "' -- \"$cur\"))";
          break;
        case ValueKind::Example:
          b << "COMPREPLY=($(compgen -W '" << examples << "' -- \"$cur\"))";
          break;
        case ValueKind::File:
          b << "COMPREPLY=($(compgen -f -- \"$cur\"))";
          break;
        case ValueKind::Folder:
          b << "COMPREPLY=($(compgen -d -- \"$cur\"))";
          break;
        case ValueKind::Free:
          b << "return ;;\n";  // a number, an id: nothing to offer
          continue;
      }
      b << "; return ;;\n";
    }
  }
  b << "  esac\n"
       "  local options\n"
       "  case $command in\n";
  for (const auto& c : commands()) {
    std::vector<std::string> options;
    for (const auto& o : c.options) options.push_back(o.name);
    options.emplace_back("--help");
    b << "    " << c.name << ") options='" << joined(options) << "' ;;\n";
  }
  b << "    open) COMPREPLY=($(compgen -f -X '!*.json' -- \"$cur\") $(compgen -d -- \"$cur\")); return ;;\n"
       "    *) return ;;\n"
       "  esac\n"
       "  if [[ $cur == -* ]]; then\n"
       "    COMPREPLY=($(compgen -W \"$options\" -- \"$cur\"))\n"
       "    return\n"
       "  fi\n"
       "  case $command in\n"
       "    example) COMPREPLY=($(compgen -W '"
    << examples << "' -- \"$cur\")) ;;\n";
  std::vector<std::string> cell_commands;
  for (const auto& c : commands()) {
    if (takes_cell(c)) cell_commands.push_back(c.name);
  }
  b << "    " << joined(cell_commands, "|")
    << ") COMPREPLY=($(compgen -f -X '!*.json' -- \"$cur\") $(compgen -d -- \"$cur\")) ;;\n"
       "  esac\n"
       "}\n"
       "complete -F _cablecell -o filenames cablecell\n";
  return b.str();
}

namespace {

// Text inside a zsh _arguments spec in single quotes: its brackets and colons escaped.
std::string zsh_text(std::string_view text) {
  std::string s;
  for (const char c : text) {
    if (c == '\'') {
      s += "'\\''";
    } else if (c == '[' || c == ']' || c == ':' || c == '\\') {
      s += '\\';
      s += c;
    } else {
      s += c;
    }
  }
  return s;
}

}  // namespace

std::string zsh_completion() {
  const std::string examples = joined(model::example_names());
  std::ostringstream z;
  z << "#compdef cablecell\n"
       "# SPDX-License-Identifier: GPL-3.0-or-later\n"
       "# zsh completion for cablecell(1), written by `cablecell-docgen zsh` from the program's option\n"
       "# tables; do not edit.\n"
       "_cablecell() {\n"
       "  local -a commands\n"
       "  commands=(\n";
  for (const auto& c : commands()) {
    const auto end = c.description.find(". ");
    std::string sentence = end == std::string::npos ? c.description : c.description.substr(0, end);
    if (!sentence.empty() && sentence.back() == '.') sentence.pop_back();
    // Only the first colon separates the name from its description; quotes as in the specs.
    std::string quoted;
    for (const char ch : sentence) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    z << "    '" << c.name << ':' << quoted << "'\n";
  }
  z << "    'open:open the designer on a cell file'\n"
       "  )\n"
       "  if ((CURRENT == 2)); then\n"
       "    _describe -t commands 'cablecell command' commands\n"
       "    _arguments '--help[the commands]' '--version[the program version]'\n"
       "    return\n"
       "  fi\n"
       "  local command=$words[2]\n"
       "  shift words\n"
       "  ((CURRENT--))\n"
       "  case $command in\n";
  for (const auto& c : commands()) {
    z << "    " << c.name << ")\n      _arguments -s";
    for (const auto& o : c.options) {
      z << " \\\n        '" << o.name << '[' << zsh_text(o.help) << ']';
      switch (value_kind(o)) {
        case ValueKind::None:
          break;
        case ValueKind::Words:
          z << ':' << zsh_text(o.value_name) << ":(" << joined(value_words(o)) << ')';
          break;
        case ValueKind::Example:
          z << ":example:(" << examples << ')';
          break;
        case ValueKind::File:
          z << ":file:_files";
          break;
        case ValueKind::Folder:
          z << ":folder:_files -/";
          break;
        case ValueKind::Free:
          z << ':' << zsh_text(o.value_name) << ": ";
          break;
      }
      z << '\'';
    }
    z << " \\\n        '--help[this text]'";
    if (c.name == "example") {
      z << " \\\n        '1::example:(" << examples << ")'";
    } else if (takes_cell(c)) {
      z << " \\\n        '1::cell file:_files -g \"*.json(-.)\"'";
    }
    z << "\n      ;;\n";
  }
  z << "    open)\n      _files -g '*.json(-.)'\n      ;;\n"
       "  esac\n"
       "}\n"
       "_cablecell \"$@\"\n";
  return z.str();
}

}  // namespace cablecell::cli
