// SPDX-License-Identifier: GPL-3.0-or-later
// The layout of --help: columns padded by display width (θ, Δ, ², — take one column each), lines
// wrapped at 80 columns, and every command's exit statuses.
#include "cli/cli.hpp"
#include "cli/terminal_text.hpp"
#include "run_process.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace {

using cablecell::cli::display_width;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(DisplayWidth, CountsCharactersNotBytes) {
  EXPECT_EQ(display_width(""), 0U);
  EXPECT_EQ(display_width("--pose"), 6U);
  // Two bytes each in UTF-8, one column each on a terminal.
  EXPECT_EQ(std::string("θx").size(), 3U);
  EXPECT_EQ(display_width("θx"), 2U);
  EXPECT_EQ(display_width("x,y,z,θx,θy,θz"), 14U);
  EXPECT_EQ(display_width("Δr"), 2U);
  EXPECT_EQ(display_width("m/s²"), 4U);
  EXPECT_EQ(display_width("αx,αy,αz"), 8U);
  EXPECT_EQ(display_width("E_ΣOffM"), 7U);
  EXPECT_EQ(display_width("µs"), 2U);
  // Three bytes, one column.
  EXPECT_EQ(std::string("a — b").size(), 7U);
  EXPECT_EQ(display_width("a — b"), 5U);
  EXPECT_EQ(display_width("→"), 1U);
  // A combining acute accent adds no column; wide CJK characters and emoji take two.
  EXPECT_EQ(display_width("e\u0301"), 1U);
  EXPECT_EQ(display_width("\u6f22\u5b57"), 4U);
  EXPECT_EQ(display_width("\U0001F600"), 2U);
  // Bytes that are not UTF-8 count one each, as they are printed as one mark each.
  EXPECT_EQ(display_width("\xff\xfe"), 2U);
  EXPECT_EQ(display_width("a\xce"), 2U);  // a truncated θ
}

TEST(DisplayWidth, PadsAndWraps) {
  EXPECT_EQ(cablecell::cli::pad_to_width("θx", 4), "θx  ");
  EXPECT_EQ(cablecell::cli::pad_to_width("long text", 4), "long text");
  EXPECT_EQ(cablecell::cli::wrap_text("aa bb cc", 5, 2, 0), "aa bb\n  cc\n");
  // Θ counts one column: "θθ θθ" fits in 5 columns though it has 9 bytes.
  EXPECT_EQ(cablecell::cli::wrap_text("θθ θθ θθ", 5, 0, 0), "θθ θθ\nθθ\n");
  // A word wider than the line stays whole on a line of its own.
  EXPECT_EQ(cablecell::cli::wrap_text("a abcdefgh b", 4, 0, 0), "a\nabcdefgh\nb\n");
}

TEST(Help, EveryLineFitsEightyColumnsAndOptionTextLinesUp) {
  std::vector<std::string> texts{cablecell::cli::program_help()};
  for (const auto& c : cablecell::cli::commands()) texts.push_back(cablecell::cli::help_text(c));
  for (const auto& text : texts) {
    for (const auto& line : lines_of(text)) EXPECT_LE(display_width(line), 80U) << line;
  }
  // tensions lists --pose x,y,z,θx,θy,θz and --alpha αx,αy,αz: their help starts in the same column
  // as that of --json, which has no Greek letter.
  const auto& commands = cablecell::cli::commands();
  const auto tensions =
      std::find_if(commands.begin(), commands.end(), [](const auto& c) { return c.name == "tensions"; });
  ASSERT_NE(tensions, commands.end());
  std::size_t pose_column = 0, alpha_column = 0, json_column = 0;
  for (const auto& line : lines_of(cablecell::cli::help_text(*tensions))) {
    auto column_of = [&line](const std::string& help) {
      const auto at = line.find(help);
      return at == std::string::npos ? 0U : display_width(line.substr(0, at));
    };
    if (line.rfind("  --pose ", 0) == 0) pose_column = column_of("platform pose");
    if (line.rfind("  --alpha ", 0) == 0) alpha_column = column_of("angular acceleration");
    if (line.rfind("  --json", 0) == 0) json_column = column_of("print JSON");
  }
  EXPECT_GT(json_column, 10U);
  EXPECT_EQ(pose_column, json_column);
  EXPECT_EQ(alpha_column, json_column);
}

TEST(Help, EveryCommandSaysWhichExitStatusesItReturns) {
  for (const auto& c : cablecell::cli::commands()) {
    const std::string help = cablecell::cli::help_text(c);
    const auto at = help.find("\nExit status:\n");
    ASSERT_NE(at, std::string::npos) << c.name;
    const auto statuses = cablecell::cli::exit_statuses(c);
    ASSERT_FALSE(statuses.empty()) << c.name;
    // 0 and 2 for every command; 1 only for those whose analysis can say infeasible.
    EXPECT_EQ(statuses.front().first, 0) << c.name;
    EXPECT_EQ(statuses.back().first, 2) << c.name;
    for (const auto& [code, meaning] : statuses) {
      EXPECT_NE(help.find("\n  " + std::to_string(code) + "  ", at), std::string::npos)
          << c.name << ' ' << code;
      EXPECT_FALSE(meaning.empty());
    }
  }
  // The binary prints the same help.
  const auto r = cablecell::testing::run_cablecell({"feasibility", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("Exit status:\n  0  every case is feasible"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  1  a case fails"), std::string::npos) << r.out;
  const auto validate = cablecell::testing::run_cablecell({"validate", "--help"});
  EXPECT_EQ(validate.out.find("\n  1  "), std::string::npos)
      << validate.out;  // validate never says infeasible
}

}  // namespace
