// SPDX-License-Identifier: GPL-3.0-or-later
// Study integration of the time-domain experiments (DESIGN §3.8–3.10, §4).
#include "resetlab/time_domain.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "resetlab/errors.hpp"

namespace resetlab {
namespace {

TEST(TimeDomain, CaseNamesRoundTrip) {
  EXPECT_STREQ(toString(SimulationCase::Tracking), "tracking");
  EXPECT_STREQ(toString(SimulationCase::Noise), "noise");
  EXPECT_EQ(parseSimulationCase("tracking"), SimulationCase::Tracking);
  EXPECT_EQ(parseSimulationCase("noise"), SimulationCase::Noise);
  EXPECT_THROW(parseSimulationCase("Tracking"), InputError);
  EXPECT_THROW(parseSimulationCase(""), InputError);
}

// e = [1, −2, 3, −4]; after sample 2: RMS = √((9 + 16)/2) = √12.5, max 4.
TEST(TimeDomain, TrackingErrorIsOverTheSamplesAfterTheFirstMove) {
  SimulationResult r;
  r.e = {1.0, -2.0, 3.0, -4.0};
  const ErrorSummary s = trackingError(r, 2);
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  const ErrorSummary all = trackingError(r, 0);
  EXPECT_DOUBLE_EQ(all.rms, std::sqrt(30.0 / 4.0));
  EXPECT_THROW(trackingError(r, 4), InputError);
  r.diverged = true;
  EXPECT_THROW(trackingError(r, 0), InputError);
}

// t = 0, 0.1, …, 0.4 and window 0.2: the samples at t = 0.2, 0.3, 0.4, e = 3, −4, 5:
// RMS = √(50/3), max 5.
TEST(TimeDomain, SettledErrorIsOverTheLastWindow) {
  SimulationResult r;
  r.t = {0.0, 0.1, 0.2, 0.3, 0.4};
  r.e = {10.0, 10.0, 3.0, -4.0, 5.0};
  const ErrorSummary s = settledError(r, 0.2);
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt(50.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  EXPECT_DOUBLE_EQ(settledError(r, 10.0).max, 10.0);
  EXPECT_THROW(settledError(r, 0.0), InputError);
  EXPECT_THROW(settledError(SimulationResult{}, 0.2), InputError);
}

// Hand-made runs: t = 0, 0.1, 0.2, 0.3 with e = 1, −2, 3, −4.
RunOutcome finishedRun() {
  RunOutcome run;
  run.result.emplace();
  run.result->t = {0.0, 0.1, 0.2, 0.3};
  run.result->e = {1.0, -2.0, 3.0, -4.0};
  return run;
}

RunOutcome divergedRun(double at) {
  RunOutcome run;
  run.result.emplace();
  run.result->diverged = true;
  run.result->divergenceTime = at;
  return run;
}

RunOutcome failedRun(const std::string& why) {
  RunOutcome run;
  run.error = why;
  return run;
}

ControllerResult namedController() {
  ControllerResult c;
  c.spec.name = "reset_a";
  c.tracking = ErrorSummary{9.0, 9.0};  // stale summaries of an earlier run
  return c;
}

// Both runs finished: tracking after sample 2 gives RMS √12.5, max 4; the last 0.15 s of the
// noise run are t = 0.2, 0.3: the same samples.
TEST(SummariseRuns, FinishedRunsGiveBothSummaries) {
  ControllerResult c = namedController();
  summariseRuns(c, finishedRun(), finishedRun(), 2, 0.15);
  ASSERT_FALSE(c.timeDomainError) << *c.timeDomainError;
  ASSERT_TRUE(c.tracking && c.noise);
  EXPECT_DOUBLE_EQ(c.tracking->rms, std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(c.tracking->max, 4.0);
  EXPECT_DOUBLE_EQ(c.noise->rms, std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(c.noise->max, 4.0);
}

TEST(SummariseRuns, TheFirstFailureInRunOrderIsReported) {
  struct Case {
    RunOutcome tracking, noise;
    const char* message;
  };
  const Case cases[] = {
      {failedRun("no reference"), divergedRun(0.5), "reset_a: no reference"},
      {divergedRun(0.01234), failedRun("no noise"), "reset_a: the tracking simulation diverged at t = 0.0123 s"},
      {finishedRun(), failedRun("no noise"), "reset_a: no noise"},
      {finishedRun(), divergedRun(2.5), "reset_a: the noise simulation diverged at t = 2.5000 s"},
      {finishedRun(), RunOutcome{}, "reset_a: the noise simulation did not run"},
      // A summary that cannot be formed: the first move ends after the run.
      {[] {
         RunOutcome r = finishedRun();
         r.result->e.resize(2);
         return r;
       }(),
       finishedRun(), "reset_a: tracking error: the first move ends at sample 2 but the run has only 2 samples"},
  };
  for (const Case& k : cases) {
    ControllerResult c = namedController();
    summariseRuns(c, k.tracking, k.noise, 2, 0.15);
    ASSERT_TRUE(c.timeDomainError) << k.message;
    EXPECT_EQ(*c.timeDomainError, k.message);
    EXPECT_FALSE(c.tracking) << k.message;
    EXPECT_FALSE(c.noise) << k.message;
  }
}

class TimeDomainPaperStudy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { study_ = new StudyResult(tuneAndAnalyse(paperDesign())); }
  static void TearDownTestSuite() {
    delete study_;
    study_ = nullptr;
  }
  static StudyResult* study_;
};
StudyResult* TimeDomainPaperStudy::study_ = nullptr;

TEST_F(TimeDomainPaperStudy, AddTimeDomainFillsEveryController) {
  StudyResult s = *study_;
  addTimeDomain(s);
  ASSERT_EQ(s.controllers.size(), 3u);
  for (const ControllerResult& c : s.controllers) {
    ASSERT_TRUE(c.ok()) << c.spec.name << ": " << c.error.value_or("");
    ASSERT_FALSE(c.timeDomainError) << *c.timeDomainError;
    ASSERT_TRUE(c.tracking && c.noise) << c.spec.name;
    for (const ErrorSummary& e : {*c.tracking, *c.noise}) {
      EXPECT_TRUE(std::isfinite(e.rms) && std::isfinite(e.max)) << c.spec.name;
      EXPECT_GT(e.rms, 0.0) << c.spec.name;
      EXPECT_LE(e.rms, e.max) << c.spec.name;
      EXPECT_LT(e.max, 1e-6) << c.spec.name;
    }
  }
}

// addTimeDomain's numbers are those of the runs simulateTracking and simulateNoise return.
TEST_F(TimeDomainPaperStudy, SummariesEqualTheRecordedRuns) {
  StudyResult s = *study_;
  addTimeDomain(s);
  const SampledTrajectory ref = trackingReference(s.design);
  for (const ControllerResult& c : s.controllers) {
    const ErrorSummary t = trackingError(simulateTracking(s, c), ref.firstMoveEnd);
    const ErrorSummary n = settledError(simulateNoise(s, c), s.design.scenario.noise.window);
    EXPECT_DOUBLE_EQ(c.tracking->rms, t.rms) << c.spec.name;
    EXPECT_DOUBLE_EQ(c.tracking->max, t.max) << c.spec.name;
    EXPECT_DOUBLE_EQ(c.noise->rms, n.rms) << c.spec.name;
    EXPECT_DOUBLE_EQ(c.noise->max, n.max) << c.spec.name;
  }
}

TEST_F(TimeDomainPaperStudy, TrackingRunFollowsTheTriangleWave) {
  const ControllerResult& a = *study_->find("reset_a");
  const SimulationResult r = simulateTracking(*study_, a);
  const SampledTrajectory ref = trackingReference(study_->design);
  ASSERT_FALSE(r.diverged);
  EXPECT_EQ(r.r, ref.position);
  EXPECT_GT(r.resetCount, 0u);
  // The design's trajectory reaches ±400 nm; the stage follows to within a fraction of it.
  EXPECT_NEAR(*std::max_element(r.y.begin(), r.y.end()), 400e-9, 100e-9);
  EXPECT_EQ(simulate(*study_, a, SimulationCase::Tracking).y, r.y);
}

TEST_F(TimeDomainPaperStudy, NoiseRunHasZeroReferenceAndTheDesignDuration) {
  const ControllerResult& pid = *study_->find("pid");
  const SimulationResult r = simulateNoise(*study_, pid);
  ASSERT_EQ(r.t.size(), 20001u);  // 1 s at 20 kHz, t = 0 … 1 s
  EXPECT_DOUBLE_EQ(r.t.back(), 1.0);
  for (double v : r.r) ASSERT_EQ(v, 0.0);
  EXPECT_EQ(r.resetCount, 0u);
  EXPECT_EQ(simulate(*study_, pid, SimulationCase::Noise).y, r.y);
}

// One set of inputs serves every controller: the runs equal those that build their own inputs.
TEST_F(TimeDomainPaperStudy, SharedInputsGiveTheSameRuns) {
  const TimeDomainInputs inputs = timeDomainInputs(study_->design);
  EXPECT_EQ(inputs.firstMoveEnd, trackingReference(study_->design).firstMoveEnd);
  EXPECT_TRUE(inputs.source.controllers.empty());
  for (const ControllerResult& c : study_->controllers) {
    EXPECT_EQ(simulate(*study_, c, SimulationCase::Tracking, inputs).e, simulateTracking(*study_, c).e) << c.spec.name;
    EXPECT_EQ(simulate(*study_, c, SimulationCase::Noise, inputs).e, simulateNoise(*study_, c).e) << c.spec.name;
  }
}

TEST_F(TimeDomainPaperStudy, InputsAreBuiltForTheStageRateAndScenarioOnly) {
  const Design& d = study_->design;
  const TimeDomainInputs inputs = timeDomainInputs(d);
  Design controllers = d;
  controllers.controllers.front().crossoverHz = 120.0;
  controllers.scenario.noise.window = 0.25;  // summaries only
  controllers.scenario.identification.points = 7;
  controllers.probes.highHz = 1000.0;
  EXPECT_TRUE(inputs.builtFor(controllers));
  std::vector<Design> others(6, d);
  others[0].plant.damping *= 2.0;
  others[1].samplingHz = 10000.0;
  others[2].scenario.trajectory.amplitude = 200e-9;
  others[3].scenario.feedforward.kind = FeedforwardKind::None;
  others[4].scenario.noise.seed = 2;
  others[5].scenario.noise.duration = 0.5;
  for (const Design& o : others) EXPECT_FALSE(inputs.builtFor(o));
  StudyResult slower = *study_;
  slower.design.samplingHz = 10000.0;
  EXPECT_THROW(simulate(slower, slower.controllers.front(), SimulationCase::Noise, inputs), InputError);
}

TEST_F(TimeDomainPaperStudy, DivergedRunIsReportedWithItsTime) {
  StudyResult s = *study_;
  ControllerResult& pid = s.controllers.front();
  ASSERT_EQ(pid.spec.name, "pid");
  pid.controller.linearPart = 100.0 * pid.controller.linearPart;
  s.controllers[1].error = "reset_a: cannot be tuned";
  addTimeDomain(s);
  ASSERT_TRUE(pid.timeDomainError.has_value());
  EXPECT_EQ(pid.timeDomainError->rfind("pid: the tracking simulation diverged at t = ", 0), 0u) << *pid.timeDomainError;
  EXPECT_NE(pid.timeDomainError->find(" s"), std::string::npos);
  EXPECT_FALSE(pid.tracking);
  EXPECT_FALSE(pid.noise);
  EXPECT_FALSE(s.controllers[1].tracking);  // not ok(): skipped
  EXPECT_FALSE(s.controllers[1].timeDomainError);
  EXPECT_TRUE(s.controllers[2].tracking);
  EXPECT_THROW(simulateTracking(s, s.controllers[1]), DesignError);
}

TEST_F(TimeDomainPaperStudy, IdentifyUsesTheDesignGrid) {
  IdentificationOptions o;
  const IdentificationResult r = identify(*study_, *study_->find("reset_a"), o);
  ASSERT_EQ(r.omega.size(), 40u);
  for (std::size_t i = 0; i < r.omega.size(); ++i) {
    EXPECT_EQ(r.diverged[i], 0) << radPerSecToHz(r.omega[i]) << " Hz";
    EXPECT_TRUE(std::isfinite(std::abs(r.sensitivity[i])));
  }
}

}  // namespace
}  // namespace resetlab
