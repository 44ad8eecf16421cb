// SPDX-License-Identifier: GPL-3.0-or-later
/// @file autotune_export.cpp
/// The tuner's result as JSON and its Pareto front as CSV.
#include "resetlab/tuning/autotune_export.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace resetlab {

using json = nlohmann::ordered_json;

namespace {

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json optionalNumber(const std::optional<double>& v) { return v ? number(*v) : json(nullptr); }

// The variable's design-file key: "crossover_hz", "phase_margin_deg", "gamma".
std::string columnName(const TuningVariable& v) {
  const ParameterDescriptor* d = tuningParameter(v);
  return d ? d->key : v;
}

json valuesJson(const TuningProblem& p, const std::vector<double>& values) {
  json o = json::object();
  for (std::size_t i = 0; i < p.variables.size() && i < values.size(); ++i)
    o[columnName(p.variables[i].variable)] = number(values[i]);
  return o;
}

json candidateJson(const AutotuneResult& r, std::size_t index) {
  const TuningEvaluation& e = r.evaluations.at(index);
  const CandidateMetrics& m = e.metrics;
  json o;
  o["evaluation"] = index;
  o["values"] = valuesJson(r.problem, e.values);
  o["feasible"] = e.feasible;
  o["objective"] = optionalNumber(e.objective);
  o["score"] = number(e.score);
  o["failure"] = m.computed ? json(nullptr) : json(m.failure);
  o["kp"] = m.tuned ? number(m.kp) : json(nullptr);
  o["gamma"] = optionalNumber(m.gamma);
  o["phase_margin_deg"] = optionalNumber(m.phaseMarginDeg);
  o["gain_margin_db"] = optionalNumber(m.gainMarginDb);
  o["bandwidth_hz"] = optionalNumber(m.bandwidthHz);
  o["peak_sensitivity_db"] = m.tuned ? number(m.peakSensitivityDb) : json(nullptr);
  o["peak_pseudo_sensitivity_db"] = optionalNumber(m.peakPseudoSensitivityDb);
  o["stability"] = {{"base_linear", m.baseLinearStable}, {"h_beta", toString(m.hBeta)}};
  const auto errors = [&](const ErrorSummary& s) {
    return m.computed ? json{{"rms_nm", number(s.rms * 1e9)}, {"max_nm", number(s.max * 1e9)}} : json(nullptr);
  };
  o["tracking"] = errors(m.tracking);
  o["noise"] = errors(m.precision);
  json constraints = json::array();
  for (const ConstraintValue& c : e.constraints)
    constraints.push_back({{"expression", toString(c.constraint)}, {"value", optionalNumber(c.value)}, {"holds", c.holds}});
  o["constraints"] = constraints;
  return o;
}

}  // namespace

std::string autotuneJson(const AutotuneResult& r) {
  const TuningProblem& p = r.problem;
  const TuningSettings& s = p.settings;
  json doc;
  doc["schema"] = kTuneSchema;
  doc["design"] = r.tuned.name;
  doc["controller"] = s.controller;
  doc["found"] = r.found;
  doc["cancelled"] = r.cancelled;
  const bool precisionRms = s.precision == PrecisionMeasure::Rms;
  doc["objective"] = {{"kind", toString(s.objective)},
                      {"precision", toString(s.precision)},
                      {"tracking_weight", number(s.trackingWeight)},
                      {"normalised_by",
                       {{"tracking_rms_nm", number(r.scale.tracking * 1e9)},
                        {precisionRms ? "precision_rms_nm" : "precision_max_nm", number(r.scale.precision * 1e9)},
                        {"source", r.scale.source}}}};
  json variables = json::array();
  const TuningEvaluation& best = r.bestEvaluation();
  for (std::size_t i = 0; i < p.variables.size(); ++i) {
    const TuningVariableRange& v = p.variables[i];
    variables.push_back({{"name", v.variable},
                         {"unit", unitOf(v.variable)},
                         {"low", number(v.low)},
                         {"high", number(v.high)},
                         {"scale", v.logarithmic ? "log" : "linear"},
                         {"start", number(v.start)},
                         {"tuned", r.found ? number(best.values.at(i)) : json(nullptr)}});
  }
  doc["variables"] = variables;
  json constraints = json::array();
  for (const TuningConstraint& c : s.constraints) constraints.push_back(toString(c));
  doc["constraints"] = constraints;
  doc["start"] = candidateJson(r, 0);
  doc["best"] = candidateJson(r, r.best);
  doc["search"] = {{"method", r.search.method},
                   {"seed", s.seed},
                   {"budget", s.budget},
                   {"evaluations", r.evaluations.size()},
                   {"sample_size", r.search.sampleSize},
                   {"rounds", r.search.rounds},
                   {"local_searches", r.search.localSearches},
                   {"local_evaluations", r.search.localEvaluations},
                   {"seconds", number(r.search.seconds)}};
  json front = json::array();
  for (std::size_t i : r.pareto) {
    const TuningEvaluation& e = r.evaluations[i];
    front.push_back({{"evaluation", i},
                     {"tracking_rms_nm", number(e.metrics.tracking.rms * 1e9)},
                     {"precision_rms_nm", number(e.metrics.precision.rms * 1e9)},
                     {"tracking_max_nm", number(e.metrics.tracking.max * 1e9)},
                     {"precision_max_nm", number(e.metrics.precision.max * 1e9)},
                     {"objective", optionalNumber(e.objective)},
                     {"values", valuesJson(p, e.values)}});
  }
  doc["pareto"] = front;
  return doc.dump(2) + "\n";
}

std::string paretoCsv(const AutotuneResult& r) {
  std::string out = "tracking_rms_nm,precision_rms_nm,tracking_max_nm,precision_max_nm,objective";
  for (const TuningVariableRange& v : r.problem.variables) out += "," + columnName(v.variable);
  out += "\n";
  char buffer[64];
  const auto cell = [&](double v) {
    std::snprintf(buffer, sizeof buffer, "%.10g", v);
    return std::string(buffer);
  };
  for (std::size_t i : r.pareto) {
    const TuningEvaluation& e = r.evaluations[i];
    const CandidateMetrics& m = e.metrics;
    out += cell(m.tracking.rms * 1e9) + "," + cell(m.precision.rms * 1e9) + "," + cell(m.tracking.max * 1e9) + "," +
           cell(m.precision.max * 1e9) + "," + cell(e.objective.value_or(0.0));
    for (double v : e.values) out += "," + cell(v);
    out += "\n";
  }
  return out;
}

}  // namespace resetlab
