// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file controller_responses.hpp
/// The frequency responses the design figures draw for one controller, on log-spaced grids over
/// the figures' range, from the describing function (continuous time, as in the paper):
///  - the open loop L_DF(jω) = C_DF(jω)·P(jω), S_DF = 1/(1 + L_DF) and T_DF = L_DF/(1 + L_DF);
///  - the controller's lead (paper Fig. 6), the block its structure names (ControllerResult::lead):
///    a block with the reset element as a DF, the same block without reset (A_ρ = I) and its third
///    harmonic — the Reset PID's Σ_r·(1 + s/ω_d), the CgLp of a cglp, the [R ∥ C_par] block of a
///    general chain, each with its shaping filter in the trigger — or a linear lead, such as the
///    PID's (s/ω_d + 1)/(s/ω_t + 1).
/// runStudy computes them (StudyRequest::responses) and shares them between results while the
/// controller's tuning, the stage and f_s stay the same.
#include <vector>

#include "resetlab/study/study.hpp"

namespace resetlab {

/// Points of the loop grid (L, S, T) and of the lead grid.
inline constexpr int kLoopResponsePoints = 700;
inline constexpr int kLeadResponsePoints = 600;

/// The figures' frequency range: 1 Hz to min(10 kHz, f_s/2) (for a measured stage, inside its data).
double responseStartHz();
double responseStopHz(const Design& design);

struct ControllerResponses {
  std::vector<double> loopOmega;       ///< rad/s
  std::vector<Complex> loop;           ///< L_DF(jω)
  std::vector<Complex> sensitivity;    ///< S_DF(jω)
  std::vector<Complex> complementary;  ///< T_DF(jω)
  std::vector<double> leadOmega;       ///< rad/s
  std::vector<Complex> lead;           ///< the reset lead's DF, or the linear lead
  std::vector<Complex> leadWithoutReset;   ///< reset leads only: the lead at γ = 1 (A_ρ = I)
  std::vector<Complex> leadThirdHarmonic;  ///< reset leads only: H₃ of the lead at ω
};

/// The responses of `controller` (which must be ok()) on the design's stage. Throws DesignError
/// for a controller that could not be tuned.
ControllerResponses controllerResponses(const ControllerResult& controller, const Design& design,
                                        const PlantResponse& plant);

/// The figures' range inside the frequencies the stage is known at (rad/s).
std::pair<double, double> responseRange(const Design& design, const PlantResponse& plant);

}  // namespace resetlab
