// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/study/paper_controllers.hpp"

#include <cmath>

#include "resetlab/base/units.hpp"

namespace resetlab {

namespace {

// The tuned value `key` of `c` (a corner in Hz: returned in rad/s when `hz`); NaN if absent.
double tuned(const ControllerResult& c, const std::string& key, bool hz) {
  for (const TunedValue& v : c.tunedValues)
    if (v.key == key) return hz ? hzToRadPerSec(v.value) : v.value;
  return std::nan("");
}

}  // namespace

std::optional<PidParameters> pidParametersOf(const ControllerResult& c) {
  if (!c.ok() || c.spec.kind != "pid") return std::nullopt;
  PidParameters p;
  p.kp = c.kp;
  p.integratorCorner = tuned(c, "integrator_hz", true);
  p.derivativeCorner = tuned(c, "derivative_hz", true);
  p.tamingCorner = tuned(c, "taming_hz", true);
  p.lowPassCorner = tuned(c, "lowpass_hz", true);
  return p;
}

std::optional<ResetPidParameters> resetPidParametersOf(const ControllerResult& c) {
  if (!c.ok() || c.spec.kind != "reset_pid") return std::nullopt;
  ResetPidParameters p;
  p.kp = c.kp;
  p.integratorCorner = tuned(c, "integrator_hz", true);
  p.derivativeCorner = tuned(c, "derivative_hz", true);
  p.lowPassCorner = tuned(c, "lowpass_hz", true);
  p.alpha = tuned(c, "alpha", false);
  p.gamma = c.gamma.value_or(1.0);
  p.placement = c.spec.parameters.text("placement") == "after" ? ResetPlacement::AfterLinearPart
                                                               : ResetPlacement::BeforeLinearPart;
  return p;
}

}  // namespace resetlab
