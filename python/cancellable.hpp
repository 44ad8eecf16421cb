// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file cancellable.hpp
/// Long work from Python: run off the interpreter's lock, so that other Python threads go on, and
/// stopped by Ctrl-C. The work runs on a thread of its own while the calling thread waits without
/// the GIL, waking every 20 ms to let Python handle signals (KeyboardInterrupt) and report
/// progress; on an exception there the work is cancelled through its flag, awaited, and the
/// exception raised.
#include <atomic>
#include <functional>

#include <pybind11/pybind11.h>

#include "resetlab/base/parallel.hpp"

namespace resetlab::python {

/// What the work reports: `finished` of `total` steps (total 0: unknown yet).
struct Progress {
  std::atomic<int> finished{0};
  std::atomic<int> total{0};
};

/// Runs `work(cancel, progress)`, calling `callback(finished, total)` (a Python callable, or None)
/// on the calling thread as the progress changes. Rethrows what the work threw.
void runCancellable(const std::function<void(const CancelFlag*, Progress&)>& work, const pybind11::object& callback);

}  // namespace resetlab::python
