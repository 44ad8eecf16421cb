// SPDX-License-Identifier: GPL-3.0-or-later
/// @file tuning_settings.cpp
/// Names of the tuner's variables and objectives, and the validation of its settings.
#include "resetlab/tuning_settings.hpp"

#include <algorithm>
#include <cmath>

#include "resetlab/design.hpp"
#include "resetlab/errors.hpp"
#include "resetlab/format.hpp"
#include "resetlab/tuning_problem.hpp"

namespace resetlab {

namespace {

std::string variableNames() {
  std::string names;
  for (TuningVariable v : kTuningVariables) names += (names.empty() ? "" : ", ") + std::string(toString(v));
  return names;
}

bool appliesTo(TuningVariable v, ControllerKind kind) {
  if (kind == ControllerKind::ResetPid) return true;
  return v != TuningVariable::Gamma && v != TuningVariable::Alpha && v != TuningVariable::DerivativeRatio;
}

// The range a variable's bounds must lie in, as text for the message; empty if they do.
std::string outOfRange(TuningVariable v, const VariableBounds& b, const Design& design) {
  switch (v) {
    case TuningVariable::Gamma:
      return b.low > -1.0 && b.high <= 1.0 ? "" : "inside (-1, 1]";
    case TuningVariable::Crossover:
      if (!(b.low > 0.0)) return "> 0 Hz";
      return b.high <= design.samplingHz / 10.0
                 ? ""
                 : "at most f_s/10 = " + formatNumber(design.samplingHz / 10.0) + " Hz (a " +
                       formatNumber(design.samplingHz) + " Hz loop cannot realise more)";
    case TuningVariable::PhaseMargin:
      return b.low > 0.0 && b.high < 180.0 ? "" : "inside (0, 180) degrees";
    case TuningVariable::Alpha:
    case TuningVariable::IntegratorRatio:
    case TuningVariable::DerivativeRatio:
    case TuningVariable::LowPassRatio:
      return b.low > 0.0 ? "" : "> 0";
  }
  return "";
}

[[noreturn]] void fail(const std::string& key, const std::string& message) { throw InputError(key + ": " + message); }

// The name of a field in messages: "tuning.vary" in a file, "--vary" on the command line.
std::string field(const std::string& key, const std::string& name, const std::string& option) {
  return key.empty() ? option : key + "." + name;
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

void validateTuningSettings(const TuningSettings& s, const Design& design, const std::string& key) {
  const ControllerSpec* spec = nullptr;
  if (!s.controller.empty()) {
    spec = design.find(s.controller);
    if (!spec) fail(field(key, "controller", "--controller"), "the design has no controller named '" + s.controller + "'");
  }
  for (std::size_t i = 0; i < s.vary.size(); ++i) {
    const TuningVariable v = s.vary[i];
    if (std::find(s.vary.begin(), s.vary.begin() + static_cast<std::ptrdiff_t>(i), v) != s.vary.begin() + static_cast<std::ptrdiff_t>(i))
      fail(field(key, "vary", "--vary"), "'" + std::string(toString(v)) + "' is named twice");
    if (spec && !appliesTo(v, spec->kind))
      fail(field(key, "vary", "--vary"), "controller '" + spec->name + "' is a PID and has no " + toString(v) +
                              "; a PID can vary crossover, phase_margin, integrator_ratio, lowpass_ratio");
  }
  // No variables named: the defaults of the controller's kind (unknown without a controller).
  const std::vector<TuningVariable> varied = s.vary.empty() && spec ? defaultVariables(spec->kind) : s.vary;
  const auto varies = [&](TuningVariable v) {
    return (s.vary.empty() && !spec) || std::find(varied.begin(), varied.end(), v) != varied.end();
  };
  if (varies(TuningVariable::Gamma) && varies(TuningVariable::PhaseMargin))
    fail(field(key, "vary", "--vary"), "gamma and phase_margin cannot vary together: with γ a number the phase-margin target has no "
                        "effect (vary phase_margin to keep γ \"auto\", solved for it)");
  for (const auto& [v, b] : s.bounds) {
    const std::string k = field(key, "bounds." + std::string(toString(v)), "--bounds " + std::string(toString(v)));
    if (!varies(v)) fail(k, std::string(toString(v)) + " is not a varied variable; add it to the variables or drop its bounds");
    if (!std::isfinite(b.low) || !std::isfinite(b.high) || !(b.low < b.high))
      fail(k, "the bounds " + formatNumber(b.low) + ":" + formatNumber(b.high) + " are empty; expected LOW < HIGH");
    const std::string range = outOfRange(v, b, design);
    if (!range.empty())
      fail(k, "the bounds " + formatNumber(b.low) + ":" + formatNumber(b.high) + " must be " + range);
  }
  if (!(s.trackingWeight >= 0.0 && s.trackingWeight <= 1.0))
    fail(field(key, "weight", "--weight"), "must be in [0, 1], got " + formatNumber(s.trackingWeight));
  if (s.budget < 10 || s.budget > 1000000)
    fail(field(key, "budget", "--budget"), "must be a whole number of evaluations in [10, 1000000], got " + std::to_string(s.budget));
}

}  // namespace resetlab
