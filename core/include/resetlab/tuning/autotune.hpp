// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file autotune.hpp
/// Automatic tuning of one controller on the sampled loop (DESIGN §3.15): the decision variables
/// of tuning_settings.hpp within their bounds, the objective and score of tuning_objective.hpp,
/// the constraints of tuning_constraint.hpp, every candidate computed by the study pipeline
/// (tuning_candidate.hpp).
///
/// The search uses NLopt; nothing here is a hand-written optimiser:
///  1. the starting design is evaluated: it normalises the objective and is the "before";
///  2. a Latin-hypercube sample of the variables' unit cube from the seed (a quarter of the
///     budget, at least 2(d + 1) points for d variables; the start clamped into the bounds is
///     added when it lies outside them) maps the landscape and the Pareto front;
///  3. rounds of local searches with NLopt's Subplex (LN_SBPLX, Rowan 1990), a derivative-free
///     Nelder–Mead method on subspaces that tolerates the small steps the sampled runs put in
///     the objective (resets fall on samples). Each round starts up to 4 searches from the best
///     sampled points that are at least 0.1 apart (in the unit cube, on some axis) and shares the
///     remaining budget between them; rounds go on while budget and starts remain (at most 8).
/// Parallel and deterministic: the sample is one parallelFor, each round's searches another
/// (each search is sequential), and the pipeline's own runs nest inside on the same threads.
/// Every evaluation is kept at a fixed place (start, sample by index, then each round's searches
/// in turn), never in finish order, and ties go to the earlier place, so the same design, settings
/// and seed give the same result, bit for bit, on any number of threads.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "resetlab/design/design.hpp"
#include "resetlab/base/parallel.hpp"
#include "resetlab/study/study.hpp"
#include "resetlab/tuning/tuning_objective.hpp"
#include "resetlab/tuning/tuning_problem.hpp"

namespace resetlab {

/// What the progress callback is told.
struct AutotuneProgress {
  std::size_t evaluations = 0;  ///< evaluations finished so far
  std::size_t budget = 0;
  const TuningEvaluation* best = nullptr;        ///< the best so far (null until one is scored)
  std::shared_ptr<const StudyResult> bestStudy;  ///< its pipeline result, runs included
};

struct AutotuneOptions {
  /// Checked before every evaluation (and inside it, by the pipeline): once set, the search
  /// stops within one evaluation on each thread and the result is marked cancelled.
  const CancelFlag* cancel = nullptr;
  /// Called after every evaluation, from the search's threads, one call at a time. The best so
  /// far depends on the order evaluations finish in; the final result does not.
  std::function<void(const AutotuneProgress&)> progress;
};

/// How the search went.
struct SearchSummary {
  std::string method;                ///< "Latin-hypercube sample, then NLopt LN_SBPLX (Subplex) …"
  std::size_t sampleSize = 0;        ///< points of the sample (the clamped start included)
  std::size_t rounds = 0;            ///< rounds of local searches
  std::size_t localSearches = 0;     ///< local searches started, over all rounds
  std::size_t localEvaluations = 0;  ///< evaluations spent in them
  double seconds = 0.0;              ///< wall time of the whole tuning run
};

struct AutotuneResult {
  TuningProblem problem;  ///< the settings with every default filled in
  ObjectiveScale scale;   ///< what J is normalised by
  /// Every candidate evaluated, in the fixed order of the file comment; [0] is the starting
  /// design (with its own values, even when they lie outside the bounds).
  std::vector<TuningEvaluation> evaluations;
  /// The index in `evaluations` of the lowest score (the earliest of equal scores), among the
  /// candidates inside the bounds (the start only when it lies inside them).
  std::size_t best = 0;
  bool found = false;      ///< the best is feasible and the search was not cancelled
  bool cancelled = false;  ///< the cancel flag stopped the search
  /// The design with the best candidate's spec when found (γ written as a number when it was
  /// varied); the input design, unchanged, otherwise.
  Design tuned;
  /// The feasible evaluations that no other feasible one beats in both the RMS tracking error
  /// and the RMS error under noise, by increasing tracking error (indices into `evaluations`).
  std::vector<std::size_t> pareto;
  SearchSummary search;

  const TuningEvaluation& bestEvaluation() const { return evaluations.at(best); }
  const TuningEvaluation& start() const { return evaluations.at(0); }
};

/// Tunes the controller `settings.controller` of `design` (the design itself is not changed).
/// Throws InputError for settings that validateTuningSettings rejects, an unnamed controller, or
/// a scenario whose runs cannot be built. A search that finds no feasible candidate is not an
/// error: `found` is false and describeFailedConstraints says why.
AutotuneResult autotune(const Design& design, const TuningSettings& settings, const AutotuneOptions& options = {});

/// What keeps `e` from being feasible, for a message: the candidate's failure when it could not
/// be computed, otherwise each failed constraint with its value ("pm>=40 (32.1 °)"); empty when
/// feasible.
std::string describeFailedConstraints(const TuningEvaluation& e);

}  // namespace resetlab
