// SPDX-License-Identifier: GPL-3.0-or-later
/// @file parallel.cpp
/// parallelFor on oneTBB: one task arena sized by parallelThreads(), entered by every caller, so
/// that nested loops and loops started from several threads share the same workers.
#include "resetlab/base/parallel.hpp"

#include <cstdlib>
#include <string>
#include <thread>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/partitioner.h>
#include <oneapi/tbb/task_arena.h>
#include <oneapi/tbb/task_group.h>

namespace resetlab {

namespace {

unsigned threadsFromEnvironment() {
  if (const char* text = std::getenv("RESETLAB_THREADS"); text && *text) {
    char* end = nullptr;
    const long n = std::strtol(text, &end, 10);
    if (end && *end == '\0' && n >= 1 && n <= 256) return static_cast<unsigned>(n);
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

tbb::task_arena& arena() {
  static tbb::task_arena instance(static_cast<int>(parallelThreads()));
  return instance;
}

}  // namespace

unsigned parallelThreads() {
  static const unsigned threads = threadsFromEnvironment();
  return threads;
}

void parallelFor(std::size_t count, const std::function<void(std::size_t)>& body, const CancelFlag* cancel) {
  if (count == 0 || isCancelled(cancel)) return;
  if (count == 1 || parallelThreads() == 1) {
    for (std::size_t i = 0; i < count && !isCancelled(cancel); ++i) body(i);
    return;
  }
  arena().execute([&] {
    tbb::task_group_context context;
    // Grain 1 with the simple partitioner: every index is its own task, so long and short bodies
    // balance over the threads, and cancellation is checked before each one.
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, count, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t i = range.begin(); i != range.end(); ++i) {
            if (isCancelled(cancel)) {
              context.cancel_group_execution();
              return;
            }
            body(i);
          }
        },
        tbb::simple_partitioner(), context);
  });
}

}  // namespace resetlab
