// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/design_edit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/plant/vector_fit.hpp"
#include "resetlab/structures/structure_registry.hpp"
#include "window/controller_edit.hpp"

namespace resetlab::ui {

namespace {

template <typename D>
auto& controllerOf(D& design, const std::string& name) {
  for (auto& c : design.controllers)
    if (c.name == name) return c;
  throw InputError("the design has no controller named '" + name + "'");
}

// The symbol of a key in messages and undo texts ("γ", "stage mass").
std::string nameOf(const std::string& key, const ControllerSpec* c) {
  if (key == kMass) return "stage mass";
  if (key == kDamping) return "stage damping";
  if (key == kStiffness) return "stage stiffness";
  if (key == kDelayMs) return "stage delay";
  if (key == kSettleTime) return "settle time";
  if (key == kModelOrder) return "model order";
  if (key == kSensorResolutionNm) return "sensor resolution";
  if (key == kForceLimit) return "force limit";
  if (key == kDacBits) return "DAC bits";
  if (key == kComputationDelay) return "computation delay";
  if (key == kStructure) return "structure";
  if (key == kShapingFilter) return "shaping filter";
  if (key == kShapingCornerHz) return "shaping filter corner";
  if (key == kResetLaw) return "reset law";
  if (key == kResetBandNm) return "reset band δ";
  if (key == kResetDwellMs) return "dwell Δ";
  const ParameterDescriptor* d = c ? structureOf(*c).parameter(key) : nullptr;
  return d ? d->symbol : key;
}

double number(const ParameterValue& v, const std::string& key) {
  if (const double* x = std::get_if<double>(&v)) return *x;
  throw InputError(key + " takes a number");
}

// Whether `value` is of the kind `d` takes.
bool accepts(const ParameterDescriptor& d, const ParameterValue& value) {
  switch (d.type) {
    case ParameterType::Number:
      return std::holds_alternative<double>(value) || (d.autoAllowed && std::holds_alternative<Auto>(value));
    case ParameterType::Choice:
      return std::holds_alternative<std::string>(value) && d.hasChoice(std::get<std::string>(value));
    case ParameterType::Name: return std::holds_alternative<std::string>(value);
    case ParameterType::Block: return std::holds_alternative<LinearBlock>(value);
    case ParameterType::Matrix: return std::holds_alternative<Eigen::MatrixXd>(value);
  }
  return false;
}

}  // namespace

bool isDesignParameter(const std::string& key) {
  return key == kMass || key == kDamping || key == kStiffness || key == kDelayMs || key == kSettleTime ||
         key == kModelOrder || key == kSensorResolutionNm || key == kForceLimit || key == kDacBits || key == kComputationDelay;
}

bool appliesTo(const std::string& key, const ControllerSpec& c) {
  if (isDesignParameter(key)) return false;
  const Structure* structure = findStructure(c.kind);
  if (!structure) return false;
  if (key == kStructure) return structure->info().choosable;
  if (key == kShapingFilter || key == kShapingCornerHz) return structure->info().triggered();
  if (key == kResetLaw || key == kResetBandNm || key == kResetDwellMs) return structure->info().triggered();
  const ParameterDescriptor* d = structure->parameter(key);
  return d && d->editable && (d->type == ParameterType::Number || d->type == ParameterType::Choice);
}

ParameterValue parameterValue(const Design& design, const ParameterKey& key) {
  if (key.key == kMass) return design.plant.model.mass;
  if (key.key == kDamping) return design.plant.model.damping;
  if (key.key == kStiffness) return design.plant.model.stiffness;
  if (key.key == kDelayMs) return design.plant.delay * 1e3;
  if (key.key == kSettleTime) return design.scenario.trajectory.settle;
  if (key.key == kModelOrder) return static_cast<double>(design.plant.modelOrder.value_or(0));
  if (key.key == kSensorResolutionNm) return design.scenario.rig.sensorResolution * 1e9;
  if (key.key == kForceLimit) return design.scenario.rig.forceLimit;
  if (key.key == kDacBits) return static_cast<double>(design.scenario.rig.dacBits);
  if (key.key == kComputationDelay) return static_cast<double>(design.scenario.rig.computationDelay);
  const ControllerSpec& c = controllerOf(design, key.controller);
  if (key.key == kStructure) return c.kind;
  if (key.key == kShapingFilter) return c.shapingFilter ? 1.0 : 0.0;
  if (key.key == kShapingCornerHz)
    return c.shapingFilter ? shapingCornerHz(*c.shapingFilter) : std::numeric_limits<double>::quiet_NaN();
  if (key.key == kResetLaw) return lawName(c.resetLaw);
  if (key.key == kResetBandNm) return c.resetLaw.band * 1e9;
  if (key.key == kResetDwellMs) return c.resetLaw.dwell * 1e3;
  const ParameterDescriptor* d = structureOf(c).parameter(key.key);
  if (!d) throw InputError("'" + c.name + "', a " + c.kind + ", has no parameter " + key.key);
  return d->valueIn(c);
}

void applyEdit(Design& design, const ParameterKey& key, const ParameterValue& value) {
  if (key.key == kMass) design.plant.model.mass = number(value, key.key);
  else if (key.key == kDamping) design.plant.model.damping = number(value, key.key);
  else if (key.key == kStiffness) design.plant.model.stiffness = number(value, key.key);
  else if (key.key == kDelayMs) design.plant.delay = number(value, key.key) * 1e-3;
  else if (key.key == kSettleTime) design.scenario.trajectory.settle = number(value, key.key);
  else if (key.key == kModelOrder) {
    const double order = number(value, key.key);
    if (!(order >= 0.0 && order <= kMaxModelOrder && order == std::round(order)))
      throw InputError("plant.model_order must be 0 (auto) or an integer from 1 to " + std::to_string(kMaxModelOrder) +
                       ", got " + formatNumber(order));
    design.plant.timeDomainModel = TimeDomainModel::FullOrder;
    design.plant.modelOrder = order == 0.0 ? std::nullopt : std::optional<int>(static_cast<int>(order));
  }
  else if (key.key == kSensorResolutionNm) design.scenario.rig.sensorResolution = number(value, key.key) * 1e-9;
  else if (key.key == kForceLimit) design.scenario.rig.forceLimit = number(value, key.key);
  else if (key.key == kDacBits) design.scenario.rig.dacBits = static_cast<int>(std::lround(number(value, key.key)));
  else if (key.key == kComputationDelay)
    design.scenario.rig.computationDelay = static_cast<int>(std::lround(number(value, key.key)));
  if (isDesignParameter(key.key)) return;
  ControllerSpec& c = controllerOf(design, key.controller);
  if (!appliesTo(key.key, c))
    throw InputError(nameOf(key.key, &c) + " does not apply to '" + c.name + "', a controller of kind " + c.kind);
  if (key.key == kStructure) {
    const std::string* kind = std::get_if<std::string>(&value);
    if (!kind) throw InputError("structure must be one of the controller kinds");
    c = withStructure(c, *kind);
    return;
  }
  if (key.key == kShapingFilter) {
    if (number(value, key.key) == 0.0) c.shapingFilter.reset();
    else if (!c.shapingFilter) c.shapingFilter = shapingLead(0.5 * c.crossoverHz);
    return;
  }
  if (key.key == kShapingCornerHz) {
    c.shapingFilter = shapingLead(number(value, key.key));
    return;
  }
  if (key.key == kResetLaw) {
    const std::string* law = std::get_if<std::string>(&value);
    const bool band = law && (*law == "band" || *law == "band and dwell");
    const bool dwell = law && (*law == "dwell" || *law == "band and dwell");
    if (!law || (!band && !dwell && *law != "zero crossing"))
      throw InputError("reset law must be \"zero crossing\", \"band\", \"dwell\" or \"band and dwell\"");
    c.resetLaw.band = band ? (c.resetLaw.band > 0.0 ? c.resetLaw.band : 5e-9) : 0.0;
    c.resetLaw.dwell = dwell ? (c.resetLaw.dwell > 0.0 ? c.resetLaw.dwell : 5e-4) : 0.0;
    return;
  }
  if (key.key == kResetBandNm) {
    c.resetLaw.band = number(value, key.key) * 1e-9;
    return;
  }
  if (key.key == kResetDwellMs) {
    c.resetLaw.dwell = number(value, key.key) * 1e-3;
    return;
  }
  const Structure& structure = structureOf(c);
  const ParameterDescriptor& d = *structure.parameter(key.key);
  if (!accepts(d, value)) throw InputError(d.symbol + " of '" + c.name + "' must be " + d.expectedTypeText());
  d.assign(c, value);
  structure.edited(c, key.key, design.controllers);
}

std::string editDescription(const Design& design, const ParameterKey& key) {
  const ControllerSpec* c = isDesignParameter(key.key) ? nullptr : design.find(key.controller);
  std::string text = "Set " + nameOf(key.key, c);
  if (!isDesignParameter(key.key)) text += " of " + (c ? c->labelOrName() : key.controller);
  return text;
}

int mergeId(const Design& design, const ParameterKey& key) {
  // One id per key the window has edited, in the order it first edited them.
  static std::map<std::string, int> ids;
  const int id = ids.try_emplace(key.key, static_cast<int>(ids.size()) + 1).first->second;
  int index = 0;
  if (!isDesignParameter(key.key))
    for (std::size_t i = 0; i < design.controllers.size(); ++i)
      if (design.controllers[i].name == key.controller) index = static_cast<int>(i) + 1;
  return 1 + id * 1000 + index;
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
