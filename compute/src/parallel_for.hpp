// SPDX-License-Identifier: GPL-3.0-or-later
// body(i) for every i in [0, n), in parallel, in any order; the first exception a body throws
// is rethrown once every started body has returned.
//
// oneTBB everywhere except in the ThreadSanitizer build (CABLECELL_STD_THREADS): Debian's libtbb
// is not built with TSan, so TSan cannot see its synchronisation and reports races in every loop,
// even on memory TBB recycles between tasks (uxlfoundation/oneTBB#358: a TSan-clean TBB needs TBB
// itself instrumented). There the same bodies run on std::threads, whose synchronisation TSan
// understands, so what it checks is our own sharing. The thread count follows
// tbb::global_control, as oneTBB's does.
#pragma once

#include <cstddef>

#ifdef CABLECELL_STD_THREADS
#include <tbb/global_control.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>
#else
#include <tbb/parallel_for.h>
#endif

namespace cablecell::compute::detail {

template <class Body>
void parallel_for_index(std::size_t n, const Body& body) {
#ifdef CABLECELL_STD_THREADS
  const std::size_t limit = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  const std::size_t cores = std::max<std::size_t>(std::thread::hardware_concurrency(), 2);
  const std::size_t workers = std::min({n, cores, std::max<std::size_t>(limit, 1)});
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto run = [&] {
    try {
      for (std::size_t i = next++; i < n; i = next++) body(i);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next = n;
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < workers; ++t) threads.emplace_back(run);
  run();
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
#else
  tbb::parallel_for(std::size_t{0}, n, body);
#endif
}

}  // namespace cablecell::compute::detail
