// SPDX-License-Identifier: GPL-3.0-or-later
// Long computations report progress through a sink and stop when their stop token asks.
// Sinks may be called from worker threads: implementations must be thread-safe.
#pragma once

#include <atomic>
#include <string_view>

namespace cablecell::compute {

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  ProgressSink() = default;
  ProgressSink(const ProgressSink&) = delete;
  ProgressSink& operator=(const ProgressSink&) = delete;
  // fraction in [0, 1] of the current stage.
  virtual void progress(double fraction) = 0;
  // A short name of the stage that starts now ("upper bounds", "certification", ...).
  virtual void stage(std::string_view /*name*/) {}
};

class NullProgress final : public ProgressSink {
 public:
  void progress(double /*fraction*/) override {}
};

// Counts finished work units from any thread and forwards the fraction at most every `step`.
class ProgressCounter {
 public:
  ProgressCounter(ProgressSink& sink, long long total, double step = 0.01)
      : sink_(sink), total_(total > 0 ? total : 1), step_(step) {}
  void add(long long done) {
    const long long now = done_.fetch_add(done, std::memory_order_relaxed) + done;
    const double fraction = static_cast<double>(now) / static_cast<double>(total_);
    double last = last_.load(std::memory_order_relaxed);
    if (fraction - last >= step_ || now >= total_) {
      if (last_.compare_exchange_strong(last, fraction)) sink_.progress(fraction > 1 ? 1.0 : fraction);
    }
  }

 private:
  ProgressSink& sink_;
  long long total_;
  double step_;
  std::atomic<long long> done_{0};
  std::atomic<double> last_{0.0};
};

}  // namespace cablecell::compute
