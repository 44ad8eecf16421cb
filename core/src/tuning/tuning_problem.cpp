// SPDX-License-Identifier: GPL-3.0-or-later
/// @file tuning_problem.cpp
/// A tuning problem with its defaults filled in, and the map between the unit cube the search
/// works in and the controller's design parameters.
#include "resetlab/tuning/tuning_problem.hpp"

#include <algorithm>
#include <cmath>

#include "resetlab/base/errors.hpp"
#include "resetlab/structures/structure_registry.hpp"

namespace resetlab {

namespace {

const ParameterDescriptor& descriptorOf(const TuningVariable& v, const ControllerSpec& spec) {
  const ParameterDescriptor* d = structureOf(spec).tuningVariable(v);
  if (!d) throw InputError("controller '" + spec.name + "' has no tuning variable '" + v + "'");
  return *d;
}

// The value of `v` in `spec` ("auto" takes the tuned value, `tuned`, or 0).
double valueIn(const ParameterDescriptor& d, const ControllerSpec& spec, std::optional<double> tuned) {
  const ParameterValue v = d.valueIn(spec);
  if (const double* x = std::get_if<double>(&v)) return *x;
  return tuned.value_or(0.0);
}

}  // namespace

double TuningVariableRange::fromUnit(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  if (u == 0.0) return low;
  if (u == 1.0) return high;
  return logarithmic ? low * std::pow(high / low, u) : low + u * (high - low);
}

double TuningVariableRange::toUnit(double value) const {
  const double u = logarithmic ? std::log(value / low) / std::log(high / low) : (value - low) / (high - low);
  return std::isfinite(u) ? std::clamp(u, 0.0, 1.0) : 0.0;
}

ControllerSpec TuningProblem::specAt(std::span<const double> values) const {
  if (values.size() != variables.size())
    throw InputError("a tuning candidate needs " + std::to_string(variables.size()) + " values, got " +
                     std::to_string(values.size()));
  ControllerSpec s = start;
  const Structure& structure = structureOf(s);
  for (std::size_t i = 0; i < variables.size(); ++i) {
    descriptorOf(variables[i].variable, s).assign(s, values[i]);
    if (variables[i].variable != "phase_margin") continue;
    for (const ParameterDescriptor& d : structure.parameters())
      if (d.solvedForPhaseMargin && d.autoAllowed) d.assign(s, Auto{});
  }
  return s;
}

std::vector<double> TuningProblem::startInBounds() const {
  std::vector<double> x;
  for (const TuningVariableRange& v : variables) x.push_back(std::clamp(v.start, v.low, v.high));
  return x;
}

bool TuningProblem::needsPseudoSensitivity() const {
  return std::any_of(settings.constraints.begin(), settings.constraints.end(), [](const TuningConstraint& c) {
    return c.quantity == ConstraintQuantity::PeakPseudoSensitivity;
  });
}

VariableBounds defaultBounds(const TuningVariable& v, const ControllerSpec& spec, const Design& design) {
  const ParameterDescriptor& d = descriptorOf(v, spec);
  const double x = valueIn(d, spec, std::nullopt);
  const auto [low, high] = d.tuningBounds(x, design.samplingHz);
  return {low, high};
}

TuningProblem resolveTuningProblem(const Design& design, const TuningSettings& settings,
                                   std::optional<double> startGamma) {
  if (settings.controller.empty()) throw InputError("tuning: name the controller to tune");
  validateTuningSettings(settings, design, "tuning");
  TuningProblem p;
  p.settings = settings;
  p.start = *design.find(settings.controller);
  p.reference = structureOf(p.start).reference(p.start);
  TuningSettings& s = p.settings;
  if (s.vary.empty()) s.vary = defaultVariables(p.start);
  if (s.constraints.empty()) s.constraints = defaultConstraints();
  for (const TuningVariable& v : s.vary) {
    if (!s.bounds.count(v)) s.bounds[v] = defaultBounds(v, p.start, design);
    const VariableBounds& b = s.bounds.at(v);
    const ParameterDescriptor& d = descriptorOf(v, p.start);
    p.variables.push_back({v, b.low, b.high, valueIn(d, p.start, startGamma), d.logarithmic});
  }
  // The defaults must pass the same checks as given settings (e.g. γ with "auto" and no tuning).
  validateTuningSettings(s, design, "tuning");
  return p;
}

}  // namespace resetlab
