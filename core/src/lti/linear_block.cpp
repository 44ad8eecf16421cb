// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/lti/linear_block.hpp"

namespace resetlab {

TransferFunction transferFunctionOf(const LinearBlock& block) {
  if (const TransferFunction* g = std::get_if<TransferFunction>(&block)) return *g;
  return tf(std::get<StateSpace>(block));
}

StateSpace stateSpaceOf(const LinearBlock& block) {
  if (const StateSpace* s = std::get_if<StateSpace>(&block)) return *s;
  return ss(std::get<TransferFunction>(block));
}

int orderOf(const LinearBlock& block) {
  if (const StateSpace* s = std::get_if<StateSpace>(&block)) return s->order();
  return std::get<TransferFunction>(block).order();
}

}  // namespace resetlab
