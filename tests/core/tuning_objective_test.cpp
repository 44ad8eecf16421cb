// SPDX-License-Identifier: GPL-3.0-or-later
// The normalised objective and the penalised score, by hand.
#include "resetlab/tuning/tuning_objective.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"

namespace resetlab {
namespace {

CandidateMetrics computed(double trackingRms, double precisionRms, double pm, double peakS) {
  CandidateMetrics m;
  m.tuned = m.computed = true;
  m.tracking = {trackingRms, 2 * trackingRms};
  m.precision = {precisionRms, 3 * precisionRms};
  m.phaseMarginDeg = pm;
  m.peakSensitivityDb = peakS;
  return m;
}

TuningProblem problem(TuningObjective objective, double weight = 0.5, PrecisionMeasure precision = PrecisionMeasure::Rms) {
  TuningSettings s;
  s.controller = "reset_b";
  s.objective = objective;
  s.trackingWeight = weight;
  s.precision = precision;
  return resolveTuningProblem(paperDesign(), s, -0.37);
}

TEST(TuningObjective, NormalisedByTheStart) {
  const CandidateMetrics start = computed(20e-9, 4e-9, 45, 3);
  const ObjectiveScale scale = objectiveScale(start, PrecisionMeasure::Rms, "the starting design");
  const CandidateMetrics m = computed(10e-9, 5e-9, 45, 3);
  EXPECT_NEAR(objectiveValue(m, problem(TuningObjective::Tracking).settings, scale), 0.5, 1e-12);
  EXPECT_NEAR(objectiveValue(m, problem(TuningObjective::Precision).settings, scale), 1.25, 1e-12);
  EXPECT_NEAR(objectiveValue(m, problem(TuningObjective::Weighted, 0.25).settings, scale), 0.25 * 0.5 + 0.75 * 1.25,
              1e-12);
  EXPECT_NEAR(objectiveValue(start, problem(TuningObjective::Weighted).settings, scale), 1.0, 1e-12);
  const ObjectiveScale maxScale = objectiveScale(start, PrecisionMeasure::Max, "the starting design");
  EXPECT_NEAR(objectiveValue(m, problem(TuningObjective::Precision, 0.5, PrecisionMeasure::Max).settings, maxScale),
              1.25, 1e-12);
  EXPECT_THROW(objectiveScale(CandidateMetrics{}, PrecisionMeasure::Rms, ""), DesignError);
}

TEST(TuningObjective, ScoreRanksFeasibleThenInfeasibleThenFailed) {
  const TuningProblem p = problem(TuningObjective::Tracking);  // pm>=40, peak_s_db<=6
  const ObjectiveScale scale{20e-9, 4e-9, "test"};
  const TuningEvaluation good = scoreCandidate({}, computed(30e-9, 4e-9, 45, 3), p, scale);
  EXPECT_TRUE(good.feasible);
  EXPECT_NEAR(good.score, 1.5, 1e-12);
  const TuningEvaluation bad = scoreCandidate({}, computed(10e-9, 4e-9, 37, 7.5), p, scale);
  EXPECT_FALSE(bad.feasible);
  ASSERT_TRUE(bad.objective);
  EXPECT_NEAR(bad.score, kInfeasibleScore + 3.0 + 1.5, 1e-9);
  CandidateMetrics diverged;
  diverged.tuned = true;
  diverged.failure = "reset_b: the tracking simulation diverged at t = 0.1 s";
  const TuningEvaluation failed = scoreCandidate({}, diverged, p, scale);
  EXPECT_FALSE(failed.objective);
  EXPECT_EQ(failed.score, kFailedScore);
  EXPECT_LT(good.score, bad.score);
  EXPECT_LT(bad.score, failed.score);
  // A huge objective stays below every infeasible score.
  EXPECT_LT(scoreCandidate({}, computed(1e-3, 4e-9, 45, 3), p, scale).score, kInfeasibleScore);
}

}  // namespace
}  // namespace resetlab
