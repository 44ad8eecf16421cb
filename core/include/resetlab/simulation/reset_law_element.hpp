// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file reset_law_element.hpp
/// The reset element of DESIGN §3.1 with its reset law (§3.18): the HybridElement of the ZOH flow
/// and the A_ρ jump of zero_crossing_reset.hpp with the trigger of reset_law_trigger.hpp. The
/// plain zero crossing stays the element of zero_crossing_reset.hpp, so that a design without a
/// law runs the very code it ran before.
#include <memory>

#include "resetlab/reset/reset_element.hpp"
#include "resetlab/reset/reset_law.hpp"
#include "resetlab/simulation/hybrid_element.hpp"
#include "resetlab/simulation/linear_flow.hpp"
#include "resetlab/simulation/reset_law_trigger.hpp"
#include "resetlab/simulation/sampled_element.hpp"

namespace resetlab {

template <int N>
using ResetLawReset = HybridElement<LinearFlow<N>, ResetLawTrigger, MatrixJump<N>>;

/// R sampled at f_s with `law`: zeroCrossingReset(element, f_s) for the zero crossing, else the
/// element of the file comment. Throws InputError as zeroCrossingReset, and for a law with δ or Δ
/// not finite and ≥ 0.
std::shared_ptr<const SampledElement> sampledResetElement(const ResetElement& element, const ResetLaw& law,
                                                          double samplingHz);

}  // namespace resetlab
