// SPDX-License-Identifier: GPL-3.0-or-later
#include "parallel_for.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

namespace cablecell::compute {
namespace {

TEST(ParallelFor, VisitsEveryIndexOnceForAnyThreadCount) {
  for (const std::size_t threads : {std::size_t{1}, std::size_t{2}, std::size_t{4}}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    std::vector<std::atomic<int>> visits(1000);
    detail::parallel_for_index(visits.size(), [&](std::size_t i) { visits[i].fetch_add(1); });
    for (std::size_t i = 0; i < visits.size(); ++i) ASSERT_EQ(visits[i].load(), 1) << i << ", " << threads;
  }
  int calls = 0;
  detail::parallel_for_index(0, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ParallelFor, ABodysExceptionReachesTheCaller) {
  std::atomic<int> started{0};
  EXPECT_THROW(detail::parallel_for_index(100,
                                          [&](std::size_t i) {
                                            started.fetch_add(1);
                                            if (i == 37) throw std::runtime_error("pose 37");
                                          }),
               std::runtime_error);
  EXPECT_GE(started.load(), 1);
}

#ifdef CABLECELL_STD_THREADS
// The ThreadSanitizer stage is only worth its time if it reports a race in a loop body: an
// unsynchronised counter shared by the bodies must stop the process with TSan's report.
TEST(ParallelForDeathTest, ThreadSanitizerReportsARaceInALoopBody) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
        // The first two bodies wait for each other (bounded), so that two threads are inside
        // bodies at once whatever the start-up latency; then both write the counter.
        std::atomic<int> arrived{0};
        long shared = 0;
        detail::parallel_for_index(2000, [&](std::size_t i) {
          if (i < 2) {
            ++arrived;
            for (int spin = 0; spin < 1'000'000 && arrived.load() < 2; ++spin) std::this_thread::yield();
          }
          shared = shared + 1;
        });
        std::exit(shared > 0 ? 0 : 1);
      },
      ::testing::ExitedWithCode(66), "ThreadSanitizer: data race");
}
#endif

}  // namespace
}  // namespace cablecell::compute
