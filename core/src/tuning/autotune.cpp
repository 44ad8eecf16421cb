// SPDX-License-Identifier: GPL-3.0-or-later
/// @file autotune.cpp
/// The tuner's search: the start, a Latin-hypercube sample, rounds of NLopt local searches, all
/// through the study pipeline and parallelFor, collected by index (autotune.hpp).
#include "resetlab/tuning/autotune.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/study/metric_table.hpp"
#include "resetlab/tuning/pareto.hpp"
#include "tuning_search.hpp"

namespace resetlab {

namespace {

constexpr std::size_t kSearchesPerRound = 4;
constexpr std::size_t kMaxRounds = 8;
constexpr double kMinStartDistance = 0.1;

// Tells the caller about every finished evaluation, one call at a time.
class ProgressReporter {
 public:
  ProgressReporter(const AutotuneOptions& options, std::size_t budget) : options_(options), budget_(budget) {}

  // `e` is null for an evaluation that cannot be scored yet (no normalisation so far).
  void finished(const TuningEvaluation* e, const std::shared_ptr<const StudyResult>& study) {
    if (!options_.progress) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    ++finished_;
    if (e && (!best_ || e->score < best_->score)) {
      best_ = *e;
      bestStudy_ = study;
    }
    AutotuneProgress p;
    p.evaluations = finished_;
    p.budget = budget_;
    p.best = best_ ? &*best_ : nullptr;
    p.bestStudy = bestStudy_;
    options_.progress(p);
  }

 private:
  const AutotuneOptions& options_;
  std::size_t budget_;
  std::mutex mutex_;
  std::size_t finished_ = 0;
  std::optional<TuningEvaluation> best_;
  std::shared_ptr<const StudyResult> bestStudy_;
};

std::vector<double> fromUnit(const TuningProblem& p, std::span<const double> u) {
  std::vector<double> values(p.variables.size());
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = p.variables[i].fromUnit(u[i]);
  return values;
}

std::vector<double> toUnit(const TuningProblem& p, std::span<const double> values) {
  std::vector<double> u(values.size());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = p.variables[i].toUnit(values[i]);
  return u;
}

bool insideBounds(const TuningProblem& p) {
  return std::all_of(p.variables.begin(), p.variables.end(),
                     [](const TuningVariableRange& v) { return v.start >= v.low && v.start <= v.high; });
}

double distance(std::span<const double> a, std::span<const double> b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

// The next round's starts: the best-scored computed candidates among `eligible`, each at least
// kMinStartDistance from every start so far, at most `count`; they join `used`.
std::vector<std::size_t> pickStarts(const std::vector<TuningEvaluation>& evaluations, std::vector<std::size_t> eligible,
                                    const TuningProblem& p, std::size_t count,
                                    std::vector<std::vector<double>>& used) {
  std::stable_sort(eligible.begin(), eligible.end(),
                   [&](std::size_t a, std::size_t b) { return evaluations[a].score < evaluations[b].score; });
  std::vector<std::size_t> starts;
  for (std::size_t i : eligible) {
    if (starts.size() == count) break;
    if (evaluations[i].score >= kFailedScore) break;
    const std::vector<double> u = toUnit(p, evaluations[i].values);
    const bool apart = std::all_of(used.begin(), used.end(),
                                   [&](const std::vector<double>& s) { return distance(u, s) >= kMinStartDistance; });
    if (!apart) continue;
    starts.push_back(i);
    used.push_back(u);
  }
  return starts;
}

}  // namespace

std::string describeFailedConstraints(const TuningEvaluation& e) {
  if (!e.metrics.computed) return e.metrics.failure.empty() ? "it could not be computed" : e.metrics.failure;
  std::string out;
  for (const ConstraintValue& c : e.constraints) {
    if (c.holds) continue;
    const char* unit = metricOf(c.constraint.quantity).unit;
    std::string value = !c.value ? "none"
                        : isCondition(c.constraint.quantity) ? "does not hold"
                                                             : formatNumber(*c.value, 4) + (*unit ? " " : "") + unit;
    out += (out.empty() ? "" : ", ") + toString(c.constraint) + " (" + value + ")";
  }
  return out;
}

AutotuneResult autotune(const Design& design, const TuningSettings& settings, const AutotuneOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  if (settings.controller.empty()) throw InputError("tuning: name the controller to tune");
  validateTuningSettings(settings, design, "tuning");
  const bool pseudo = std::any_of(settings.constraints.begin(), settings.constraints.end(), [](const TuningConstraint& c) {
    return c.quantity == ConstraintQuantity::PeakPseudoSensitivity;
  });
  const CandidateEvaluator evaluator(design, settings.controller, pseudo);
  AutotuneResult r;
  r.problem = resolveTuningProblem(design, settings, evaluator.start().metrics.gamma);
  r.tuned = design;
  const TuningProblem& p = r.problem;
  const std::size_t dimension = p.variables.size();
  const auto budget = static_cast<std::size_t>(p.settings.budget);
  const CancelFlag* cancel = options.cancel;
  ProgressReporter progress(options, budget);
  r.search.method = std::string("Latin-hypercube sample, then ") + tuning::localMethodName() +
                    " local searches from its best points";

  // 1. The starting design, with its own values.
  std::vector<double> startValues;
  for (const TuningVariableRange& v : p.variables) startValues.push_back(v.start);
  const bool startInside = insideBounds(p);
  std::optional<ObjectiveScale> scale;
  if (evaluator.start().metrics.computed)
    scale = objectiveScale(evaluator.start().metrics, p.settings.precision, "the starting design");
  r.evaluations.push_back(scoreCandidate(startValues, evaluator.start().metrics, p, scale.value_or(ObjectiveScale{})));
  progress.finished(scale ? &r.evaluations[0] : nullptr, evaluator.start().study);

  // 2. The sample (the start clamped into the bounds first, when it lies outside them).
  std::vector<std::vector<double>> points;
  if (!startInside) points.push_back(toUnit(p, p.startInBounds()));
  const std::size_t sampleSize = std::min(std::max(budget / 4, 2 * (dimension + 1)), budget - 1);
  for (std::vector<double>& u : tuning::latinHypercube(sampleSize - points.size(), dimension, p.settings.seed))
    points.push_back(std::move(u));
  // Only the metrics are kept: a candidate's runs are dropped as soon as it is scored.
  std::vector<CandidateMetrics> sampled(points.size());
  std::vector<char> done(points.size(), 0);
  parallelFor(
      points.size(),
      [&](std::size_t i) {
        const std::vector<double> values = fromUnit(p, points[i]);
        CandidateEvaluator::Outcome o = evaluator.evaluate(p.specAt(values), cancel);
        if (o.cancelled) return;
        done[i] = 1;
        sampled[i] = std::move(o.metrics);
        if (scale) {
          const TuningEvaluation e = scoreCandidate(values, sampled[i], p, *scale);
          progress.finished(&e, o.study);
        } else {
          progress.finished(nullptr, o.study);
        }
      },
      cancel);
  r.search.sampleSize = points.size();
  for (std::size_t i = 0; i < points.size() && !scale; ++i)
    if (done[i] && sampled[i].computed)
      scale = objectiveScale(sampled[i], p.settings.precision, "sample point " + std::to_string(i + 1) +
                                                                         " (the starting design has no runs)");
  r.scale = scale.value_or(ObjectiveScale{1.0, 1.0, "none: no candidate could be computed"});
  r.evaluations[0] = scoreCandidate(startValues, evaluator.start().metrics, p, r.scale);
  std::vector<std::size_t> eligible;  // in the bounds: the candidates the result may be
  if (startInside) eligible.push_back(0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!done[i]) continue;
    eligible.push_back(r.evaluations.size());
    r.evaluations.push_back(scoreCandidate(fromUnit(p, points[i]), std::move(sampled[i]), p, r.scale));
  }
  sampled.clear();
  const std::vector<std::size_t> startCandidates = eligible;

  // 3. Rounds of local searches from the best sampled points.
  std::vector<std::vector<double>> usedStarts;
  const std::size_t minPerSearch = 2 * (dimension + 1);
  while (scale && r.search.rounds < kMaxRounds && !isCancelled(cancel)) {
    const std::size_t remaining = budget - std::min(budget, r.evaluations.size());
    if (remaining < minPerSearch) break;
    const std::vector<std::size_t> starts = pickStarts(
        r.evaluations, startCandidates, p, std::min(kSearchesPerRound, remaining / minPerSearch), usedStarts);
    if (starts.empty()) break;
    const std::size_t perSearch = remaining / starts.size();
    std::vector<std::vector<TuningEvaluation>> runs(starts.size());
    parallelFor(
        starts.size(),
        [&](std::size_t k) {
          const auto objective = [&](std::span<const double> u) -> std::optional<double> {
            if (isCancelled(cancel)) return std::nullopt;
            std::vector<double> values = fromUnit(p, u);
            CandidateEvaluator::Outcome o = evaluator.evaluate(p.specAt(values), cancel);
            if (o.cancelled) return std::nullopt;
            runs[k].push_back(scoreCandidate(std::move(values), std::move(o.metrics), p, *scale));
            progress.finished(&runs[k].back(), o.study);
            return runs[k].back().score;
          };
          tuning::subplexSearch(toUnit(p, r.evaluations[starts[k]].values), perSearch, objective);
        },
        cancel);
    ++r.search.rounds;
    r.search.localSearches += starts.size();
    for (std::vector<TuningEvaluation>& run : runs) {
      r.search.localEvaluations += run.size();
      for (TuningEvaluation& e : run) {
        eligible.push_back(r.evaluations.size());
        r.evaluations.push_back(std::move(e));
      }
    }
  }
  r.cancelled = isCancelled(cancel);

  // 4. The best (the earliest of equal scores), the tuned design and the Pareto front.
  r.best = eligible.empty() ? 0 : eligible.front();
  for (std::size_t i : eligible)
    if (r.evaluations[i].score < r.evaluations[r.best].score) r.best = i;
  r.found = !r.cancelled && !eligible.empty() && r.evaluations[r.best].feasible;
  if (r.found) r.tuned = evaluator.designWith(p.specAt(r.evaluations[r.best].values));
  std::vector<std::size_t> feasible;
  std::vector<double> tracking, precision;
  for (std::size_t i = 0; i < r.evaluations.size(); ++i) {
    if (!r.evaluations[i].feasible) continue;
    feasible.push_back(i);
    tracking.push_back(r.evaluations[i].metrics.tracking.rms);
    precision.push_back(r.evaluations[i].metrics.precision.rms);
  }
  for (std::size_t k : paretoFront(tracking, precision)) r.pareto.push_back(feasible[k]);
  r.search.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return r;
}

}  // namespace resetlab
