// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli/terminal_progress.hpp"

#include <algorithm>
#include <ostream>

namespace cablecell::cli {

TerminalProgress::TerminalProgress(std::ostream& err, bool enabled) : err_(err), enabled_(enabled) {}

TerminalProgress::~TerminalProgress() { finish(); }

void TerminalProgress::stage(std::string_view name) {
  if (!enabled_) return;
  const std::lock_guard lock(mutex_);
  complete_stage();
  stage_ = std::string(name);
  drawn_ = false;
  draw(0.0);
}

void TerminalProgress::progress(double fraction) {
  if (!enabled_) return;
  const std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  // Redrawing more than ~20 times a second only costs time.
  if (fraction < 1.0 && now - last_draw_ < std::chrono::milliseconds(50)) return;
  last_draw_ = now;
  draw(fraction);
}

void TerminalProgress::draw(double fraction) {
  constexpr int kWidth = 30;
  const double f = std::clamp(fraction, 0.0, 1.0);
  const int filled = static_cast<int>(f * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '.');
  err_ << '\r' << (stage_.empty() ? std::string("working") : stage_) << " [" << bar << "] "
       << static_cast<int>(f * 100.0) << "%" << std::flush;
  drawn_ = true;
}

// A stage that is left is done: its line ends at 100 %, not wherever the last throttled redraw
// happened to leave it.
void TerminalProgress::complete_stage() {
  if (!drawn_) return;
  draw(1.0);
  err_ << '\n' << std::flush;
  drawn_ = false;
}

void TerminalProgress::finish() {
  if (!enabled_) return;
  const std::lock_guard lock(mutex_);
  complete_stage();
}

}  // namespace cablecell::cli
