// SPDX-License-Identifier: GPL-3.0-or-later
/// @file tuning_problem.cpp
/// A tuning problem with its defaults filled in, and the map between the unit cube the search
/// works in and the controller's design parameters.
#include "resetlab/tuning/tuning_problem.hpp"

#include <algorithm>
#include <cmath>

#include "resetlab/base/errors.hpp"

namespace resetlab {

namespace {

bool isScale(TuningVariable v) {
  return v == TuningVariable::Crossover || v == TuningVariable::IntegratorRatio ||
         v == TuningVariable::DerivativeRatio || v == TuningVariable::LowPassRatio;
}

// The value of `v` in `spec` (γ from the tuning when the spec says "auto").
double valueIn(TuningVariable v, const ControllerSpec& spec, std::optional<double> tunedGamma) {
  switch (v) {
    case TuningVariable::Gamma: return spec.gamma ? *spec.gamma : tunedGamma.value_or(0.0);
    case TuningVariable::Alpha: return spec.alpha;
    case TuningVariable::Crossover: return spec.crossoverHz;
    case TuningVariable::IntegratorRatio: return spec.ratios.integrator;
    case TuningVariable::DerivativeRatio: return spec.ratios.derivative;
    case TuningVariable::LowPassRatio: return spec.ratios.lowPass;
    case TuningVariable::PhaseMargin: return spec.phaseMarginDeg;
  }
  return 0.0;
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
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const double x = values[i];
    switch (variables[i].variable) {
      case TuningVariable::Gamma: s.gamma = x; break;
      case TuningVariable::Alpha: s.alpha = x; break;
      case TuningVariable::Crossover: s.crossoverHz = x; break;
      case TuningVariable::IntegratorRatio: s.ratios.integrator = x; break;
      case TuningVariable::DerivativeRatio: s.ratios.derivative = x; break;
      case TuningVariable::LowPassRatio: s.ratios.lowPass = x; break;
      case TuningVariable::PhaseMargin:
        s.phaseMarginDeg = x;
        if (s.kind == ControllerKind::ResetPid) s.gamma.reset();
        break;
    }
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

VariableBounds defaultBounds(TuningVariable v, const ControllerSpec& spec, const Design& design) {
  const double x = valueIn(v, spec, std::nullopt);
  VariableBounds b;
  switch (v) {
    case TuningVariable::Gamma: b = {-0.9, 0.9}; break;
    case TuningVariable::Alpha: b = {std::min(0.3, x), std::max(2.0, x)}; break;
    case TuningVariable::Crossover: {
      const double highest = design.samplingHz / 10.0;
      b.high = std::min(2.0 * x, highest);
      b.low = std::min(0.5 * x, 0.5 * b.high);
      break;
    }
    case TuningVariable::IntegratorRatio:
    case TuningVariable::DerivativeRatio:
    case TuningVariable::LowPassRatio: b = {0.5 * x, 2.0 * x}; break;
    case TuningVariable::PhaseMargin: b = {std::min(30.0, x), std::max(70.0, x)}; break;
  }
  return b;
}

TuningProblem resolveTuningProblem(const Design& design, const TuningSettings& settings,
                                   std::optional<double> startGamma) {
  if (settings.controller.empty()) throw InputError("tuning: name the controller to tune");
  validateTuningSettings(settings, design, "tuning");
  TuningProblem p;
  p.settings = settings;
  p.start = *design.find(settings.controller);
  if (p.start.kind == ControllerKind::ResetPid && p.start.gainRule == GainRule::MatchHighFrequencyGain)
    p.reference = p.start.reference;
  TuningSettings& s = p.settings;
  if (s.vary.empty()) s.vary = defaultVariables(p.start.kind);
  if (s.constraints.empty()) s.constraints = defaultConstraints();
  for (TuningVariable v : s.vary) {
    if (!s.bounds.count(v)) s.bounds[v] = defaultBounds(v, p.start, design);
    const VariableBounds& b = s.bounds.at(v);
    p.variables.push_back({v, b.low, b.high, valueIn(v, p.start, startGamma), isScale(v)});
  }
  // The defaults must pass the same checks as given settings (e.g. γ with "auto" and no tuning).
  validateTuningSettings(s, design, "tuning");
  return p;
}

}  // namespace resetlab
