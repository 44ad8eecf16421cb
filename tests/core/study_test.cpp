// SPDX-License-Identifier: GPL-3.0-or-later
// tuneAndAnalyse with a previous study: it must return what a fresh tuning returns, and reuse
// exactly the controllers whose inputs did not change.
#include "resetlab/study.hpp"

#include <gtest/gtest.h>

#include "resetlab/errors.hpp"

namespace resetlab {
namespace {

// The paper's design with B tuned by the paper's theoretical rule (Kp raised to the PID's HF
// gain), so that B refers to the PID.
Design designWithBReferringToThePid() {
  Design d = paperDesign();
  for (ControllerSpec& s : d.controllers) {
    if (s.name != "reset_b") continue;
    s.gainRule = GainRule::MatchHighFrequencyGain;
    s.reference = "pid";
  }
  return d;
}

ControllerSpec& spec(Design& d, const std::string& name) {
  for (ControllerSpec& s : d.controllers)
    if (s.name == name) return s;
  throw std::logic_error("no controller " + name);
}

ControllerResult& result(StudyResult& s, const std::string& name) {
  for (ControllerResult& c : s.controllers)
    if (c.spec.name == name) return c;
  throw std::logic_error("no controller " + name);
}

// A value no tuning returns: where it survives, the previous result was reused.
constexpr double kMarker = -12345.0;

StudyResult markedPrevious(const Design& d) {
  StudyResult previous = tuneAndAnalyse(d);
  for (ControllerResult& c : previous.controllers) c.kp = kMarker;
  return previous;
}

TEST(StudyReuse, EqualsAFreshTuningAfterAnEdit) {
  const Design before = designWithBReferringToThePid();
  Design after = before;
  spec(after, "reset_a").gamma = -0.2;
  spec(after, "reset_a").alpha = 0.5;
  const StudyResult fresh = tuneAndAnalyse(after);
  const StudyResult reused = tuneAndAnalyse(after, tuneAndAnalyse(before));
  ASSERT_EQ(reused.controllers.size(), fresh.controllers.size());
  for (std::size_t i = 0; i < fresh.controllers.size(); ++i) {
    const ControllerResult& f = fresh.controllers[i];
    const ControllerResult& r = reused.controllers[i];
    EXPECT_EQ(r.spec, f.spec);
    EXPECT_EQ(r.kp, f.kp) << f.spec.name;
    EXPECT_EQ(r.gamma, f.gamma) << f.spec.name;
    EXPECT_EQ(r.metrics.phaseMarginDeg, f.metrics.phaseMarginDeg) << f.spec.name;
    EXPECT_EQ(r.metrics.crossover, f.metrics.crossover) << f.spec.name;
    EXPECT_EQ(r.stability.baseLinearStable, f.stability.baseLinearStable) << f.spec.name;
  }
  EXPECT_EQ(*reused.find("reset_a")->gamma, -0.2);
}

TEST(StudyReuse, RetunesOnlyTheEditedController) {
  const Design before = designWithBReferringToThePid();
  Design after = before;
  spec(after, "reset_a").alpha = 0.5;
  StudyResult reused = tuneAndAnalyse(after, markedPrevious(before));
  EXPECT_EQ(result(reused, "pid").kp, kMarker);
  EXPECT_NE(result(reused, "reset_a").kp, kMarker);
  EXPECT_EQ(result(reused, "reset_b").kp, kMarker);
}

// B's Kp comes from the PID: a new PID retunes B although B's own spec is unchanged.
TEST(StudyReuse, RetunesAControllerWhoseReferenceChanged) {
  const Design before = designWithBReferringToThePid();
  Design after = before;
  spec(after, "pid").ratios.lowPass = 6.0;
  StudyResult reused = tuneAndAnalyse(after, markedPrevious(before));
  EXPECT_NE(result(reused, "pid").kp, kMarker);
  EXPECT_EQ(result(reused, "reset_a").kp, kMarker);
  EXPECT_NE(result(reused, "reset_b").kp, kMarker);
}

TEST(StudyReuse, RetunesEverythingForAnotherStageRateOrProbe) {
  const Design before = designWithBReferringToThePid();
  Design stage = before;
  stage.plant.mass *= 1.1;
  Design rate = before;
  rate.samplingHz = 10000.0;
  Design probe = before;
  probe.probes.highHz = 1000.0;
  for (const Design& after : {stage, rate, probe}) {
    const StudyResult reused = tuneAndAnalyse(after, markedPrevious(before));
    for (const ControllerResult& c : reused.controllers) EXPECT_NE(c.kp, kMarker) << c.spec.name;
  }
}

TEST(StudyReuse, DropsTheTimeDomainSummariesAndKeepsFailures) {
  Design before = paperDesign();
  spec(before, "reset_a").phaseMarginDeg = 89.0;  // beyond what the reset lead reaches
  StudyResult previous = tuneAndAnalyse(before);
  ASSERT_FALSE(previous.find("reset_a")->ok());
  for (ControllerResult& c : previous.controllers) {
    c.tracking = ErrorSummary{1.0, 2.0};
    c.timeDomainError = "stale";
  }
  Design after = before;
  spec(after, "pid").crossoverHz = 120.0;
  const StudyResult reused = tuneAndAnalyse(after, previous);
  const StudyResult fresh = tuneAndAnalyse(after);
  EXPECT_EQ(reused.find("reset_a")->error, fresh.find("reset_a")->error);
  for (const ControllerResult& c : reused.controllers) {
    EXPECT_FALSE(c.tracking) << c.spec.name;
    EXPECT_FALSE(c.timeDomainError) << c.spec.name;
  }
}

TEST(StudyReuse, ValidatesTheNewDesign) {
  Design bad = paperDesign();
  bad.plant.mass = -1.0;
  EXPECT_THROW(tuneAndAnalyse(bad, tuneAndAnalyse(paperDesign())), InputError);
}

}  // namespace
}  // namespace resetlab
