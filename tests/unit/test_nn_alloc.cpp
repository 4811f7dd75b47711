// No heap allocation in a steady-state training step: this test binary replaces malloc and
// friends (glibc lets a program interpose them) with counting versions, runs the benchmark's TD3
// update (forward, backward, input-only backward, losses, Adam, Polyak) a few times to size the
// buffers, then counts allocations over further steps. Built only without sanitizers (they own malloc).
#include <doctest/doctest.h>

#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <vector>

#include "nn/backend.hpp"
#include "td3_step.hpp"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}

namespace {
std::atomic<long> g_allocations{0};
std::atomic<std::size_t> g_largest{0};  // the largest block asked for while counting
std::atomic<bool> g_counting{false};
void count(std::size_t n = 0) {
  if (!g_counting.load(std::memory_order_relaxed)) return;
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (n > g_largest.load(std::memory_order_relaxed)) g_largest.store(n, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  count(n);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  count(n * size);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  count(n);
  return __libc_realloc(p, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
  count(n);
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  count(n);
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  count(n);
  *out = __libc_memalign(alignment, n);
  return *out ? 0 : 12;  // ENOMEM
}
}

namespace {
// Allocations (and the largest block) over `steps` steady-state steps of `step`.
std::pair<long, std::size_t> allocations(rl::bench::Td3Step& step, int steps) {
  g_allocations = 0;
  g_largest = 0;
  g_counting = true;
  for (int i = 0; i < steps; ++i) step.run();
  g_counting = false;
  return {g_allocations.load(), g_largest.load()};
}
}  // namespace

TEST_CASE("nn: on oneDNN, a steady-state TD3 step allocates only oneDNN's small per-call blocks") {
  // Our side allocates nothing: each shape's primitive, its memory objects and its scratchpad are
  // made once, on the first product of that shape, and products run through oneDNN's C API with a
  // fixed argument array. oneDNN 2.6 itself builds an execution context (a hash map of the
  // arguments) on the heap inside every dnnl_primitive_execute: a few blocks of about 100 bytes
  // per product, which glibc serves from its per-thread cache. This test pins that down: the same
  // count in every window of steps (nothing grows) and no block large enough to touch new pages.
  rl::nn::set_backend(rl::nn::Backend::kOnednn);
  rl::bench::Td3Step step(17, 6, {256, 256}, 256, 1);
  for (int i = 0; i < 4; ++i) step.run();  // buffers reach their size, oneDNN builds its primitives
  const auto [first, largest] = allocations(step, 10);
  const auto [second, largest2] = allocations(step, 10);
  rl::nn::set_backend(rl::nn::Backend::kEigen);
  MESSAGE("oneDNN, 10 steps: " << first << " allocations, the largest " << largest << " bytes");
  CHECK(first == second);
  CHECK(std::max(largest, largest2) <= 256);
}

TEST_CASE("nn: a steady-state TD3 training step makes no heap allocation") {
  // The very step bench_td3_update times (tools/bench/td3_step.cpp), HalfCheetah sizes, including
  // the actor update and the Polyak updates of every second step.
  rl::bench::Td3Step step(17, 6, {256, 256}, 256, 1);

  // The counter itself works: a vector's allocation is seen.
  g_allocations = 0;
  g_counting = true;
  { std::vector<float> probe(1000, 1.0f); }
  g_counting = false;
  REQUIRE(g_allocations.load() >= 1);

  for (int i = 0; i < 4; ++i) step.run();  // buffers reach their size
  CHECK(allocations(step, 10).first == 0);
}
