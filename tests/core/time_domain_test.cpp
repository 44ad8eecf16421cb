// SPDX-License-Identifier: GPL-3.0-or-later
// The time-domain experiments and the one rule that summarises their runs (DESIGN §3.8–3.10, §4).
#include "resetlab/simulation/time_domain.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"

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

// e = [1, −2, 3, −4]: the window [1, 2] gives RMS = √((4 + 9)/2) = √6.5, max 3; [0, 3] all four
// samples: RMS = √(30/4), max 4; a one-sample window its |e|.
TEST(TimeDomain, TrackingErrorIsOverItsWindowOnly) {
  SimulationResult r;
  r.e = {1.0, -2.0, 3.0, -4.0};
  const ErrorSummary s = trackingError(r, 1, 2);
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt(6.5));
  EXPECT_DOUBLE_EQ(s.max, 3.0);
  const ErrorSummary all = trackingError(r, 0, 3);
  EXPECT_DOUBLE_EQ(all.rms, std::sqrt(30.0 / 4.0));
  EXPECT_DOUBLE_EQ(all.max, 4.0);
  EXPECT_DOUBLE_EQ(trackingError(r, 3, 3).rms, 4.0);
  EXPECT_THROW(trackingError(r, 2, 4), InputError);  // beyond the run
  EXPECT_THROW(trackingError(r, 2, 1), InputError);  // an empty window
  r.diverged = true;
  EXPECT_THROW(trackingError(r, 0, 3), InputError);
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

// The tracking window of the hand-made runs: samples 2 to 3.
TimeDomainInputs windowFromSample2() {
  TimeDomainInputs in;
  in.firstMoveEnd = 2;
  in.lastMoveEnd = 3;
  return in;
}

// Both runs finished: tracking over samples 2, 3 gives RMS √12.5, max 4; the last 0.15 s of the
// noise run are t = 0.2, 0.3: the same samples.
TEST(SummariseRuns, FinishedRunsGiveBothSummaries) {
  const RunSummaries s = summariseRuns("reset_a", finishedRun(), finishedRun(), windowFromSample2(), 0.15);
  ASSERT_FALSE(s.error) << *s.error;
  ASSERT_TRUE(s.tracking && s.noise);
  EXPECT_DOUBLE_EQ(s.tracking->rms, std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(s.tracking->max, 4.0);
  EXPECT_DOUBLE_EQ(s.noise->rms, std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(s.noise->max, 4.0);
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
      // A summary that cannot be formed: the window ends after the run.
      {[] {
         RunOutcome r = finishedRun();
         r.result->e.resize(3);
         return r;
       }(),
       finishedRun(), "reset_a: tracking error: the window ends at sample 3 but the run has only 3 samples"},
  };
  for (const Case& k : cases) {
    const RunSummaries s = summariseRuns("reset_a", k.tracking, k.noise, windowFromSample2(), 0.15);
    ASSERT_TRUE(s.error) << k.message;
    EXPECT_EQ(*s.error, k.message);
    EXPECT_FALSE(s.tracking) << k.message;
    EXPECT_FALSE(s.noise) << k.message;
  }
}

TEST(TimeDomainInputs, AreBuiltForTheStageRateAndScenarioOnly) {
  const Design d = paperDesign();
  const SimulatedStage stage{d.plant.model, 0.0, nullptr};
  const TimeDomainInputs inputs = timeDomainInputs(d, stage);
  EXPECT_TRUE(inputs.source.controllers.empty());
  Design controllers = d;
  controllers.controllers.front().crossoverHz = 120.0;
  controllers.scenario.noise.window = 0.25;  // summaries only
  controllers.scenario.identification.points = 7;
  controllers.probes.highHz = 1000.0;
  EXPECT_TRUE(inputs.builtFor(controllers, stage));
  EXPECT_FALSE(inputs.builtFor(controllers, SimulatedStage{d.plant.model, 1e-4, nullptr}));  // a delay is another stage
  std::vector<Design> others(7, d);
  others[0].plant.model.damping *= 2.0;
  others[1].samplingHz = 10000.0;
  others[2].scenario.trajectory.amplitude = 200e-9;
  others[3].scenario.feedforward.kind = FeedforwardKind::None;
  others[4].scenario.noise.seed = 2;
  others[5].scenario.noise.duration = 0.5;
  others[6].scenario.trajectory.settle = 0.1;
  for (const Design& o : others) EXPECT_FALSE(inputs.builtFor(o, SimulatedStage{o.plant.model, 0.0, nullptr}));
  EXPECT_THROW(simulate(makePid({1.0, 1.0, 1.0, 1.0, 1.0}), others[1], SimulationCase::Noise, inputs), InputError);
}

// The paper's wave at 20 kHz (trajectory_test.cpp): the first move ends at sample 1090, the last
// at 8650, and the 0.05 s settle adds 1000 samples: 9651 in all. The noise run is 1 s: 20001.
TEST(TimeDomainInputs, HoldTheWaveTheWindowAndTheNoise) {
  const Design d = paperDesign();
  const TimeDomainInputs in = timeDomainInputs(d, SimulatedStage{d.plant.model, 0.0, nullptr});
  EXPECT_EQ(in.firstMoveEnd, 1090u);
  EXPECT_EQ(in.lastMoveEnd, 8650u);
  EXPECT_EQ(in.moveStarts, (std::vector<std::size_t>{0, 1090, 2980, 4870, 6760}));
  EXPECT_EQ(in.moveEnds, (std::vector<std::size_t>{1090, 2980, 4870, 6760, 8650}));
  EXPECT_EQ(in.tracking.reference.size(), 9651u);
  EXPECT_EQ(in.tracking.feedforward.size(), 9651u);
  EXPECT_EQ(in.noise.reference.size(), 20001u);
  EXPECT_EQ(in.noise.noise.size(), 20001u);
  for (double n : in.noise.noise) ASSERT_LE(std::abs(n), 50e-9);
}

}  // namespace
}  // namespace resetlab
