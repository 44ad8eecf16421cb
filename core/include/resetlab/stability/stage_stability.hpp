// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file stage_stability.hpp
/// Stability of a controller on the design's stage, whichever form the stage has (DESIGN §3.7,
/// §3.12): on a model without delay the state-space verdicts (stability.hpp); on measured data, or
/// on a model with a delay (which no finite state space holds), the verdicts from the frequency
/// response (frf_stability.hpp): the Nyquist test of the base linear loop and the FRF form of the
/// H_β test for one reset state. On a parametric stage the two agree (tested).
#include "resetlab/reset/controller.hpp"
#include "resetlab/plant/plant_response.hpp"
#include "resetlab/stability/stability.hpp"

namespace resetlab {

/// The frequencies the FRF verdicts are taken at: the data's own points for a measured stage, a
/// dense log grid (0.01 Hz to 100 kHz, fine enough for the delay's phase) for a model.
std::vector<double> stabilityGrid(const PlantResponse& plant);

/// The stability report of `controller` on `plant`.
StabilityReport analyseStability(const Controller& controller, const PlantResponse& plant);

}  // namespace resetlab
