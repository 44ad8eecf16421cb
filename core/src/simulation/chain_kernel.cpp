// SPDX-License-Identifier: GPL-3.0-or-later
/// @file chain_kernel.cpp
/// The chain kernel's linear blocks (chain_kernel.hpp).
#include "resetlab/simulation/chain_kernel.hpp"

namespace resetlab::detail {

LinearBlockState::LinearBlockState(DiscreteLinearBlock b)
    : block(std::move(b)), x(Eigen::VectorXd::Zero(block.order())), t(x) {}

}  // namespace resetlab::detail
