// SPDX-License-Identifier: GPL-3.0-or-later
// The man page and the shell completions kept under packaging/ are what the option tables give
// (cli/generated_docs.hpp), and they work: the man page formats without a warning, and bash
// completes commands, options and example names from the script as installed.
#include "cablecell/model/examples.hpp"
#include "cli/cli.hpp"
#include "cli/generated_docs.hpp"
#include "run_process.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using cablecell::testing::read_text_file;
using cablecell::testing::run_process;

const fs::path kPackaging = fs::path(CABLECELL_SOURCE_DIR) / "packaging";
constexpr const char* kRegenerate =
    "; the tables changed: run `cmake --build BUILD --target update-generated-files` and commit the result";

TEST(GeneratedFiles, TheKeptCopiesEqualWhatTheTablesGive) {
  EXPECT_EQ(read_text_file(kPackaging / "cablecell.1"), cablecell::cli::man_page())
      << "cablecell.1" << kRegenerate;
  EXPECT_EQ(read_text_file(kPackaging / "completion" / "cablecell.bash"), cablecell::cli::bash_completion())
      << "cablecell.bash" << kRegenerate;
  EXPECT_EQ(read_text_file(kPackaging / "completion" / "_cablecell"), cablecell::cli::zsh_completion())
      << "_cablecell" << kRegenerate;
}

TEST(GeneratedFiles, TheManPageHasEverySectionAndEveryOption) {
  const std::string page = cablecell::cli::man_page();
  std::size_t at = 0;
  for (const char* section :
       {".SH NAME", ".SH SYNOPSIS", ".SH DESCRIPTION", ".SH OPTIONS", ".SH COMMANDS", ".SH EXIT STATUS",
        ".SH FILES", ".SH ENVIRONMENT", ".SH EXAMPLES", ".SH SEE ALSO"}) {
    const auto found = page.find(std::string("\n") + section + "\n", at);
    EXPECT_NE(found, std::string::npos) << section << " missing or out of order";
    if (found != std::string::npos) at = found;
  }
  EXPECT_NE(page.find("\"cablecell " + std::string(cablecell::cli::version()) + "\""), std::string::npos);
  for (const auto& c : cablecell::cli::commands()) {
    const auto section = page.find(".SS " + c.name + "\n");
    ASSERT_NE(section, std::string::npos) << c.name;
    for (const auto& o : c.options) {
      std::string roff;
      for (const char ch : o.name) roff += ch == '-' ? std::string("\\-") : std::string(1, ch);
      EXPECT_NE(page.find(".B " + roff, section), std::string::npos) << c.name << ' ' << o.name;
    }
    for (const auto& [code, meaning] : cablecell::cli::exit_statuses(c))
      EXPECT_NE(page.find(".B " + std::to_string(code) + "\n" + meaning, section), std::string::npos)
          << c.name;
  }
}

TEST(GeneratedFiles, TheManPageFormatsWithoutWarnings) {
  if (!fs::exists("/usr/bin/groff")) GTEST_SKIP() << "groff is not installed";
  const auto r =
      run_process({"/usr/bin/groff", "-man", "-ww", "-z", "-Kutf8", (kPackaging / "cablecell.1").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

// The words bash offers for `line` (the cursor at its end), sourcing the kept script in a plain
// bash, as bash-completion does when it loads share/bash-completion/completions/cablecell.
std::vector<std::string> bash_complete(const std::string& line) {
  const std::string script = (kPackaging / "completion" / "cablecell.bash").string();
  const std::string program =
      "source '" + script +
      "' || exit 3\n"
      "complete -p cablecell >/dev/null || exit 4\n"
      "read -ra COMP_WORDS <<< \"$LINE\"\n"
      "[[ $LINE == *' ' ]] && COMP_WORDS+=('')\n"
      "COMP_CWORD=$((${#COMP_WORDS[@]} - 1))\n"
      "COMP_LINE=$LINE; COMP_POINT=${#LINE}\n"
      "_cablecell cablecell \"${COMP_WORDS[COMP_CWORD]}\" \"${COMP_WORDS[COMP_CWORD - 1]}\"\n"
      "printf '%s\\n' \"${COMPREPLY[@]}\"\n";
  const auto r =
      run_process({"/usr/bin/env", "LINE=" + line, "/bin/bash", "--norc", "--noprofile", "-c", program});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  std::vector<std::string> words;
  std::istringstream in(r.out);
  for (std::string w; std::getline(in, w);) {
    if (!w.empty()) words.push_back(w);
  }
  std::sort(words.begin(), words.end());
  return words;
}

TEST(BashCompletion, CompletesCommandsExamplesAndOptions) {
  EXPECT_EQ(bash_complete("cablecell ex"), (std::vector<std::string>{"example", "export"}));
  EXPECT_EQ(bash_complete("cablecell va"), (std::vector<std::string>{"validate"}));

  std::vector<std::string> examples = cablecell::model::example_names();
  std::sort(examples.begin(), examples.end());
  EXPECT_EQ(bash_complete("cablecell example "), examples);
  EXPECT_EQ(bash_complete("cablecell example paper-2014-m"),
            (std::vector<std::string>{"paper-2014-movable-cranes"}));
  EXPECT_EQ(bash_complete("cablecell bounds --example "), examples);

  // Every option of bounds, from the same table as its --help, and nothing else.
  const auto& commands = cablecell::cli::commands();
  const auto bounds =
      std::find_if(commands.begin(), commands.end(), [](const auto& c) { return c.name == "bounds"; });
  ASSERT_NE(bounds, commands.end());
  std::vector<std::string> options{"--help"};
  for (const auto& o : bounds->options) options.push_back(o.name);
  std::sort(options.begin(), options.end());
  EXPECT_EQ(bash_complete("cablecell bounds --"), options);
  EXPECT_EQ(bash_complete("cablecell bounds --mo"), (std::vector<std::string>{"--model"}));

  // An option's words, and nothing where the value is a number.
  EXPECT_EQ(bash_complete("cablecell bounds --model "),
            (std::vector<std::string>{"catenary", "hefty", "straight"}));
  EXPECT_EQ(bash_complete("cablecell export --mode o"), (std::vector<std::string>{"offline", "online"}));
  EXPECT_EQ(bash_complete("cablecell report --energy m"), (std::vector<std::string>{"motoring"}));
  EXPECT_TRUE(bash_complete("cablecell tensions --pose ").empty());
}

TEST(ZshCompletion, IsValidZsh) {
  if (!fs::exists("/usr/bin/zsh")) GTEST_SKIP() << "zsh is not installed";
  const auto r = run_process({"/usr/bin/zsh", "-n", (kPackaging / "completion" / "_cablecell").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::string script = read_text_file(kPackaging / "completion" / "_cablecell");
  EXPECT_EQ(script.rfind("#compdef cablecell\n", 0), 0U);
  for (const auto& c : cablecell::cli::commands()) {
    EXPECT_NE(script.find("\n    " + c.name + ")\n"), std::string::npos) << c.name;
    for (const auto& o : c.options) EXPECT_NE(script.find("'" + o.name + "["), std::string::npos) << o.name;
  }
}

}  // namespace
