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

#include "resetlab/reset/controller.hpp"
#include "resetlab/stability/circle_criterion.hpp"

namespace resetlab {

/// Undecided: the LMI of h_beta_lmi.hpp could not be solved (the solver's status says why).
enum class HBetaVerdict { Certified, NotCertified, NotChecked, Undecided };

const char* toString(HBetaVerdict v);  ///< "certified" | "not certified" | "not checked" | "undecided"

/// The H_β LMI's result (h_beta_lmi.hpp, where the LMI and its margin are stated).
struct HBetaLmi {
  /// Certified, NotCertified (A_cl not Hurwitz, or the SDP's optimum t < 0) or Undecided (the
  /// solver did not converge, or its optimum is 0 to its tolerance).
  HBetaVerdict verdict = HBetaVerdict::NotChecked;
  std::optional<double> margin;  ///< t of h_beta_lmi.hpp (null when the SDP was not solved)
  /// β, P_ρ and P in the normalisation λ_max(P_ρ) = 1 (P_ρ = 1 for one reset state, the β-interval
  /// test's), in the states of the HBetaSystem (SI units). Empty unless certified.
  Eigen::VectorXd beta;
  Eigen::MatrixXd pRho;
  Eigen::MatrixXd p;
  std::string solverStatus;  ///< the SDP solver's termination, empty when it was not run
  std::string reason;        ///< one sentence for the user
};

struct StabilityReport;
/// The base linear loop's verdict: "stable" | "unstable" | "not checked".
const char* baseLinearVerdict(const StabilityReport& report);

struct StabilityReport {
  bool baseLinearStable = false;                     ///< base linear closed loop Hurwitz
  /// False when no test could decide (a measured loop with more integrators than the test from
  /// data covers): baseLinearStable is then false and says nothing; `reason` says why.
  bool baseLinearChecked = true;
  std::vector<std::complex<double>> rightmostPoles;  ///< of the base linear closed loop, rad/s
  HBetaVerdict hBeta = HBetaVerdict::NotChecked;
  std::optional<std::pair<double, double>> betaInterval;  ///< open interval (lo, hi) when certified
  std::string reason;  ///< one sentence for the user: why certified / not / not checked
  /// The circle criterion (circle_criterion.hpp) when R is a HIGS; empty otherwise.
  std::optional<CircleCriterionReport> circleCriterion;
  /// The multi-state H_β LMI (h_beta_lmi.hpp): its verdict is hBeta's for more than one reset
  /// state; for one it is run where the β-interval test certifies, to give the certificate P.
  std::optional<HBetaLmi> lmi;
};

/// The closed-loop matrices used by the H_β test.
struct HBetaSystem {
  Eigen::MatrixXd aCl;   ///< base linear closed-loop A matrix
  Eigen::MatrixXd b0;    ///< [I_{n_r}; 0]
  Eigen::MatrixXd c0;    ///< [P_ρ = 1, 0]: the H₀ output
  Eigen::MatrixXd c1;    ///< [0, C_nrp]: the H₁ output (multiplied by β)
  Eigen::MatrixXd aRho;  ///< A_ρ on the reset states (n_r × n_r), for the LMI's jump condition
};
HBetaSystem hBetaSystem(const ResetElement& reset, const StateSpace& linearAndPlant);

/// The H_β system of the chain of controller.hpp on a plant P (strictly proper), for an R with
/// reset states I (the rows of A_ρ that differ from I's; one for the β-interval test, any number for
/// the LMI of h_beta_lmi.hpp); a feed-through D_R of R counts as
/// part of C_par. Seen from R, the rest of the loop is the linear map from R's output u_r to R's
/// input v = −L_eff u_r,
///   L_eff = C_pre P C_pos/(1 + C_pre P C_pos C_par),
/// realised minimally as (A_n, B_n, C_n); the shaping filter (A_s, B_s, C_s, D_s) is driven by v, and R
/// resets when its output s = C_s x_s − D_s C_n x_n crosses zero. With x = [x_R; x_n; x_s]:
///   A_cl = [A_R, −B_R C_n, 0; B_n C_R, A_n, 0; 0, −B_s C_n, A_s],
///   B₀ = E_I,  C₀ = [P_ρ E_Iᵀ, 0, 0] + β[0, D_s C_n, −C_s]  (P_ρ = I here; aRho = A_ρ on I),
/// i.e. Beker's H_β with the reset surface s = 0 in place of e = 0: β multiplies −s, which is the
/// loop output C_n x_n when C_pre = C_s = 1 and C_par = 0 (the form of the overload above). The
/// non-reset states of R and the filter's states count with the linear ones (0 in P_ρ's row).
/// Throws InputError if R has no reset state or an A_ρ row that couples a reset
/// state to others, or for an improper block.
HBetaSystem hBetaSystem(const Controller& controller, const TransferFunction& plant);

/// Full report for a controller on a plant (plant strictly proper). The base linear verdict is
/// that of the input–output loop baseLinearTransferFunction(controller)·P (common poles and zeros
/// of the chain's blocks cancelled, as for a PCI, whose two integrators of the same signal give
/// its realisation a mode at s = 0 that no feedback moves). H_β: as above for one reset state
/// (the shaping filter included), with the LMI's certificate attached where it certifies; for more
/// reset states the LMI of h_beta_lmi.hpp decides ("undecided" when its solver fails). For a HIGS:
/// the base linear loop in integrator mode, H_β "not checked" (no reset) and the circle criterion.
StabilityReport analyseStability(const Controller& controller, const TransferFunction& plant);
/// The H_β test alone on a prepared system.
StabilityReport hBetaTest(const HBetaSystem& system);

}  // namespace resetlab
