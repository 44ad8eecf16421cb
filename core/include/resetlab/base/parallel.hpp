// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file parallel.hpp
/// The one parallel loop of ResetLab. Every parallel computation of the program (the time-domain
/// runs, the identification sweep, the design landscape, the report's images) goes through
/// parallelFor, which runs on oneTBB's work-stealing scheduler in one task arena:
///  - the thread count comes from one policy, parallelThreads();
///  - a loop inside a loop body shares the same threads, so nesting never runs more than
///    parallelThreads() bodies at once;
///  - a cancel flag stops the loop between bodies;
///  - an exception thrown by a body stops the loop and reaches the caller.
#include <atomic>
#include <cstddef>
#include <functional>

namespace resetlab {

/// The set-and-check flag that cancels long computations (set by the caller, read by the core).
using CancelFlag = std::atomic<bool>;

/// True if `cancel` is set (a null flag never is).
inline bool isCancelled(const CancelFlag* cancel) { return cancel && cancel->load(std::memory_order_relaxed); }

/// The number of threads parallel loops use, the caller's included: the environment variable
/// RESETLAB_THREADS when it holds a whole number from 1 to 256, otherwise the hardware
/// concurrency (at least 1). Read once, at the first parallel loop.
unsigned parallelThreads();

/// Runs body(i) for every i in [0, count), in parallel on parallelThreads() threads, and returns
/// when every started body has returned. Bodies must be independent (each writes only its own
/// results). Before each body the flag `cancel` is checked: once it is set no further body starts
/// and parallelFor returns normally (the caller sees the flag). If a body throws, no further body
/// starts and the first exception is rethrown here.
void parallelFor(std::size_t count, const std::function<void(std::size_t)>& body,
                 const CancelFlag* cancel = nullptr);

}  // namespace resetlab
