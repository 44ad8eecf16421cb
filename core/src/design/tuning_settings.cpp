// SPDX-License-Identifier: GPL-3.0-or-later
/// @file tuning_settings.cpp
/// Names of the tuner's variables and objectives, and the variables varied by default.
/// Their check against a design is design_validation.cpp's.
#include "resetlab/design/tuning_settings.hpp"

#include <algorithm>
#include <cmath>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"

namespace resetlab {

namespace {

std::string variableNames() {
  std::string names;
  for (TuningVariable v : kTuningVariables) names += (names.empty() ? "" : ", ") + std::string(toString(v));
  return names;
}

}  // namespace

const char* toString(TuningVariable v) {
  switch (v) {
    case TuningVariable::Gamma: return "gamma";
    case TuningVariable::Alpha: return "alpha";
    case TuningVariable::Crossover: return "crossover";
    case TuningVariable::IntegratorRatio: return "integrator_ratio";
    case TuningVariable::DerivativeRatio: return "derivative_ratio";
    case TuningVariable::LowPassRatio: return "lowpass_ratio";
    case TuningVariable::PhaseMargin: return "phase_margin";
  }
  return "?";
}

const char* unitOf(TuningVariable v) {
  if (v == TuningVariable::Crossover) return "Hz";
  if (v == TuningVariable::PhaseMargin) return "°";
  return "";
}

TuningVariable parseTuningVariable(const std::string& name) {
  for (TuningVariable v : kTuningVariables)
    if (name == toString(v)) return v;
  throw InputError("unknown tuning variable '" + name + "'; expected one of " + variableNames());
}

std::vector<TuningVariable> parseTuningVariables(const std::string& list) {
  std::vector<TuningVariable> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, comma - start);
    if (name.empty()) throw InputError("variable list '" + list + "': expected names separated by commas (" + variableNames() + ")");
    const TuningVariable v = parseTuningVariable(name);
    if (std::find(out.begin(), out.end(), v) != out.end())
      throw InputError("variable list '" + list + "' names '" + name + "' twice");
    out.push_back(v);
    start = comma + 1;
  }
  return out;
}

const char* toString(TuningObjective o) {
  switch (o) {
    case TuningObjective::Tracking: return "tracking";
    case TuningObjective::Precision: return "precision";
    case TuningObjective::Weighted: return "weighted";
  }
  return "?";
}

TuningObjective parseTuningObjective(const std::string& name) {
  for (TuningObjective o : {TuningObjective::Tracking, TuningObjective::Precision, TuningObjective::Weighted})
    if (name == toString(o)) return o;
  throw InputError("objective must be one of tracking, precision, weighted; got '" + name + "'");
}

const char* toString(PrecisionMeasure m) { return m == PrecisionMeasure::Rms ? "rms" : "max"; }

PrecisionMeasure parsePrecisionMeasure(const std::string& name) {
  if (name == "rms") return PrecisionMeasure::Rms;
  if (name == "max") return PrecisionMeasure::Max;
  throw InputError("precision measure must be rms or max; got '" + name + "'");
}

std::vector<TuningVariable> defaultVariables(ControllerKind kind) {
  if (kind == ControllerKind::ResetPid) return {TuningVariable::Gamma, TuningVariable::Alpha, TuningVariable::Crossover};
  return {TuningVariable::Crossover, TuningVariable::PhaseMargin};
}

}  // namespace resetlab
