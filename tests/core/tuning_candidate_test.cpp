// SPDX-License-Identifier: GPL-3.0-or-later
// A tuning candidate gives what runStudy gives for the whole design with that spec, and the
// constraints read it as a control engineer would.
#include "resetlab/tuning/tuning_candidate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "resetlab/harmonics/closed_loop_harmonics.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"

namespace resetlab {
namespace {

const ControllerResult& fullStudyOf(const Design& d, const std::string& name, std::shared_ptr<const StudyResult>& keep) {
  StudyRequest request;
  request.timeDomain = true;
  keep = runStudy(d, request);
  return *keep->find(name);
}

void expectSame(const CandidateMetrics& m, const ControllerResult& c) {
  ASSERT_TRUE(m.computed) << m.failure;
  EXPECT_EQ(m.kp, c.kp);
  EXPECT_EQ(m.gamma, c.gamma);
  EXPECT_EQ(m.phaseMarginDeg, c.metrics.phaseMarginDeg);
  EXPECT_EQ(m.peakSensitivityDb, c.metrics.peakSensitivityDb);
  EXPECT_EQ(m.tracking, *c.tracking);
  EXPECT_EQ(m.precision, *c.noise);
  EXPECT_EQ(m.baseLinearStable, c.stability.baseLinearStable);
}

TEST(TuningCandidate, StartAndCandidatesMatchTheWholeDesignsStudy) {
  const Design design = paperDesign();
  const CandidateEvaluator evaluator(design, "reset_b", false);
  std::shared_ptr<const StudyResult> keep;
  expectSame(evaluator.start().metrics, fullStudyOf(design, "reset_b", keep));

  ControllerSpec spec = *design.find("reset_b");
  spec.parameters.set("alpha", 1.2);
  spec.parameters.set("gamma", -0.5);
  spec.crossoverHz = 230.0;
  const CandidateEvaluator::Outcome o = evaluator.evaluate(spec);
  expectSame(o.metrics, fullStudyOf(evaluator.designWith(spec), "reset_b", keep));
  EXPECT_EQ(evaluator.designWith(spec).controllers.size(), 3u);
}

TEST(TuningCandidate, AControllerThatRefersToAnotherIsTunedWithIt) {
  Design design = paperDesign();
  design.controllers[2].parameters.set("gain_rule", std::string("match_pid_hf"));
  design.controllers[2].parameters.set("reference", std::string("pid"));
  const CandidateEvaluator evaluator(design, "reset_b", false);
  ControllerSpec spec = design.controllers[2];
  spec.parameters.set("alpha", 0.9);
  std::shared_ptr<const StudyResult> keep;
  expectSame(evaluator.evaluate(spec).metrics, fullStudyOf(evaluator.designWith(spec), "reset_b", keep));
}

TEST(TuningCandidate, ADivergingCandidateIsNotComputed) {
  const Design design = paperDesign();
  const CandidateEvaluator evaluator(design, "reset_b", false);
  ControllerSpec spec = *design.find("reset_b");
  spec.parameters.set("gamma", 0.9);  // PM −13°: the tracking run diverges
  const CandidateMetrics m = evaluator.evaluate(spec).metrics;
  EXPECT_TRUE(m.tuned);
  EXPECT_FALSE(m.computed);
  EXPECT_NE(m.failure.find("diverged"), std::string::npos) << m.failure;
  const std::vector<ConstraintValue> c = checkConstraints({parseConstraint("no_divergence"), parseConstraint("pm>=40")}, m);
  EXPECT_FALSE(c[0].holds);
  EXPECT_EQ(c[0].violation, 1.0);
  EXPECT_FALSE(c[1].holds);
  EXPECT_NEAR(c[1].violation, 40.0 - *m.phaseMarginDeg, 1e-12);
}

TEST(TuningCandidate, AnUnreachablePhaseMarginIsNotTuned) {
  const Design design = paperDesign();
  const CandidateEvaluator evaluator(design, "reset_b", false);
  ControllerSpec spec = *design.find("reset_b");
  spec.phaseMarginDeg = 89.0;
  const CandidateMetrics m = evaluator.evaluate(spec).metrics;
  EXPECT_FALSE(m.tuned);
  EXPECT_NE(m.failure.find("unreachable"), std::string::npos) << m.failure;
  for (const ConstraintValue& c : checkConstraints(defaultConstraints(), m)) EXPECT_FALSE(c.holds);
}

TEST(TuningCandidate, ConstraintsReadTheMetrics) {
  CandidateMetrics m;
  m.tuned = m.computed = true;
  m.phaseMarginDeg = 45.0;
  m.peakSensitivityDb = 6.5;
  m.tracking = {20e-9, 40e-9};
  m.precision = {3e-9, 8e-9};
  m.hBeta = HBetaVerdict::NotCertified;
  const std::vector<ConstraintValue> c =
      checkConstraints({parseConstraint("pm>=40"), parseConstraint("peak_s_db<=6"), parseConstraint("gm_db>=6"),
                        parseConstraint("tracking_rms_nm<=25"), parseConstraint("precision_max_nm<=7"),
                        parseConstraint("h_beta"), parseConstraint("bandwidth_hz>=100")},
                       m);
  EXPECT_TRUE(c[0].holds);
  EXPECT_FALSE(c[1].holds);
  EXPECT_NEAR(c[1].violation, 0.5, 1e-12);
  EXPECT_TRUE(c[2].holds);  // no phase crossover: no gain margin to be too small
  EXPECT_FALSE(c[2].value);
  EXPECT_TRUE(c[3].holds);
  EXPECT_NEAR(*c[3].value, 20.0, 1e-9);
  EXPECT_FALSE(c[4].holds);
  EXPECT_NEAR(c[4].violation, 1.0, 1e-9);
  EXPECT_FALSE(c[5].holds);
  EXPECT_FALSE(c[6].holds);  // no bandwidth known
  EXPECT_EQ(c[6].violation, 100.0);
}

TEST(TuningCandidate, PseudoSensitivityOnlyWhenAsked) {
  const Design design = paperDesign();
  EXPECT_FALSE(CandidateEvaluator(design, "reset_b", false).start().metrics.peakPseudoSensitivityDb);
  const CandidateMetrics m = CandidateEvaluator(design, "reset_b", true).start().metrics;
  ASSERT_TRUE(m.peakPseudoSensitivityDb);
  EXPECT_TRUE(std::isfinite(*m.peakPseudoSensitivityDb));
  EXPECT_GT(*m.peakPseudoSensitivityDb, 0.0);
  // A linear controller has no harmonics: |S_∞| = |S_DF|.
  const CandidateMetrics pid = CandidateEvaluator(design, "pid", true).start().metrics;
  EXPECT_EQ(*pid.peakPseudoSensitivityDb, pid.peakSensitivityDb);
}

// The tuner's |S_∞| is the peak of the closed-loop harmonics (N = 15) over 80 log-spaced
// frequencies from 4ω_c/15 to 10ω_c, ω_c the controller's crossover: computed here from the
// harmonics' own function on that grid, beside the pipeline.
TEST(TuningCandidate, PseudoSensitivityIsThePeakOfTheHarmonicsAroundTheCrossover) {
  const Design design = paperDesign();
  std::shared_ptr<const StudyResult> keep;
  const ControllerResult& b = fullStudyOf(design, "reset_b", keep);
  const double wc = b.metrics.crossover.value_or(b.crossover);
  const ClosedLoopHarmonics h =
      closedLoopHarmonics(lureForm(b.controller, keep->plant), logspace(wc * 4.0 / 15.0, 10.0 * wc, 80), 15);
  const double peakDb = toDb(*std::max_element(h.pseudoSensitivity.begin(), h.pseudoSensitivity.end()));
  const CandidateMetrics m = CandidateEvaluator(design, "reset_b", true).start().metrics;
  ASSERT_TRUE(m.peakPseudoSensitivityDb);
  EXPECT_NEAR(*m.peakPseudoSensitivityDb, peakDb, 1e-9);
}

// The band is each controller's own: A at 150 Hz and B at 200 Hz get different grids.
TEST(TuningCandidate, TheHarmonicsBandFollowsEachCrossover) {
  StudyRequest request;
  request.harmonics = true;
  request.harmonicsBand = CrossoverBand{0.5, 4.0, 9};
  const std::shared_ptr<const StudyResult> study = runStudy(paperDesign(), request);
  for (const char* name : {"reset_a", "reset_b"}) {
    const ControllerResult& c = *study->find(name);
    ASSERT_TRUE(c.harmonics) << name;
    const double wc = c.metrics.crossover.value_or(c.crossover);
    ASSERT_EQ(c.harmonics->omega.size(), 9u) << name;
    EXPECT_NEAR(c.harmonics->omega.front(), 0.5 * wc, 1e-9 * wc) << name;
    EXPECT_NEAR(c.harmonics->omega.back(), 4.0 * wc, 1e-9 * wc) << name;
  }
  EXPECT_FALSE(study->find("pid")->harmonics);  // a linear controller has none
  request.harmonicsBand = CrossoverBand{2.0, 1.0, 9};
  EXPECT_THROW(runStudy(paperDesign(), request), InputError);
  request.harmonicsBand = CrossoverBand{0.5, 4.0, 9};
  request.harmonicsHz = std::vector<double>{100.0};
  EXPECT_THROW(runStudy(paperDesign(), request), InputError);
}

TEST(TuningCandidate, UnknownControllerIsBadInput) {
  EXPECT_THROW(CandidateEvaluator(paperDesign(), "reset_c", false), InputError);
}

}  // namespace
}  // namespace resetlab
