// SPDX-License-Identifier: GPL-3.0-or-later
// The `tuning` object of a design file: the automatic tuner's settings.
#include "design_tuning_io.hpp"

#include <limits>

namespace resetlab::detail {

namespace {

// `what` with the key path in front: "design.json: tuning.vary[1]: unknown tuning variable …".
[[noreturn]] void failAt(const ObjectReader& r, const std::string& key, const std::exception& e) {
  throw InputError(r.source() + ": " + key + ": " + e.what());
}

std::vector<TuningVariable> readVariables(ObjectReader& r) {
  std::vector<TuningVariable> vary;
  const json& list = r.raw("vary");
  if (!list.is_array()) r.error(r.key("vary"), "an array of variable names", typeName(list));
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = r.key("vary") + "[" + std::to_string(i) + "]";
    if (!list[i].is_string()) r.error(key, "a variable name", typeName(list[i]));
    try {
      vary.push_back(parseTuningVariable(list[i].get<std::string>()));
    } catch (const InputError& e) {
      failAt(r, key, e);
    }
  }
  return vary;
}

std::map<TuningVariable, VariableBounds> readBounds(ObjectReader& r) {
  std::map<TuningVariable, VariableBounds> bounds;
  const json& object = r.raw("bounds");
  if (!object.is_object()) r.error(r.key("bounds"), "an object of [LOW, HIGH] by variable name", typeName(object));
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string key = r.key("bounds") + "." + it.key();
    TuningVariable v{};
    try {
      v = parseTuningVariable(it.key());
    } catch (const InputError& e) {
      failAt(r, key, e);
    }
    const json& b = it.value();
    if (!b.is_array() || b.size() != 2 || !b[0].is_number() || !b[1].is_number())
      r.error(key, "[LOW, HIGH], two numbers", b.dump());
    bounds[v] = {b[0].get<double>(), b[1].get<double>()};
  }
  return bounds;
}

std::vector<TuningConstraint> readConstraints(ObjectReader& r) {
  std::vector<TuningConstraint> constraints;
  const json& list = r.raw("constraints");
  if (!list.is_array()) r.error(r.key("constraints"), "an array of constraint expressions", typeName(list));
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = r.key("constraints") + "[" + std::to_string(i) + "]";
    if (!list[i].is_string()) r.error(key, "a constraint expression such as \"pm>=40\"", typeName(list[i]));
    try {
      constraints.push_back(parseConstraint(list[i].get<std::string>()));
    } catch (const InputError& e) {
      failAt(r, key, e);
    }
  }
  return constraints;
}

}  // namespace

TuningSettings readTuning(ObjectReader& r) {
  TuningSettings s;
  s.controller = r.string("controller", s.controller);
  s.objective = parseTuningObjective(r.choice("objective", toString(s.objective), {"tracking", "precision", "weighted"}));
  s.precision = parsePrecisionMeasure(r.choice("precision", toString(s.precision), {"rms", "max"}));
  s.trackingWeight = r.number("weight", s.trackingWeight);
  if (r.has("vary")) s.vary = readVariables(r);
  if (r.has("bounds")) s.bounds = readBounds(r);
  if (r.has("constraints")) s.constraints = readConstraints(r);
  const long long seed = r.integer("seed", static_cast<long long>(s.seed));
  if (seed < 0) r.error(r.key("seed"), ">= 0", std::to_string(seed));
  s.seed = static_cast<std::uint64_t>(seed);
  const long long budget = r.integer("budget", s.budget);
  if (budget < 0 || budget > std::numeric_limits<int>::max()) r.error(r.key("budget"), "a whole number in [10, 1000000]", std::to_string(budget));
  s.budget = static_cast<int>(budget);
  r.finish();
  return s;
}

nlohmann::ordered_json tuningJson(const TuningSettings& s) {
  using ordered = nlohmann::ordered_json;
  ordered j = ordered::object();
  if (!s.controller.empty()) j["controller"] = s.controller;
  j["objective"] = toString(s.objective);
  j["precision"] = toString(s.precision);
  j["weight"] = s.trackingWeight;
  ordered vary = ordered::array();
  for (const TuningVariable& v : s.vary) vary.push_back(v);
  j["vary"] = vary;
  ordered bounds = ordered::object();
  for (const auto& [v, b] : s.bounds) bounds[v] = ordered::array({b.low, b.high});
  j["bounds"] = bounds;
  ordered constraints = ordered::array();
  for (const TuningConstraint& c : s.constraints) constraints.push_back(toString(c));
  j["constraints"] = constraints;
  j["seed"] = s.seed;
  j["budget"] = s.budget;
  return j;
}

}  // namespace resetlab::detail
