// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file feedforward.hpp
/// Feedforward force from a sampled reference (DESIGN §3.9), added to the controller output:
///  - none:          F_k = 0;
///  - acceleration:  F_k = m̂ a_k (the paper's "second-order" feedforward, the default);
///  - inverse:       F_k = m̂ a_k + ĉ v_k + k̂ x_k (the inverse of the stage model),
/// where the model is the stage times the mismatch factor μ: m̂ = μm, ĉ = μc, k̂ = μk.
/// SI units: x in m, v in m/s, a in m/s², F in N.
#include <vector>

#include "resetlab/design/design.hpp"
#include "resetlab/plant/plant.hpp"
#include "resetlab/simulation/trajectory.hpp"

namespace resetlab {

/// The feedforward force at every sample of `reference` (same length as its position).
/// Throws InputError if the mismatch factor is not finite and ≥ 0 (key
/// scenario.feedforward.mismatch), the plant is invalid, or the velocity / acceleration vectors the
/// chosen kind needs are not as long as the position.
std::vector<double> feedforwardForce(const SampledTrajectory& reference, const MassSpringDamper& plant,
                                     const FeedforwardSpec& spec);

}  // namespace resetlab
