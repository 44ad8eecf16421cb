// SPDX-License-Identifier: GPL-3.0-or-later
/// @file tuning_objective.cpp
/// The tuner's normalised objective and penalised score.
#include "resetlab/tuning/tuning_objective.hpp"

#include <algorithm>
#include <cmath>

#include "resetlab/base/errors.hpp"

namespace resetlab {

namespace {

// Errors below this (metres) are taken as this, so that a normalisation never divides by zero.
constexpr double kSmallestError = 1e-15;

}  // namespace

double precisionError(const CandidateMetrics& metrics, PrecisionMeasure precision) {
  return precision == PrecisionMeasure::Rms ? metrics.precision.rms : metrics.precision.max;
}

ObjectiveScale objectiveScale(const CandidateMetrics& metrics, PrecisionMeasure precision, std::string source) {
  if (!metrics.computed) throw DesignError("the objective cannot be normalised by a candidate without runs");
  ObjectiveScale s;
  s.tracking = std::max(metrics.tracking.rms, kSmallestError);
  s.precision = std::max(precisionError(metrics, precision), kSmallestError);
  s.source = std::move(source);
  return s;
}

double objectiveValue(const CandidateMetrics& m, const TuningSettings& settings, const ObjectiveScale& scale) {
  const double tracking = m.tracking.rms / scale.tracking;
  const double precision = precisionError(m, settings.precision) / scale.precision;
  switch (settings.objective) {
    case TuningObjective::Tracking: return tracking;
    case TuningObjective::Precision: return precision;
    case TuningObjective::Weighted: break;
  }
  return settings.trackingWeight * tracking + (1.0 - settings.trackingWeight) * precision;
}

TuningEvaluation scoreCandidate(std::vector<double> values, CandidateMetrics metrics, const TuningProblem& problem,
                                const ObjectiveScale& scale) {
  TuningEvaluation e;
  e.values = std::move(values);
  e.constraints = checkConstraints(problem.settings.constraints, metrics);
  if (metrics.computed) {
    const double j = objectiveValue(metrics, problem.settings, scale);
    if (std::isfinite(j)) e.objective = j;
  }
  if (e.objective) {
    double violation = 0.0;
    for (const ConstraintValue& c : e.constraints) violation += c.violation;
    e.feasible = violation == 0.0 && std::all_of(e.constraints.begin(), e.constraints.end(),
                                                 [](const ConstraintValue& c) { return c.holds; });
    e.score = e.feasible ? std::min(*e.objective, kInfeasibleScore - 1.0)
                         : kInfeasibleScore + std::min(violation, 1.0e5 - kInfeasibleScore);
  }
  e.metrics = std::move(metrics);
  return e;
}

}  // namespace resetlab
