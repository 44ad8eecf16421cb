// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/design_edit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "window/controller_edit.hpp"

namespace resetlab::ui {

namespace {

template <typename D>
auto& controllerOf(D& design, const std::string& name) {
  for (auto& c : design.controllers)
    if (c.name == name) return c;
  throw InputError("the design has no controller named '" + name + "'");
}

const char* parameterName(Parameter p);

void require(Parameter p, const ControllerSpec& c) {
  if (!appliesTo(p, c))
    throw InputError(std::string(parameterName(p)) + " does not apply to '" + c.name + "', a controller of kind " +
                     toString(c.kind));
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
    case Parameter::Structure: return "structure";
    case Parameter::CglpPhaseDeg: return "CgLp phase";
    case Parameter::ResetRatio: return "ω_c/ω_r";
    case Parameter::TamingRatio: return "ω_t/ω_c";
    case Parameter::PciWeight: return "PCI weight p";
    case Parameter::PlacementAfter: return "reset placement";
    case Parameter::ShapingFilter: return "shaping filter";
    case Parameter::ShapingCornerHz: return "shaping filter corner";
  }
  return "parameter";
}

}  // namespace

bool isDesignParameter(Parameter p) {
  return p == Parameter::Mass || p == Parameter::Damping || p == Parameter::Stiffness || p == Parameter::DelayMs ||
         p == Parameter::SettleTime;
}

bool appliesTo(Parameter p, const ControllerSpec& c) {
  const ControllerKind k = c.kind;
  const bool general = k == ControllerKind::Reset;
  switch (p) {
    case Parameter::Gamma: return k == ControllerKind::ResetPid || k == ControllerKind::Cglp || k == ControllerKind::Clegg ||
                                  (general && !(c.structure && c.structure->aRho));
    case Parameter::GammaAuto: return k == ControllerKind::ResetPid || k == ControllerKind::Cglp ||
                                      (general && !(c.structure && c.structure->aRho) && !c.kp);
    case Parameter::Alpha: return k == ControllerKind::ResetPid || k == ControllerKind::Cglp;
    case Parameter::CrossoverHz:
    case Parameter::PhaseMarginDeg: return true;
    case Parameter::IntegratorRatio:
    case Parameter::LowPassRatio: return !general;
    case Parameter::DerivativeRatio:
    case Parameter::GainRuleMatchHf:
    case Parameter::PlacementAfter: return k == ControllerKind::ResetPid;
    case Parameter::Structure: return !general;
    case Parameter::CglpPhaseDeg:
    case Parameter::ResetRatio:
    case Parameter::TamingRatio: return k == ControllerKind::Cglp;
    case Parameter::PciWeight: return k == ControllerKind::Pci;
    case Parameter::ShapingFilter:
    case Parameter::ShapingCornerHz: return k != ControllerKind::Pid;
    default: return false;  // the design's own parameters
  }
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
    case Parameter::Structure: return static_cast<double>(static_cast<int>(c.kind));
    case Parameter::CglpPhaseDeg: return c.cglpPhaseDeg;
    case Parameter::ResetRatio: return c.resetRatio;
    case Parameter::TamingRatio: return c.tamingRatio;
    case Parameter::PciWeight: return c.pciWeight;
    case Parameter::PlacementAfter: return c.placement == ResetPlacement::AfterLinearPart ? 1.0 : 0.0;
    case Parameter::ShapingFilter: return c.shapingFilter ? 1.0 : 0.0;
    case Parameter::ShapingCornerHz:
      return c.shapingFilter ? shapingCornerHz(*c.shapingFilter) : std::numeric_limits<double>::quiet_NaN();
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
  require(key.parameter, c);
  switch (key.parameter) {
    case Parameter::Gamma: c.gamma = value; return;
    case Parameter::GammaAuto:
      if (value != 0.0) c.gamma.reset();
      else c.gamma = std::isfinite(solvedGamma) ? solvedGamma : 0.0;
      return;
    case Parameter::Alpha: c.alpha = value; return;
    case Parameter::CrossoverHz: c.crossoverHz = value; return;
    case Parameter::PhaseMarginDeg: c.phaseMarginDeg = value; return;
    case Parameter::IntegratorRatio: c.ratios.integrator = value; return;
    case Parameter::DerivativeRatio: c.ratios.derivative = value; return;
    case Parameter::LowPassRatio: c.ratios.lowPass = value; return;
    case Parameter::GainRuleMatchHf: {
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
    case Parameter::Structure: {
      const int kind = static_cast<int>(value);
      if (kind < 0 || kind > static_cast<int>(ControllerKind::Reset) || kind != value)
        throw InputError("structure must be one of the controller kinds, got " + formatNumber(value));
      c = withStructure(c, static_cast<ControllerKind>(kind));
      return;
    }
    case Parameter::CglpPhaseDeg: c.cglpPhaseDeg = value; return;
    case Parameter::ResetRatio: c.resetRatio = value; return;
    case Parameter::TamingRatio: c.tamingRatio = value; return;
    case Parameter::PciWeight: c.pciWeight = value; return;
    case Parameter::PlacementAfter:
      c.placement = value != 0.0 ? ResetPlacement::AfterLinearPart : ResetPlacement::BeforeLinearPart;
      return;
    case Parameter::ShapingFilter:
      if (value == 0.0) c.shapingFilter.reset();
      else if (!c.shapingFilter) c.shapingFilter = shapingLead(0.5 * c.crossoverHz);
      return;
    case Parameter::ShapingCornerHz: c.shapingFilter = shapingLead(value); return;
    default: return;
  }
}

std::string editDescription(const Design& design, const ParameterKey& key) {
  std::string text = std::string("Set ") + parameterName(key.parameter);
  if (!isDesignParameter(key.parameter)) {
    const ControllerSpec* c = design.find(key.controller);
    text += " of " + (c ? c->labelOrName() : key.controller);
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
