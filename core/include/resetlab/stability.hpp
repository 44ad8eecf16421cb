// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file stability.hpp
/// Stability of a reset control loop, DESIGN §3.7: the base linear closed loop (γ = 1) and the H_β
/// condition (Beker, Hollot, Chait, Han 2004) for one reset state.
///
/// Closed loop, derived from the interconnection (r = 0, e = −y), with x = [x_r; x_nrp] where x_nrp
/// are the states of Σ_nr in series with the plant, (A_nrp, B_nrp, C_nrp, 0):
///   A_cl = [ A_R − B_R D_nrp C_nrp ... ] (see stability.cpp), B₀ = [I; 0], C₀ = [P_ρ, β C_nrp].
/// H_β(s) = C₀ (sI − A_cl)⁻¹ B₀ = H₀(s) + β H₁(s) with P_ρ = 1. H_β is strictly positive real iff
/// A_cl is Hurwitz, Re H_β(jω) > 0 for all ω ≥ 0 and lim ω² Re H_β(jω) > 0; each ω gives the
/// half-line f₀(ω) + β f₁(ω) > 0, and the certified β set is their intersection.
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "resetlab/controller.hpp"

namespace resetlab {

enum class HBetaVerdict { Certified, NotCertified, NotChecked };

const char* toString(HBetaVerdict v);  ///< "certified" | "not certified" | "not checked"

struct StabilityReport {
  bool baseLinearStable = false;                     ///< base linear closed loop Hurwitz
  std::vector<std::complex<double>> rightmostPoles;  ///< of the base linear closed loop, rad/s
  HBetaVerdict hBeta = HBetaVerdict::NotChecked;
  std::optional<std::pair<double, double>> betaInterval;  ///< open interval (lo, hi) when certified
  std::string reason;  ///< one sentence for the user: why certified / not / not checked
};

/// The closed-loop matrices used by the H_β test.
struct HBetaSystem {
  Eigen::MatrixXd aCl;   ///< base linear closed-loop A matrix
  Eigen::MatrixXd b0;    ///< [I_{n_r}; 0]
  Eigen::MatrixXd c0;    ///< [P_ρ = 1, 0]: the H₀ output
  Eigen::MatrixXd c1;    ///< [0, C_nrp]: the H₁ output (multiplied by β)
};
HBetaSystem hBetaSystem(const ResetElement& reset, const StateSpace& linearAndPlant);

/// Full report for a controller on a plant (plant strictly proper).
StabilityReport analyseStability(const Controller& controller, const TransferFunction& plant);
/// The H_β test alone on a prepared system.
StabilityReport hBetaTest(const HBetaSystem& system);

}  // namespace resetlab
