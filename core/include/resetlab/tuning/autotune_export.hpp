// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file autotune_export.hpp
/// A tuning run as plain data: the `resetlab.tune/1` JSON document that `resetlab tune --json`
/// prints, and the Pareto front as CSV. Frequencies in Hz, angles in degrees, gains in dB,
/// errors in nm; a value that does not exist is null, never NaN.
#include <string>

#include "resetlab/tuning/autotune.hpp"

namespace resetlab {

inline constexpr const char* kTuneSchema = "resetlab.tune/1";

/// The result and the search as pretty-printed JSON: the problem (controller, objective and its
/// normalisation, variables with bounds, start and tuned values, constraints), the starting and
/// the best candidate with their metrics (the keys of `analyze --json` where they mean the same:
/// kp, gamma, phase_margin_deg, peak_sensitivity_db, tracking, noise, …), the search settings and
/// counts, and the Pareto front.
std::string autotuneJson(const AutotuneResult& result);

/// The Pareto front as CSV with the header
/// `tracking_rms_nm,precision_rms_nm,tracking_max_nm,precision_max_nm,objective,VARIABLES…`
/// (a variable with a unit gets it as a suffix: crossover_hz, phase_margin_deg), one row per
/// design of the front, by increasing tracking error.
std::string paretoCsv(const AutotuneResult& result);

}  // namespace resetlab
