// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file linear_block.hpp
/// A linear SISO block as a user writes it: a transfer function {"num", "den"} (coefficients
/// highest power first) or a state-space system {"A", "B", "C", "D"}.
#include <variant>

#include "resetlab/lti/state_space.hpp"
#include "resetlab/lti/transfer_function.hpp"

namespace resetlab {

using LinearBlock = std::variant<TransferFunction, StateSpace>;

/// The transfer function of a block (tf of a state-space one).
TransferFunction transferFunctionOf(const LinearBlock& block);

/// The block's state-space form (ss of a transfer function: its controllable canonical form).
StateSpace stateSpaceOf(const LinearBlock& block);

/// Its number of states.
int orderOf(const LinearBlock& block);

}  // namespace resetlab
