// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file allocator_tuning.hpp
/// Process-wide malloc settings for ResetLab's allocation pattern.

namespace resetlab::app {

/// Keeps freed memory in the process instead of returning it to the kernel at once.
///
/// Every recompute allocates the simulation records afresh: five 20 kHz signals of a 1 s run are
/// 160 kB each, above glibc's default mmap threshold, and freeing them trims the heap. So each
/// allocation came back as fresh pages, faulted in and zeroed by the kernel. That made up about
/// 80 % of a closed-loop run (a noise run took 3.6 ms instead of 0.3 ms). With mmap kept for
/// blocks above 64 MB and trimming above 256 MB, the pages are reused. The resident set stays at
/// its high-water mark, a few tens of MB here. Does nothing outside glibc.
void keepFreedMemoryInProcess();

}  // namespace resetlab::app
