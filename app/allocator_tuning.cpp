// SPDX-License-Identifier: GPL-3.0-or-later
#include "allocator_tuning.hpp"

#include <cstddef>  // any C library header defines __GLIBC__ on glibc: the test below needs it

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace resetlab::app {

void keepFreedMemoryInProcess() {
#if defined(__GLIBC__)
  // Fixed values also turn off glibc's dynamic threshold, which only rises after an mmap'ed block
  // is freed. It is per process, and so it did not help the worker threads' arenas.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

}  // namespace resetlab::app
