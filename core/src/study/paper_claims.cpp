// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/study/paper_controllers.hpp"
#include "resetlab/study/paper_claims.hpp"

#include <cmath>
#include <exception>
#include <limits>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/base/scalar_search.hpp"
#include "resetlab/lti/transfer_function.hpp"
#include "resetlab/reset/reset_element.hpp"
#include "resetlab/structures/tuning.hpp"

namespace resetlab {

double gforeCutoffRatio(double gamma) {
  if (!(gamma > -1.0 && gamma <= 1.0)) throw InputError("gamma must be in (-1, 1], got " + formatNumber(gamma));
  const ResetElement element = gfore(1.0, gamma);
  const double halfPower = 1.0 / std::sqrt(2.0);
  const auto aboveHalfPower = [&](double ratio) { return std::abs(describingFunction(element, ratio)) - halfPower; };
  // The DF magnitude starts at 1 and falls as (1/ω)·√(1 + Θ∞²) far above the corner, below 1/√2
  // long before 10³ ω_r for every γ in (−1, 1].
  const std::vector<double> grid = logspace(1e-3, 1e3, 601);
  const auto bracket = firstSignChange(aboveHalfPower, grid);
  if (!bracket) return std::numeric_limits<double>::quiet_NaN();
  return bisectLog(aboveHalfPower, bracket->first, bracket->second);
}

LeadPhasePeak leadPhasePeak(double derivativeCorner, double tamingCorner) {
  if (!(derivativeCorner > 0.0) || !std::isfinite(tamingCorner) || !(tamingCorner > derivativeCorner))
    throw InputError("a lead needs 0 < ω_d < ω_t, got ω_d = " + formatNumber(derivativeCorner) +
                     " rad/s and ω_t = " + formatNumber(tamingCorner) + " rad/s");
  const TransferFunction g = lead(derivativeCorner, tamingCorner);
  const auto phaseDeg = [&](double omega) { return radToDeg(std::arg(g.at(omega))); };
  LeadPhasePeak peak;
  peak.omega = maximiseLog(phaseDeg, derivativeCorner, tamingCorner);
  peak.phaseDeg = phaseDeg(peak.omega);
  return peak;
}

namespace {

const ControllerResult* computed(const StudyResult& study, const char* name) {
  const ControllerResult* c = study.find(name);
  return c && c->ok() ? c : nullptr;
}

TheoreticalControllerB theoreticalB(const StudyResult& study, const ControllerResult& pid, const ResetPidParameters& a) {
  const MetricProbes probes = probesOf(study.design, study.plant);
  TheoreticalControllerB b;
  b.parameters = matchHighFrequencyGain(a, pid.controller, probes.highFrequency);
  b.kpFactor = b.parameters.kp / a.kp;
  const Controller c = makeResetPid(b.parameters);
  const PlantResponse& plant = study.plant;
  b.metrics = loopMetrics([&](double w) { return controllerResponse(c, w) * plant.at(w); },
                          [&](double w) { return controllerResponse(c, w); }, probes);
  return b;
}

}  // namespace

PaperClaims paperClaims(const StudyResult& study) {
  PaperClaims claims;
  for (const char* name : {"reset_a", "reset_b"}) {
    const ControllerResult* c = computed(study, name);
    if (const std::optional<ResetPidParameters> p = c ? resetPidParametersOf(*c) : std::nullopt)
      claims.cutoffs.push_back({name, p->gamma, p->alpha, gforeCutoffRatio(p->gamma)});
  }
  const ControllerResult* pid = computed(study, "pid");
  const std::optional<PidParameters> pidParameters = pid ? pidParametersOf(*pid) : std::nullopt;
  if (pidParameters) claims.pidLead = leadPhasePeak(pidParameters->derivativeCorner, pidParameters->tamingCorner);
  const ControllerResult* a = computed(study, "reset_a");
  const std::optional<ResetPidParameters> aParameters = a ? resetPidParametersOf(*a) : std::nullopt;
  if (pidParameters && aParameters) {
    try {
      claims.theoreticalB = theoreticalB(study, *pid, aParameters.value_or(ResetPidParameters{}));
    } catch (const std::exception& e) {
      claims.theoreticalBError = e.what();
    }
  }
  return claims;
}

}  // namespace resetlab
