// SPDX-License-Identifier: GPL-3.0-or-later
/// @file tuning_settings.cpp
/// Names of the tuner's variables (its structures' tunable parameters) and objectives, and the
/// variables varied by default.
/// Their check against a design is design_validation.cpp's.
#include "resetlab/design/tuning_settings.hpp"

#include <algorithm>
#include <cmath>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/structures/structure_registry.hpp"

namespace resetlab {

namespace {

std::string variableNames() {
  std::string names;
  for (const std::string& v : tuningVariableNames()) names += (names.empty() ? "" : ", ") + v;
  return names;
}

}  // namespace

TuningVariable parseTuningVariable(const std::string& name) {
  if (tuningParameter(name)) return name;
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

const ParameterDescriptor* tuningParameter(const TuningVariable& v, const std::string& kind) {
  if (!kind.empty()) {
    const Structure* s = findStructure(kind);
    return s ? s->tuningVariable(v) : nullptr;
  }
  for (const Structure* s : structures())
    if (const ParameterDescriptor* d = s->tuningVariable(v)) return d;
  return nullptr;
}

std::string unitOf(const TuningVariable& v) {
  const ParameterDescriptor* d = tuningParameter(v);
  return d ? d->unit : std::string();
}

std::string symbolOf(const TuningVariable& v) {
  const ParameterDescriptor* d = tuningParameter(v);
  return d ? d->symbol : v;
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

std::vector<TuningVariable> defaultVariables(const ControllerSpec& spec) {
  return structureOf(spec).info().defaultTuningVariables;
}

}  // namespace resetlab
