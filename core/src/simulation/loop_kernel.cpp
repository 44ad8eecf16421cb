// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/simulation/loop_kernel.hpp"

namespace resetlab::detail {

void LoopKernel::restart() {
  k = 0;
  diverged = false;
  divergenceTime.reset();
  resets = 0;
  rig.rest();
  zeroStates();
}

void LoopKernel::markDiverged() {
  diverged = true;
  divergenceTime = static_cast<double>(k) / samplingHz;
}

}  // namespace resetlab::detail
