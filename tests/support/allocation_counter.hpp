// SPDX-License-Identifier: GPL-3.0-or-later
// Counts heap allocations, to show that a hot path makes none: replaces the global operator new
// of the test program. Include it in exactly one file of a test program of its own (each test
// file is one), so that the replacement touches no other test.
#pragma once

#include <cstdlib>
#include <new>

namespace cablecell::testing {
inline thread_local bool counting_allocations = false;
inline thread_local long allocations = 0;

inline void* counted_allocation(std::size_t size) {
  if (counting_allocations) ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

// The allocations made by `body` on this thread.
template <typename Body>
long allocations_in(Body&& body) {
  allocations = 0;
  counting_allocations = true;
  body();
  counting_allocations = false;
  return allocations;
}
}  // namespace cablecell::testing

void* operator new(std::size_t size) { return cablecell::testing::counted_allocation(size); }
void* operator new[](std::size_t size) { return cablecell::testing::counted_allocation(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (cablecell::testing::counting_allocations) ++cablecell::testing::allocations;
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  if (cablecell::testing::counting_allocations) ++cablecell::testing::allocations;
  return std::malloc(size == 0 ? 1 : size);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
