// SPDX-License-Identifier: GPL-3.0-or-later
// The one parallel loop: every index once, exceptions at the caller, cancellation, and nested
// loops that never run more bodies at once than parallelThreads().
#include "resetlab/base/parallel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace resetlab {
namespace {

TEST(ParallelFor, RunsEveryIndexOnce) {
  std::vector<std::atomic<int>> hits(1000);
  parallelFor(hits.size(), [&](std::size_t i) { hits[i].fetch_add(1); });
  for (std::size_t i = 0; i < hits.size(); ++i) EXPECT_EQ(hits[i].load(), 1) << i;
  parallelFor(0, [](std::size_t) { FAIL() << "no index to run"; });
}

TEST(ParallelFor, AnExceptionInABodyReachesTheCaller) {
  std::atomic<int> ran{0};
  try {
    parallelFor(200, [&](std::size_t i) {
      ran.fetch_add(1);
      if (i == 17) throw std::runtime_error("body 17 failed");
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    });
    FAIL() << "the exception did not reach the caller";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "body 17 failed");
  }
  EXPECT_LT(ran.load(), 200);  // the loop stopped starting bodies
}

TEST(ParallelFor, ACancelledLoopStartsNoFurtherBody) {
  CancelFlag cancel{false};
  std::atomic<int> ran{0};
  parallelFor(
      10000,
      [&](std::size_t i) {
        ran.fetch_add(1);
        if (i == 3) cancel = true;
        std::this_thread::sleep_for(std::chrono::microseconds(100));
      },
      &cancel);
  EXPECT_LT(ran.load(), 10000);
  CancelFlag set{true};
  parallelFor(10, [](std::size_t) { FAIL() << "cancelled before it started"; }, &set);
}

// Loops inside loop bodies share the threads: at no time do more bodies run than there are
// threads.
TEST(ParallelFor, NestedLoopsDoNotOversubscribe) {
  std::atomic<int> running{0}, most{0};
  const auto body = [&] {
    const int now = running.fetch_add(1) + 1;
    int seen = most.load();
    while (now > seen && !most.compare_exchange_weak(seen, now)) {
    }
    std::this_thread::sleep_for(std::chrono::microseconds(300));
    running.fetch_sub(1);
  };
  parallelFor(8, [&](std::size_t) { parallelFor(8, [&](std::size_t) { body(); }); });
  EXPECT_GE(most.load(), 1);
  EXPECT_LE(most.load(), static_cast<int>(parallelThreads()));
}

TEST(ParallelFor, ThreadCountIsAtLeastOne) { EXPECT_GE(parallelThreads(), 1u); }

}  // namespace
}  // namespace resetlab
