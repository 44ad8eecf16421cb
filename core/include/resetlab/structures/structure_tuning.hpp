// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file structure_tuning.hpp
/// Tuning rules for the structures of structures.hpp and for the chain with a shaping filter, in
/// the spirit of the paper's (DESIGN §3.5, tuning.hpp): Kp always makes |L_DF(jω_c)| = 1; the
/// phase at ω_c comes from the structure's own parameter — the PID's linear lead (cglp, clegg,
/// pci), the CgLp's γ for a phase target, or γ for the phase margin where the structure has one
/// γ (reset_pid, and the general chain with A_ρ = γI). Frequencies in rad/s, phases in degrees
/// where the name says `Deg`.
#include <functional>
#include <optional>
#include <string>

#include "resetlab/structures/structures.hpp"
#include "resetlab/structures/tuning.hpp"

namespace resetlab {

/// γ ∈ (−1, 1) at which phaseDeg(γ) = targetDeg, for a phase continuous in γ: the largest such γ
/// (the least reset) found on a scan of 64 values, refined by bisection. Throws DesignError,
/// starting with `what`, with the range the scan reached if no γ reaches the target.
double solveGamma(const std::function<double(double gamma)>& phaseDeg, double targetDeg, const std::string& what);

/// The factor k that makes |k·C_DF(jω_c)·P(jω_c)| = 1. Throws DesignError if the loop is 0 or
/// not finite there.
double crossoverGain(const Controller& c, const PlantResponse& plant, double crossover);
/// The controller with C_pos multiplied by k.
Controller withGain(Controller c, double k);
/// The paper's rule for Controller B for any chain: the factor |C_ref(jω_hf)|/|C(jω_hf)| that
/// gives `own` the high-frequency DF gain of `reference`.
double highFrequencyGainFactor(const Controller& own, const Controller& reference, double highFrequencyProbe);

/// The Reset PID rule of tuneResetPid for any placement and shaping filter (γ solved on the DF
/// of the chain, with C_s in the trigger; Kp for the crossover). Without a shaping filter the
/// DF does not depend on the placement and this is tuneResetPid, placement aside.
ResetPidTuning tuneResetPid(const PlantResponse& plant, double crossover, double phaseMarginDeg,
                            std::optional<double> gamma, double alpha, const TuningRatios& ratios,
                            ResetPlacement placement, const std::optional<TransferFunction>& shaping);

/// The CgLp of a cglp controller, relative to ω_c.
struct CglpRule {
  double phaseDeg = 20.0;       ///< the CgLp's DF phase at ω_c that γ is solved for
  std::optional<double> gamma;  ///< a fixed γ instead (its phase is then what results)
  double alpha = 0.7;           ///< α: the GFORE's corner is αω_r
  double resetRatio = 5.0;      ///< ω_c/ω_r
  double tamingRatio = 10.0;    ///< ω_t/ω_c of the CgLp's lead
};

struct CglpPidTuning {
  CglpPidParameters parameters;
  double cglpPhaseDeg = 0.0;  ///< the CgLp's DF phase at ω_c
  double leadPhaseDeg = 0.0;  ///< φ of the PID's linear lead
};

/// PID + CgLp (kind cglp) at ω_c: the CgLp with ω_r = ω_c/resetRatio, αω_r, ω_t = tamingRatio·ω_c
/// and γ fixed or solved for rule.phaseDeg; the PID's ω_i = ω_c/ratio, ω_l = ratio·ω_c and a
/// lead centred on ω_c for the rest of the phase margin,
///   φ = −180° + PM − (∠P + ∠(1 + ω_i/s) + ∠LPF + ∠C_L,DF)  at ω_c,
/// a = √((1 + sin φ)/(1 − sin φ)); Kp for |L_DF(jω_c)| = 1. Throws DesignError if φ ∉ (0°, 90°)
/// or no γ gives the CgLp's phase.
CglpPidTuning tuneCglpPid(const PlantResponse& plant, double crossover, double phaseMarginDeg,
                          const TuningRatios& ratios, const CglpRule& rule,
                          const std::optional<TransferFunction>& shaping = {});

/// The series PID of eq. pid1 around a block B whose DF at ω_c is known (C = PID · B; B a chain of
/// controller.hpp, e.g. a CgLp): ω_i = ω_c/ratio, ω_l = ratio·ω_c, a lead centred on ω_c for the
/// rest of the phase margin,
///   φ = −180° + PM − (∠P + ∠(1 + ω_i/s) + ∠LPF + ∠B_DF)  at ω_c,
/// a = √((1 + sin φ)/(1 − sin φ)), and Kp for |PID · B_DF · P| = 1 at ω_c. Throws DesignError,
/// naming `what`, if φ ∉ (0°, 90°) or the loop is 0 there.
PidParameters tunePidAround(const PlantResponse& plant, double crossover, double phaseMarginDeg,
                            const TuningRatios& ratios, const Controller& block, const std::string& what);

/// The series PID of eq. pid1 whose integral action (1 + ω_i/s) is a nonlinear block: `make(pid)`
/// builds the chain from the PID's corners and Kp (e.g. Kp(1 + HIGS)·lead·LPF). ω_i = ω_c/ratio,
/// ω_l = ratio·ω_c, a lead centred on ω_c for the rest of the phase margin,
///   φ = −180° + PM − (∠P + ∠C_DF with the lead left out)  at ω_c,
/// and Kp for |L_DF(jω_c)| = 1. Throws DesignError, naming `what`, if φ ∉ (0°, 90°).
PidParameters tunePidWithIntegralBlock(const PlantResponse& plant, double crossover, double phaseMarginDeg,
                                       const TuningRatios& ratios,
                                       const std::function<Controller(const PidParameters&)>& make,
                                       const std::string& what);

/// PID with a Clegg integrator (kind clegg) or a PCI (kind pci): the PID rule of tunePid with the
/// DF phase of (1 + ω_i·I_R) in place of the lag's, Kp for |L_DF(jω_c)| = 1. Throws DesignError
/// if the lead needed is not in (0°, 90°).
CleggPidParameters tuneCleggPid(const PlantResponse& plant, double crossover, double phaseMarginDeg,
                                const TuningRatios& ratios, double gamma,
                                const std::optional<TransferFunction>& shaping = {});
PciPidParameters tunePciPid(const PlantResponse& plant, double crossover, double phaseMarginDeg,
                            const TuningRatios& ratios, double p, const std::optional<TransferFunction>& shaping = {});

/// The general chain (kind reset). `blocks` holds C_pre, R, C_par, C_pos and C_s. With
/// `gammaForAll`, A_ρ = γI: a given γ, or (empty) γ solved so that ∠L_DF(jω_c) = −180° + PM, the
/// phase continued in γ from the base linear loop (γ = 1), itself unwrapped along a log grid from
/// 10⁻⁴ω_c; without it R keeps its A_ρ. Then C_pos is scaled by `kp`, or (empty) by the gain that
/// makes |L_DF(jω_c)| = 1.
struct ResetChainTuning {
  Controller controller;
  std::optional<double> gamma;  ///< when A_ρ = γI
  double kp = 1.0;              ///< the factor applied to C_pos
};
ResetChainTuning tuneResetChain(const Controller& blocks, const PlantResponse& plant, double crossover,
                                double phaseMarginDeg, bool gammaForAll, std::optional<double> gamma,
                                std::optional<double> kp);

}  // namespace resetlab
