// SPDX-License-Identifier: GPL-3.0-or-later
/// @file element_model.cpp
/// Which kernel runs a loop: its element's, or the kernels instantiated here for the chain
/// without R (a linear controller).
#include "resetlab/simulation/element_model.hpp"

namespace resetlab::detail {

std::unique_ptr<LoopKernel> makeKernel(const DiscreteLoop& loop) {
  if (loop.controller.element) return loop.controller.element->loopKernel(loop);
  return makeLoopKernel(loop, NoElement{});
}

}  // namespace resetlab::detail
