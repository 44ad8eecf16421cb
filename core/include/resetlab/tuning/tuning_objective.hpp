// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file tuning_objective.hpp
/// The objective of the automatic tuner and the penalised score its search minimises.
///
/// Objective J, normalised by the starting design (ObjectiveScale), so that J = 1 at the start
/// and the two errors of the weighted sum count in proportion to what the start achieved:
///   tracking   J = e_track / e_track,0                     (RMS tracking error)
///   precision  J = e_prec / e_prec,0                       (RMS, or max, error under noise)
///   weighted   J = w·e_track/e_track,0 + (1 − w)·e_prec/e_prec,0
///
/// Score (what the search minimises; always finite, never NaN):
///   min(J, 999)               at a feasible candidate (computed, every constraint holds)
///   1000 + Σ violations       at a computed candidate that breaks constraints (at most 10⁵;
///                             violations in the constraints' units, 1 per failed condition)
///   10⁶                       at a candidate that cannot be computed (tuning fails, a run
///                             diverges)
/// so every feasible candidate ranks before every infeasible one, and among infeasible ones the
/// search is led towards the constraints.
#include <optional>
#include <string>
#include <vector>

#include "resetlab/tuning/tuning_candidate.hpp"
#include "resetlab/tuning/tuning_problem.hpp"

namespace resetlab {

inline constexpr double kInfeasibleScore = 1000.0;
inline constexpr double kFailedScore = 1.0e6;

/// The errors J is normalised by, in metres, and which design gave them.
struct ObjectiveScale {
  double tracking = 1.0;   ///< RMS tracking error
  double precision = 1.0;  ///< RMS or max error under noise (as the settings measure it)
  std::string source;      ///< "the starting design", or the candidate used when it failed
};

/// The scale of a computed candidate's errors. Throws DesignError if it was not computed.
ObjectiveScale objectiveScale(const CandidateMetrics& metrics, PrecisionMeasure precision, std::string source);

/// The precision error the settings measure (RMS or max), metres.
double precisionError(const CandidateMetrics& metrics, PrecisionMeasure precision);

/// J of a computed candidate (see the file comment).
double objectiveValue(const CandidateMetrics& metrics, const TuningSettings& settings, const ObjectiveScale& scale);

/// One evaluated candidate, scored.
struct TuningEvaluation {
  std::vector<double> values;  ///< one per variable, in its unit
  CandidateMetrics metrics;
  std::vector<ConstraintValue> constraints;
  bool feasible = false;            ///< computed, and every constraint holds
  std::optional<double> objective;  ///< J, when computed
  double score = kFailedScore;
};

/// Scores `metrics` for the problem (the file comment's rule).
TuningEvaluation scoreCandidate(std::vector<double> values, CandidateMetrics metrics, const TuningProblem& problem,
                                const ObjectiveScale& scale);

}  // namespace resetlab
