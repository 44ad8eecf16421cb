// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The discretisation of the sampled loop of simulation.hpp, inside the core: the controller's
// blocks (what the loop and an exported controller run) and the loop around the plant. The
// kernels that run it are in series_kernel.hpp and chain_kernel.hpp, instantiated for each
// element type (element_model.hpp, whose makeKernel picks one).
#include "resetlab/lti/transfer_function.hpp"
#include "resetlab/plant/plant.hpp"
#include "resetlab/reset/controller.hpp"
#include "resetlab/simulation/discrete_controller.hpp"
#include "resetlab/simulation/loop_kernel.hpp"

namespace resetlab::detail {

/// Tustin image of a proper transfer function. Throws InputError if it is improper.
DiscreteLinearBlock tustinBlock(const TransferFunction& g, double sampleTime);

/// Throws InputError unless f_s is finite and > 0.
void requireSampling(double samplingHz);

/// Discretises the loop of `controller` on `plant` with its delay (s) (simulation.hpp's file
/// comment). Throws InputError as simulateClosedLoop.
DiscreteLoop discretise(const Controller& controller, const StageDynamics& plant, double plantDelay,
                        double samplingHz);
/// The same around a controller already in discrete time. Throws InputError for inconsistent
/// blocks, f_s not finite and > 0, and as above for the plant.
DiscreteLoop discretise(const DiscreteController& controller, const StageDynamics& plant, double plantDelay);

}  // namespace resetlab::detail
