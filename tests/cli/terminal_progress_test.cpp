// SPDX-License-Identifier: GPL-3.0-or-later
// The progress bar on stderr: every stage's line ends at 100 %, however far the last throttled
// redraw got, and a silent sink writes nothing.
#include "cli/terminal_progress.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace cablecell::cli {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    // What a terminal shows: the text after the line's last carriage return.
    const auto cr = line.rfind('\r');
    out.push_back(cr == std::string::npos ? line : line.substr(cr + 1));
  }
  return out;
}

TEST(TerminalProgress, EveryStageEndsAtOneHundredPercent) {
  std::ostringstream err;
  {
    TerminalProgress progress(err, true);
    progress.stage("bounds");
    progress.progress(0.3);
    progress.progress(0.31);  // within 50 ms of the last redraw: not drawn
    progress.stage("offline");
    progress.progress(0.5);
    progress.finish();
  }
  const auto lines = lines_of(err.str());
  ASSERT_EQ(lines.size(), 2u) << err.str();
  EXPECT_EQ(lines[0], "bounds [##############################] 100%");
  EXPECT_EQ(lines[1], "offline [##############################] 100%");
}

TEST(TerminalProgress, ASilentSinkWritesNothing) {
  std::ostringstream err;
  {
    TerminalProgress progress(err, false);
    progress.stage("bounds");
    progress.progress(0.5);
    progress.finish();
  }
  EXPECT_TRUE(err.str().empty());
}

}  // namespace
}  // namespace cablecell::cli
