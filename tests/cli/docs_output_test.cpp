// SPDX-License-Identifier: GPL-3.0-or-later
// docs/cli.md shows what commands print ("$ cablecell ..." followed by the output): this runs each
// of them and compares, so that the page cannot drift from the program. A documented line matches
// when its words are the same, each whole number is equal and each decimal agrees to within one
// unit of the last digit the page shows; a number of seconds (s, ms, µs, min) is a time and
// matches any number; "..." stands for any lines, none included.
#include "cablecell/model/examples.hpp"
#include "run_process.hpp"
#include "test_folder.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

using cablecell::testing::read_text_file;
using cablecell::testing::run_process;

struct DocumentedRun {
  std::string command;  // after "$ "
  std::vector<std::string> output;
  int line = 0;  // in docs/cli.md
};

// Every "$ cablecell" line of a code block (fenced, or indented by four spaces) with the lines
// after it up to the next "$" line or the block's end; in an indented block a blank line ends
// it too.
std::vector<DocumentedRun> documented_runs(const std::string& page) {
  std::vector<DocumentedRun> runs;
  std::istringstream in(page);
  std::string line;
  bool fenced = false;
  bool open = false;  // collecting a run's output
  int number = 0;
  auto close = [&] {
    if (!open) return;
    auto& out = runs.back().output;
    while (!out.empty() && out.back().empty()) out.pop_back();
    open = false;
  };
  while (std::getline(in, line)) {
    ++number;
    if (line.rfind("```", 0) == 0) {
      close();
      fenced = !fenced;
      continue;
    }
    const bool indented = !fenced && line.rfind("    ", 0) == 0;
    if (!fenced && !indented) {
      close();
      continue;
    }
    const std::string text = indented ? line.substr(4) : line;
    if (text.rfind("$ cablecell ", 0) == 0) {
      close();
      runs.push_back({text.substr(2), {}, number});
      open = true;
    } else if (open) {
      runs.back().output.push_back(text);
    }
  }
  close();
  return runs;
}

struct Token {
  bool number = false;
  std::string text;   // the word, or the number as written
  double value = 0;   // a number's value
  double unit = 0;    // one unit of its last digit
  bool time = false;  // a number of seconds: any value matches
};

std::vector<Token> tokens(const std::string& line) {
  static const std::regex number(R"([-+]?\d+(\.\d+)?(e[-+]?\d+)?)");
  static const std::regex time_unit(R"(^ ?(s|ms|µs|min)\b)");
  std::vector<Token> out;
  auto words = [&out](const std::string& text) {
    std::istringstream in(text);
    for (std::string w; in >> w;) out.push_back({false, w});
  };
  std::size_t at = 0;
  for (auto it = std::sregex_iterator(line.begin(), line.end(), number); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    const auto start = static_cast<std::size_t>(m.position(0));
    const std::string before = line.substr(at, start - at);
    // A digit inside a word ("r1", "paper-2014", "cable-1") belongs to the word.
    if (start > 0 &&
        (std::isalpha(static_cast<unsigned char>(line[start - 1])) != 0 || line[start - 1] == '_' ||
         (line[start - 1] == '-' && start > 1 &&
          std::isalnum(static_cast<unsigned char>(line[start - 2])) != 0)))
      continue;
    words(before);
    Token t{true, m.str(0), std::stod(m.str(0))};
    const std::string fraction = m[1].matched ? m[1].str().substr(1) : "";
    const int exponent = m[2].matched ? std::stoi(m[2].str().substr(1)) : 0;
    // A whole number (a count) must be equal; a decimal may differ by one unit of its last digit.
    t.unit = fraction.empty() && !m[2].matched ? 0.0
                                               : std::pow(10.0, exponent - static_cast<int>(fraction.size()));
    const std::string after = line.substr(start + static_cast<std::size_t>(m.length(0)));
    t.time = std::regex_search(after, time_unit);
    out.push_back(t);
    at = start + static_cast<std::size_t>(m.length(0));
  }
  words(line.substr(at));
  return out;
}

// Why `real` does not match `documented`, or nullopt when it does.
std::optional<std::string> mismatch(const std::string& documented, const std::string& real) {
  const auto want = tokens(documented);
  const auto got = tokens(real);
  if (want.size() != got.size()) return "the lines differ in their words";
  for (std::size_t k = 0; k < want.size(); ++k) {
    const Token& w = want[k];
    const Token& g = got[k];
    if (w.number != g.number) return "'" + w.text + "' against '" + g.text + "'";
    if (!w.number) {
      if (w.text != g.text) return "'" + w.text + "' against '" + g.text + "'";
      continue;
    }
    if (w.time) continue;
    // Rounding to the digits shown can differ by one unit of the last digit between builds.
    if (std::abs(w.value - g.value) > w.unit * 1.0000001)
      return "the number " + w.text + " is " + g.text + " now";
  }
  return std::nullopt;
}

class DocsOutput : public ::testing::Test {
 protected:
  // The files the page's examples name: paper.json (the paper cell) and cell.json (the paper
  // cell with the three problems the page lists).
  void SetUp() override {
    const std::string paper(cablecell::model::example_json("paper-2014"));
    std::ofstream(folder_.path() / "paper.json") << paper;
    nlohmann::json bad = nlohmann::json::parse(paper);
    bad["platform"]["mass"] = -1;
    bad["cable_types"][0]["tension_min"] = 40000;
    bad["cables"][4]["anchor"] = "B42";
    std::ofstream(folder_.path() / "cell.json") << bad.dump(2);
  }
  cablecell::testing::TestFolder folder_{"cablecell-docs-output"};
};

TEST_F(DocsOutput, EveryPrintedExampleInCliMdIsWhatTheProgramPrints) {
  const auto runs = documented_runs(read_text_file(std::string(CABLECELL_SOURCE_DIR) + "/docs/cli.md"));
  ASSERT_GE(runs.size(), 6U);
  for (const auto& run : runs) {
    SCOPED_TRACE("docs/cli.md:" + std::to_string(run.line) + ": $ " + run.command);
    if (run.output.empty()) continue;  // a command shown without its output
    // In a fresh folder with the page's files, as a reader would type it.
    const std::string shell = "cd '" + folder_.path().string() + "' && exec '" +
                              std::string(CABLECELL_BINARY) + "'" +
                              run.command.substr(std::string("cablecell").size());
    const auto r = run_process({"/bin/sh", "-c", shell});
    EXPECT_NE(r.exit_code, 128 + 6) << r.err;
    std::vector<std::string> real;
    std::istringstream in(r.out);
    for (std::string line; std::getline(in, line);) real.push_back(line);
    while (!real.empty() && real.back().empty()) real.pop_back();

    // Documented lines in order; "..." skips to the line that matches the next documented one.
    std::size_t k = 0;
    bool skipping = false;
    for (const auto& want : run.output) {
      if (want == "...") {
        skipping = true;
        continue;
      }
      std::optional<std::string> why = "the output ended";
      while (k < real.size()) {
        why = mismatch(want, real[k++]);
        if (!why || !skipping) break;
      }
      EXPECT_FALSE(why.has_value()) << "documented: " << want << "\n"
                                    << "printed:    " << (k > 0 && k <= real.size() ? real[k - 1] : "")
                                    << "\n"
                                    << *why << "\nthe whole output:\n"
                                    << r.out;
      if (why) break;
      skipping = false;
    }
    if (!skipping) {
      EXPECT_EQ(k, real.size()) << "lines printed beyond the documented ones:\n" << r.out;
    }
  }
}

TEST(DocsOutputMatching, NumbersWithinTheLastDigitShownAndTimesAnything) {
  EXPECT_FALSE(mismatch("  E_ΣOffM 5.2738e+05 J", "  E_ΣOffM   5.2738e+05 J"));
  EXPECT_FALSE(mismatch("E 5.2738e+05 J", "E 5.2739e+05 J"));  // one unit of the last digit
  EXPECT_TRUE(mismatch("E 5.2738e+05 J", "E 5.2741e+05 J"));
  EXPECT_TRUE(mismatch("margin 1101.6 N", "margin 1101.9 N"));
  EXPECT_FALSE(mismatch("in 1.98 s", "in 7.5 s"));
  EXPECT_FALSE(mismatch("in 29.6 ms", "in 31.0 ms"));
  EXPECT_TRUE(mismatch("4181 samples", "4180 samples"));
  EXPECT_FALSE(mismatch("r1 cable-1 paper-2014", "r1 cable-1 paper-2014"));
  EXPECT_TRUE(mismatch("r1 cable-1", "r2 cable-1"));
  EXPECT_TRUE(mismatch("holds", "DOES NOT HOLD"));
  EXPECT_TRUE(mismatch("x 1.0 y", "x 1.0"));
  EXPECT_TRUE(mismatch("r = (3.4053, 2.9111)", "r = (3.4053, 2.9113)"));
  EXPECT_FALSE(mismatch("-0.0037 m", "-0.0038 m"));
}

}  // namespace
