// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The `paper_claims` object of `resetlab analyze --json` (analysis_json.hpp).
#include <nlohmann/json.hpp>

#include "resetlab/study/paper_claims.hpp"

namespace resetlab::detail {

// {"cutoff_ratio": [{controller, gamma, alpha, cutoff_ratio, compensating_alpha}, …],
//  "pid_lead_peak": {hz, phase_deg} | null,
//  "theoretical_reset_b": {kp, kp_factor, crossover_hz, phase_margin_deg, lf_gain_db, hf_gain_db} | null,
//  "theoretical_reset_b_error": text | null}; Hz, degrees, dB; a value that does not exist is null.
nlohmann::ordered_json paperClaimsJson(const PaperClaims& claims);

}  // namespace resetlab::detail
