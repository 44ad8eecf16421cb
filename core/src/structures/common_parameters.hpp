// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What several structures share (internal to the structures): the parameter descriptors of the
// loop targets every tuning rule meets, the ratios of the paper's PID rules, γ and α (each
// structure lists the ones it has, in its own order, next to its own), and the tuned values of a
// PID's corners.
#include <string>

#include "resetlab/structures/parameters.hpp"
#include "resetlab/structures/structure.hpp"
#include "resetlab/structures/tuning.hpp"

namespace resetlab::detail {

/// f_c (crossover_hz, the spec's field): every structure's Kp makes |L_DF(j2πf_c)| = 1.
ParameterDescriptor crossoverParameter();
/// The target phase margin (phase_margin_deg, the spec's field), with what it is met by.
ParameterDescriptor phaseMarginParameter(const std::string& metBy);
/// ω_c/ω_i, ω_l/ω_c and ω_c/ω_d of the paper's rules (TuningRatios' defaults).
ParameterDescriptor integratorRatioParameter();
ParameterDescriptor lowPassRatioParameter();
ParameterDescriptor derivativeRatioParameter(const std::string& description);
/// α, a corner correction of a GFORE (default 0.7).
ParameterDescriptor alphaParameter(const std::string& description);
/// A number > 0 that the tuner may vary (`key` is also its tuning name), its slider and default
/// tuning bounds [low, high] (widened to hold the start).
ParameterDescriptor positiveParameter(const std::string& key, const std::string& symbol, double value, double low,
                                      double high, const std::string& description);

/// A ratio of corner frequencies of a structure's own (a number > 0, edited like ω_c/ω_i).
ParameterDescriptor ratioParameter(const std::string& key, const std::string& symbol, double value, double high,
                                   const std::string& description);
/// k_h (higs_gain), the sector and gain-mode gain of a HIGS (a number > 0, log slider).
ParameterDescriptor higsGainParameter(const std::string& description, double value, double sliderHigh);

/// The reset law's band δ (reset_law.band, tuning name "reset_band", ≥ 0, the trigger signal's
/// units) and dwell Δ (reset_law.dwell_s, "dwell", ≥ 0 s), DESIGN §3.18: decision variables of
/// the tuner for every structure with a reset element (Structure::tuningVariable), not listed
/// among its parameters (the design file keeps them under reset_law, written only for a law
/// other than the zero crossing). Default tuning bounds [0, 2·start].
const std::vector<ParameterDescriptor>& resetLawParameters();

/// How γ is given: a number or "auto" (default "auto", solved by the rule), or a number only.
enum class GammaRule { AutoAllowed, NumberOnly };
/// γ ∈ (−1, 1] of the structure's reset element; `solvedForPhaseMargin` when "auto" means the
/// phase-margin target solves it.
ParameterDescriptor gammaParameter(GammaRule rule, const std::string& description, bool solvedForPhaseMargin,
                                   double numberDefault = 0.0);

/// The ratios of `spec` (its integrator_ratio, lowpass_ratio and derivative_ratio, defaults where
/// the structure has none).
TuningRatios ratiosOf(const ControllerSpec& spec);

/// A corner frequency (rad/s) as a tuned value in Hz.
TunedValue cornerHz(const std::string& key, const std::string& label, double omega);
/// The PID's four corners f_i, f_d, f_t, f_l (integrator_hz, derivative_hz, taming_hz, lowpass_hz).
std::vector<TunedValue> pidCorners(const PidParameters& p);

}  // namespace resetlab::detail
