// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/design_edit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "resetlab/errors.hpp"

namespace resetlab::ui {

namespace {

template <typename D>
auto& controllerOf(D& design, const std::string& name) {
  for (auto& c : design.controllers)
    if (c.name == name) return c;
  throw InputError("the design has no controller named '" + name + "'");
}

void requireReset(const ControllerSpec& c, const char* what) {
  if (c.kind != ControllerKind::ResetPid)
    throw InputError(std::string(what) + " applies to a Reset PID only; '" + c.name + "' is a PID");
}

const char* parameterName(Parameter p) {
  switch (p) {
    case Parameter::Gamma: return "γ";
    case Parameter::GammaAuto: return "automatic γ";
    case Parameter::Alpha: return "α";
    case Parameter::CrossoverHz: return "crossover";
    case Parameter::PhaseMarginDeg: return "phase margin";
    case Parameter::IntegratorRatio: return "ω_c/ω_i";
    case Parameter::DerivativeRatio: return "ω_c/ω_d";
    case Parameter::LowPassRatio: return "ω_l/ω_c";
    case Parameter::GainRuleMatchHf: return "Kp rule";
    case Parameter::Mass: return "stage mass";
    case Parameter::Damping: return "stage damping";
    case Parameter::Stiffness: return "stage stiffness";
    case Parameter::DelayMs: return "stage delay";
    case Parameter::SettleTime: return "settle time";
  }
  return "parameter";
}

}  // namespace

bool isDesignParameter(Parameter p) {
  return p == Parameter::Mass || p == Parameter::Damping || p == Parameter::Stiffness || p == Parameter::DelayMs ||
         p == Parameter::SettleTime;
}

double parameterValue(const Design& design, const ParameterKey& key) {
  switch (key.parameter) {
    case Parameter::Mass: return design.plant.model.mass;
    case Parameter::Damping: return design.plant.model.damping;
    case Parameter::Stiffness: return design.plant.model.stiffness;
    case Parameter::DelayMs: return design.plant.delay * 1e3;
    case Parameter::SettleTime: return design.scenario.trajectory.settle;
    default: break;
  }
  const ControllerSpec& c = controllerOf(design, key.controller);
  switch (key.parameter) {
    case Parameter::Gamma: return c.gamma ? *c.gamma : std::numeric_limits<double>::quiet_NaN();
    case Parameter::GammaAuto: return c.gamma ? 0.0 : 1.0;
    case Parameter::Alpha: return c.alpha;
    case Parameter::CrossoverHz: return c.crossoverHz;
    case Parameter::PhaseMarginDeg: return c.phaseMarginDeg;
    case Parameter::IntegratorRatio: return c.ratios.integrator;
    case Parameter::DerivativeRatio: return c.ratios.derivative;
    case Parameter::LowPassRatio: return c.ratios.lowPass;
    case Parameter::GainRuleMatchHf: return c.gainRule == GainRule::MatchHighFrequencyGain ? 1.0 : 0.0;
    default: return 0.0;
  }
}

void applyEdit(Design& design, const ParameterKey& key, double value, double solvedGamma) {
  switch (key.parameter) {
    case Parameter::Mass: design.plant.model.mass = value; return;
    case Parameter::Damping: design.plant.model.damping = value; return;
    case Parameter::Stiffness: design.plant.model.stiffness = value; return;
    case Parameter::DelayMs: design.plant.delay = value * 1e-3; return;
    case Parameter::SettleTime: design.scenario.trajectory.settle = value; return;
    default: break;
  }
  ControllerSpec& c = controllerOf(design, key.controller);
  switch (key.parameter) {
    case Parameter::Gamma: requireReset(c, "γ"); c.gamma = value; return;
    case Parameter::GammaAuto:
      requireReset(c, "automatic γ");
      if (value != 0.0) c.gamma.reset();
      else c.gamma = std::isfinite(solvedGamma) ? solvedGamma : 0.0;
      return;
    case Parameter::Alpha: requireReset(c, "α"); c.alpha = value; return;
    case Parameter::CrossoverHz: c.crossoverHz = value; return;
    case Parameter::PhaseMarginDeg: c.phaseMarginDeg = value; return;
    case Parameter::IntegratorRatio: c.ratios.integrator = value; return;
    case Parameter::DerivativeRatio: requireReset(c, "ω_c/ω_d"); c.ratios.derivative = value; return;
    case Parameter::LowPassRatio: c.ratios.lowPass = value; return;
    case Parameter::GainRuleMatchHf: {
      requireReset(c, "the high-frequency gain rule");
      if (value == 0.0) {
        c.gainRule = GainRule::Crossover;
        return;
      }
      const ControllerSpec* pid = nullptr;
      for (const ControllerSpec& other : design.controllers)
        if (other.kind == ControllerKind::Pid) { pid = &other; break; }
      if (!pid) throw InputError("the high-frequency gain rule needs a PID controller in the design");
      c.reference = pid->name;
      c.gainRule = GainRule::MatchHighFrequencyGain;
      return;
    }
    default: return;
  }
}

std::string editDescription(const Design& design, const ParameterKey& key) {
  std::string text = std::string("Set ") + parameterName(key.parameter);
  if (!isDesignParameter(key.parameter)) {
    const ControllerSpec* c = design.find(key.controller);
    text += " of " + (c ? (c->label.empty() ? c->name : c->label) : key.controller);
  }
  return text;
}

int mergeId(const Design& design, const ParameterKey& key) {
  int index = 0;
  if (!isDesignParameter(key.parameter))
    for (std::size_t i = 0; i < design.controllers.size(); ++i)
      if (design.controllers[i].name == key.controller) index = static_cast<int>(i) + 1;
  return 1 + static_cast<int>(key.parameter) * 1000 + index;
}

Design withMeasuredStage(const Design& design, std::shared_ptr<const MeasuredFrf> frf, const std::string& file) {
  if (!frf) throw InputError("no measured FRF to use as the stage");
  Design out = design;
  out.plant.kind = PlantKind::MeasuredFrf;
  out.plant.frf = std::move(frf);
  out.plant.frfFile = file;
  out.plant.delay = 0.0;
  out.plant.fitDelay = true;
  return out;
}

Design withStageOn(const Design& design, bool measured, const MassSpringDamperFit* fit) {
  const PlantSpec& plant = design.plant;
  if (!plant.frf) throw InputError("the design has no measured FRF to switch to; import one first");
  if ((plant.kind == PlantKind::MeasuredFrf) == measured) return design;
  if (!fit) throw InputError("switching the stage needs the fit of its measured FRF");
  Design out = design;
  if (measured) {
    out.plant.kind = PlantKind::MeasuredFrf;
    out.plant.delay = std::max(0.0, plant.delay - fit->delay);
  } else {
    out.plant.kind = PlantKind::MassSpringDamper;
    out.plant.model = fit->model;
    out.plant.delay = plant.delay + fit->delay;
  }
  return out;
}

}  // namespace resetlab::ui
