// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file tuning.hpp
/// The loop-shaping rules of the paper (§V.A) for the PID baseline and Reset PID controllers A
/// and B, on a model or on measured data (plant_response.hpp). Frequencies in rad/s, phases in
/// degrees where the name says `Deg`.
#include <optional>

#include "resetlab/reset/controller.hpp"
#include "resetlab/plant/plant_response.hpp"

namespace resetlab {

/// The frequency ratios of the paper's tuning rules (design parameters, not constants).
struct TuningRatios {
  double integrator = 10.0;  ///< ω_c / ω_i
  double derivative = 5.0;   ///< ω_c / ω_d (Reset PID only)
  double lowPass = 7.0;      ///< ω_l / ω_c

  bool operator==(const TuningRatios&) const = default;
};

/// The phase of P(jω) in degrees, continuous from low frequency (PlantResponse::continuousPhase:
/// the plant phase of the tuning rules).
double continuousPhaseDeg(const PlantResponse& plant, double omega);

/// PID tuning, DESIGN §3.5: ω_i = ω_c/ratio, ω_l = ratio·ω_c, the lead centred on ω_c with
/// ω_d = ω_c/a, ω_t = aω_c, a = √((1 + sin φ)/(1 − sin φ)), φ the lead needed for the phase margin
/// after the plant, lag and low-pass phases at ω_c; Kp makes |L(jω_c)| = 1.
/// Throws DesignError when φ ∉ (0°, 90°).
struct PidTuning {
  PidParameters parameters;
  double leadPhaseDeg = 0.0;  ///< φ
  double leadRatio = 0.0;     ///< a
};
PidTuning tunePid(const PlantResponse& plant, double crossover, double phaseMarginDeg,
                  const TuningRatios& ratios = {});

/// Reset PID tuning at crossover ω_c. With `gamma` empty, γ ∈ (−1, 1) is solved so that
/// ∠L_DF(jω_c) = −180° + PM (throws DesignError if no γ in the range reaches it); with a fixed γ the
/// phase margin is whatever results. Kp makes |L_DF(jω_c)| = 1.
struct ResetPidTuning {
  ResetPidParameters parameters;
  double phaseAtCrossoverDeg = 0.0;  ///< ∠L_DF(jω_c)
};
ResetPidTuning tuneResetPid(const PlantResponse& plant, double crossover, double phaseMarginDeg,
                            std::optional<double> gamma, double alpha,
                            const TuningRatios& ratios = {});

/// The paper's theoretical rule for Controller B: starting from a tuned Reset PID, raise Kp until
/// its controller gain at the high-frequency probe ω_hf equals the reference (PID) controller's.
ResetPidParameters matchHighFrequencyGain(const ResetPidParameters& reset, const Controller& reference,
                                          double highFrequencyProbe);

/// The DF phase range ∠L_DF(jω_c) a Reset PID can reach for γ ∈ [γ_lo, γ_hi] (degrees), used to
/// explain an unreachable phase margin.
struct PhaseRange {
  double minDeg = 0.0;
  double maxDeg = 0.0;
};
PhaseRange resetPidPhaseRange(const PlantResponse& plant, double crossover, double alpha,
                              const TuningRatios& ratios);

}  // namespace resetlab
