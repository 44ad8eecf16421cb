// SPDX-License-Identifier: GPL-3.0-or-later
// The tuning rules of the structures (structure_tuning.hpp) on the default stage, checked by the
// loop metrics of loop_metrics.hpp (an independent crossing search on the DF loop), by the
// paper's rule where the two must agree, and by closed forms.
#include "resetlab/structures/structure_tuning.hpp"

#include <gtest/gtest.h>

#include "resetlab/base/errors.hpp"
#include "resetlab/lti/loop_metrics.hpp"
#include "resetlab/plant/plant.hpp"

namespace resetlab {
namespace {

const TransferFunction kStage = defaultStage().transferFunction();
const double kCrossover = hzToRadPerSec(150.0);

LoopMetrics metricsOf(const Controller& c) {
  return loopMetrics([&](double w) { return controllerResponse(c, w) * kStage.at(w); },
                     [&](double w) { return controllerResponse(c, w); });
}

void expectCrossoverAndMargin(const Controller& c, double pmDeg, const char* what) {
  const LoopMetrics m = metricsOf(c);
  ASSERT_TRUE(m.crossover) << what;
  EXPECT_NEAR(*m.crossover / kCrossover, 1.0, 1e-6) << what;
  ASSERT_TRUE(m.phaseMarginDeg) << what;
  EXPECT_NEAR(*m.phaseMarginDeg, pmDeg, 1e-3) << what;
}

TEST(SolveGamma, FindsTheLeastResetThatReachesTheTarget) {
  // phase(γ) = −40γ: −10° at γ = 0.25. A phase that is −10° twice takes the larger γ.
  EXPECT_NEAR(solveGamma([](double g) { return -40.0 * g; }, -10.0, "test"), 0.25, 1e-12);
  EXPECT_NEAR(solveGamma([](double g) { return 20.0 * (g * g - 0.25); }, 0.0, "test"), 0.5, 1e-12);
  try {
    solveGamma([](double g) { return g; }, 5.0, "a structure");
    FAIL() << "no error";
  } catch (const DesignError& e) {
    EXPECT_NE(std::string(e.what()).find("a structure: no γ"), std::string::npos) << e.what();
  }
}

TEST(ShapedResetPid, WithoutAFilterItIsThePapersRuleInAnyPlacement) {
  const ResetPidTuning paper = tuneResetPid(kStage, kCrossover, 45.0, std::nullopt, 0.7);
  for (ResetPlacement placement : {ResetPlacement::BeforeLinearPart, ResetPlacement::AfterLinearPart}) {
    ResetPidTuning t = tuneResetPid(kStage, kCrossover, 45.0, std::nullopt, 0.7, {}, placement, std::nullopt);
    EXPECT_EQ(t.parameters.placement, placement);
    t.parameters.placement = ResetPlacement::BeforeLinearPart;
    EXPECT_EQ(t.parameters, paper.parameters);
  }
}

TEST(ShapedResetPid, MeetsTheCrossoverAndThePhaseMarginWithTheShapedDf) {
  const TransferFunction cs = tf({1.0}, {1.0 / (hzToRadPerSec(44.0) * hzToRadPerSec(44.0)), 0.08 / hzToRadPerSec(44.0), 1.0});
  const ResetPidTuning t = tuneResetPid(kStage, kCrossover, 45.0, std::nullopt, 0.7, {}, ResetPlacement::BeforeLinearPart, cs);
  const Controller c = makeResetPid(t.parameters, cs);
  expectCrossoverAndMargin(c, 45.0, "reset PID with C_s");
  EXPECT_NEAR(t.phaseAtCrossoverDeg, -135.0, 1e-6);
  // The filter changes the answer: the unshaped γ gives another phase margin with this C_s.
  const ResetPidTuning plain = tuneResetPid(kStage, kCrossover, 45.0, std::nullopt, 0.7);
  EXPECT_GT(std::abs(t.parameters.gamma - plain.parameters.gamma), 0.01);
}

TEST(CglpPid, TheCglpGivesItsPhaseAndThePidLeadTheRest) {
  const CglpRule rule{20.0, std::nullopt, 0.7, 5.0, 10.0};
  const CglpPidTuning t = tuneCglpPid(kStage, kCrossover, 45.0, {}, rule);
  const Controller c = makeCglpPid(t.parameters);
  expectCrossoverAndMargin(c, 45.0, "cglp");
  // The CgLp alone at ω_c: the phase it was solved for.
  EXPECT_NEAR(radToDeg(std::arg(controllerResponse(makeCglp(t.parameters.cglp), kCrossover))), 20.0, 1e-6);
  EXPECT_NEAR(t.cglpPhaseDeg, 20.0, 1e-6);
  EXPECT_NEAR(t.parameters.cglp.resetCorner, kCrossover / 5.0, 1e-9);
  EXPECT_NEAR(t.parameters.cglp.tamingCorner, kCrossover * 10.0, 1e-9);
  // The PID's own lead, centred on ω_c, is 20° smaller than the PID alone needs.
  const PidTuning pid = tunePid(kStage, kCrossover, 45.0);
  EXPECT_NEAR(t.leadPhaseDeg, pid.leadPhaseDeg - 20.0, 1e-9);
  EXPECT_NEAR(t.parameters.pid.derivativeCorner * t.parameters.pid.tamingCorner, kCrossover * kCrossover, 1e-6 * kCrossover * kCrossover);
}

TEST(CglpPid, AFixedGammaKeepsTheRuleForTheRest) {
  const CglpRule rule{20.0, 0.5, 0.7, 5.0, 10.0};
  const CglpPidTuning t = tuneCglpPid(kStage, kCrossover, 45.0, {}, rule);
  EXPECT_EQ(t.parameters.cglp.gamma, 0.5);
  expectCrossoverAndMargin(makeCglpPid(t.parameters), 45.0, "cglp, fixed γ");
  EXPECT_THROW(tuneCglpPid(kStage, kCrossover, 45.0, {}, {89.0, std::nullopt, 0.7, 5.0, 10.0}), DesignError);
}

TEST(ResetIntegratorPid, CleggAndPciMeetTheCrossoverAndThePhaseMargin) {
  expectCrossoverAndMargin(makeCleggPid(tuneCleggPid(kStage, kCrossover, 45.0, {}, 0.0)), 45.0, "clegg");
  expectCrossoverAndMargin(makeCleggPid(tuneCleggPid(kStage, kCrossover, 45.0, {}, -0.3)), 45.0, "clegg γ = −0.3");
  for (double p : {0.0, 0.3, 1.0}) expectCrossoverAndMargin(makePciPid(tunePciPid(kStage, kCrossover, 45.0, {}, p)), 45.0, "pci");
  // p = 0 is the linear PID, tuned by the PID rule.
  const PciPidParameters linear = tunePciPid(kStage, kCrossover, 45.0, {}, 0.0);
  const PidTuning pid = tunePid(kStage, kCrossover, 45.0);
  EXPECT_NEAR(linear.pid.kp / pid.parameters.kp, 1.0, 1e-9);
  EXPECT_NEAR(linear.pid.derivativeCorner / pid.parameters.derivativeCorner, 1.0, 1e-9);
  // The Clegg integrator's phase lead at ω_c lets the PID lead shrink.
  const CleggPidParameters clegg = tuneCleggPid(kStage, kCrossover, 45.0, {}, 0.0);
  EXPECT_GT(clegg.pid.derivativeCorner, pid.parameters.derivativeCorner);
}

TEST(ResetChain, TheResetPidWrittenAsBlocksTunesToThePapersNumbers) {
  // The chain of the `reset` kind with C_pre = 1, R = [αω_d/(s + αω_d)] and C_pos = Σ_nr/Kp in
  // state space: γ for the phase margin and the gain for the crossover must be the paper's.
  const ResetPidTuning paper = tuneResetPid(kStage, kCrossover, 45.0, std::nullopt, 0.7);
  ResetPidParameters unit = paper.parameters;
  unit.kp = 1.0;
  unit.gamma = 1.0;
  const Controller blocks = makeResetPid(unit);
  const ResetChainTuning t = tuneResetChain(blocks, kStage, kCrossover, 45.0, true, std::nullopt, std::nullopt);
  ASSERT_TRUE(t.gamma);
  EXPECT_NEAR(*t.gamma, paper.parameters.gamma, 1e-9);
  EXPECT_NEAR(t.kp / paper.parameters.kp, 1.0, 1e-9);
  expectCrossoverAndMargin(t.controller, 45.0, "reset chain");
  // A fixed gain and A_ρ kept as given.
  const ResetChainTuning fixed = tuneResetChain(makeResetPid(paper.parameters), kStage, kCrossover, 45.0, false, std::nullopt, 2.0);
  EXPECT_EQ(fixed.kp, 2.0);
  EXPECT_FALSE(fixed.gamma);
  EXPECT_EQ(fixed.controller.resetElement->aRho(0, 0), paper.parameters.gamma);
}

TEST(ResetChain, GainRulesAgreeWithTheClosedForm) {
  const Controller c = makeClegg({1.0, 0.0});
  // |k·1.61899/ω · P(jω)| = 1.
  const double k = crossoverGain(c, kStage, kCrossover);
  EXPECT_NEAR(k * 1.61899 / kCrossover * std::abs(kStage.at(kCrossover)), 1.0, 1e-5);
  EXPECT_NEAR(std::abs(controllerResponse(withGain(c, k), kCrossover) * kStage.at(kCrossover)), 1.0, 1e-12);
  EXPECT_NEAR(highFrequencyGainFactor(c, makeClegg({3.0, 0.0}), 100.0), 3.0, 1e-12);
}

}  // namespace
}  // namespace resetlab
