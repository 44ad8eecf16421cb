// SPDX-License-Identifier: GPL-3.0-or-later
#include "paper_claims_json.hpp"

#include <cmath>

namespace resetlab::detail {

namespace {

using json = nlohmann::ordered_json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json hz(const std::optional<double>& omega) { return omega ? number(radPerSecToHz(*omega)) : json(nullptr); }

}  // namespace

json paperClaimsJson(const PaperClaims& claims) {
  json cutoffs = json::array();
  for (const ResetPidCutoff& c : claims.cutoffs)
    cutoffs.push_back({{"controller", c.controller},
                       {"gamma", number(c.gamma)},
                       {"alpha", number(c.alpha)},
                       {"cutoff_ratio", number(c.cutoffRatio)},
                       {"compensating_alpha", number(1.0 / c.cutoffRatio)}});
  json o;
  o["cutoff_ratio"] = cutoffs;
  o["pid_lead_peak"] = claims.pidLead ? json{{"hz", number(radPerSecToHz(claims.pidLead->omega))},
                                             {"phase_deg", number(claims.pidLead->phaseDeg)}}
                                      : json(nullptr);
  if (claims.theoreticalB) {
    const TheoreticalControllerB& b = *claims.theoreticalB;
    o["theoretical_reset_b"] = {{"kp", number(b.parameters.kp)},
                                {"kp_factor", number(b.kpFactor)},
                                {"crossover_hz", hz(b.metrics.crossover)},
                                {"phase_margin_deg", b.metrics.phaseMarginDeg ? number(*b.metrics.phaseMarginDeg) : json(nullptr)},
                                {"lf_gain_db", number(b.metrics.lowFrequencyGainDb)},
                                {"hf_gain_db", number(b.metrics.highFrequencyGainDb)}};
  } else {
    o["theoretical_reset_b"] = nullptr;
  }
  o["theoretical_reset_b_error"] = claims.theoreticalBError ? json(*claims.theoreticalBError) : json(nullptr);
  return o;
}

}  // namespace resetlab::detail
