// SPDX-License-Identifier: GPL-3.0-or-later
// A progress bar on stderr for long command-line runs (--progress, or a terminal).
#pragma once

#include "cablecell/compute/progress.hpp"

#include <chrono>
#include <iosfwd>
#include <mutex>
#include <string>

namespace cablecell::cli {

class TerminalProgress final : public compute::ProgressSink {
 public:
  // enabled = false: a silent sink (for --json or a non-terminal stderr without --progress).
  TerminalProgress(std::ostream& err, bool enabled);
  ~TerminalProgress() override;
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;
  void progress(double fraction) override;
  void stage(std::string_view name) override;
  void finish();

 private:
  void draw(double fraction);
  void complete_stage();
  std::ostream& err_;
  bool enabled_;
  bool drawn_ = false;
  std::string stage_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace cablecell::cli
