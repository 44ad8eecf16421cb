// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file stage_stability.hpp
/// Stability of a controller on the design's stage, whichever form the stage has (DESIGN §3.7,
/// §3.12): on a model without delay the state-space verdicts (stability.hpp); on measured data, or
/// on a model with a delay (which no finite state space holds), the verdicts from the frequency
/// response (frf_stability.hpp): the Nyquist test of the base linear loop and the FRF form of the
/// H_β test for one reset state. On a parametric stage the two agree (tested). An element with
/// more than one reset state needs the LMI (h_beta_lmi.hpp), which needs a state space: it runs on
/// the stage the sampled loop simulates (for data, its full-order model, DESIGN §3.17), with the
/// delay as its Padé approximant of order kCertificatePadeOrder (pade.hpp).
#include "resetlab/plant/plant.hpp"
#include "resetlab/plant/plant_response.hpp"
#include "resetlab/reset/controller.hpp"
#include "resetlab/stability/stability.hpp"

namespace resetlab {

/// The frequencies the FRF verdicts are taken at: the data's own points for a measured stage, a
/// dense log grid (0.01 Hz to 100 kHz, fine enough for the delay's phase) for a model.
std::vector<double> stabilityGrid(const PlantResponse& plant);

/// The order of the Padé approximant of the delay in the state-space certificates of a stage
/// with a delay: its phase within 0.1° of −ωτ up to ωτ = 2 (3.2 kHz for a 0.1 ms delay, well past
/// the crossover of any loop a 20 kHz controller realises), and all-pass beyond.
inline constexpr int kCertificatePadeOrder = 3;

/// The stability report of `controller` on `plant`; `simulated` (may be null) is the model the
/// sampled loop runs, for the LMI where the verdicts from the frequency response do not reach.
StabilityReport analyseStability(const Controller& controller, const PlantResponse& plant,
                                 const SimulatedStage* simulated = nullptr);

}  // namespace resetlab
