// SPDX-License-Identifier: GPL-3.0-or-later
#include "controller_lookup.hpp"

#include <limits>

#include "resetlab/errors.hpp"
#include "resetlab/identification.hpp"

namespace resetlab::app {

TunedController tuneNamedController(const Design& design, const std::string& name) {
  if (!design.find(name)) {
    std::string names;
    for (const ControllerSpec& c : design.controllers) names += (names.empty() ? "" : ", ") + c.name;
    throw InputError("--controller must name a controller of the design (" + names + "), got '" + name + "'");
  }
  TunedController t{tuneAndAnalyse(design), 0};
  for (std::size_t i = 0; i < t.study.controllers.size(); ++i)
    if (t.study.controllers[i].spec.name == name) t.index = i;
  if (!t.result().ok()) throw DesignError(*t.result().error);
  return t;
}

std::vector<Complex> identifiedResponse(const TunedController& tuned, ResponseKind kind, std::span<const double> hz) {
  std::vector<double> omega;
  for (double f : hz) omega.push_back(hzToRadPerSec(f));
  const Design& d = tuned.study.design;
  const IdentificationResult id =
      identifyClosedLoop(tuned.result().controller, d.plant, d.samplingHz, omega, d.scenario.identification);
  std::vector<Complex> out(hz.size());
  const Complex nan(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < hz.size(); ++i) {
    if (id.diverged[i] || !id.computed[i]) {
      out[i] = nan;
      continue;
    }
    const Complex s = id.sensitivity[i], t = id.complementary[i];
    switch (kind) {
      case ResponseKind::Sensitivity: out[i] = s; break;
      case ResponseKind::Complementary: out[i] = t; break;
      case ResponseKind::Loop: out[i] = t / s; break;
      case ResponseKind::Controller: out[i] = t / s / tuned.study.plant.at(omega[i]); break;
    }
  }
  return out;
}

}  // namespace resetlab::app
