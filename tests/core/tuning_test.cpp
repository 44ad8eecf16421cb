// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's tuning rules on the default stage (DESIGN §3.5, §4): the paper reports
// Kp = 9.24e5 for Controller A (150 Hz) and 1.74e6 for Controller B (200 Hz), PM = 45°.
#include "resetlab/structures/tuning.hpp"

#include <gtest/gtest.h>

#include "resetlab/base/errors.hpp"
#include "resetlab/lti/loop_metrics.hpp"
#include "resetlab/plant/plant.hpp"

namespace resetlab {
namespace {

const TransferFunction kStage = defaultStage().transferFunction();

double dfPhaseMarginDeg(const Controller& c) {
  return *loopMetrics([&](double w) { return controllerResponse(c, w) * kStage.at(w); },
                      [&](double w) { return controllerResponse(c, w); })
              .phaseMarginDeg;
}

TEST(Tuning, ControllerAReproducesThePaperGain) {
  const ResetPidTuning t = tuneResetPid(kStage, hzToRadPerSec(150.0), 45.0, std::nullopt, 0.7);
  EXPECT_NEAR(t.parameters.kp, 9.24e5, 0.01 * 9.24e5);
  EXPECT_GT(t.parameters.gamma, -1.0);
  EXPECT_LT(t.parameters.gamma, 1.0);
  EXPECT_NEAR(dfPhaseMarginDeg(makeResetPid(t.parameters)), 45.0, 0.1);
  // The structure of eq. rpid1: ω_i = ω_c/10, ω_d = ω_c/5, ω_l = 7ω_c, reset corner αω_d.
  EXPECT_NEAR(t.parameters.integratorCorner, hzToRadPerSec(15.0), 1e-9);
  EXPECT_NEAR(t.parameters.derivativeCorner, hzToRadPerSec(30.0), 1e-9);
  EXPECT_NEAR(t.parameters.lowPassCorner, hzToRadPerSec(1050.0), 1e-9);
}

TEST(Tuning, ControllerBReproducesThePaperGain) {
  const ResetPidTuning t = tuneResetPid(kStage, hzToRadPerSec(200.0), 45.0, std::nullopt, 0.7);
  EXPECT_NEAR(t.parameters.kp, 1.74e6, 0.01 * 1.74e6);
  EXPECT_NEAR(dfPhaseMarginDeg(makeResetPid(t.parameters)), 45.0, 0.1);
}

TEST(Tuning, PidLeadFollowsTheClosedForm) {
  // At ω_c the plant phase is −180° + atan(cω/(mω² − k)), the lag −atan(1/10), the LPF −atan(1/7);
  // the lead φ makes up the rest, a = √((1 + sin φ)/(1 − sin φ)).
  const MassSpringDamper p = defaultStage();
  const double wc = hzToRadPerSec(150.0);
  const double plantDeg = -180.0 + radToDeg(std::atan(p.damping * wc / (p.mass * wc * wc - p.stiffness)));
  const double phi = -135.0 - plantDeg + radToDeg(std::atan(0.1)) + radToDeg(std::atan(1.0 / 7.0));
  const PidTuning t = tunePid(kStage, wc, 45.0);
  EXPECT_NEAR(t.leadPhaseDeg, phi, 1e-9);
  const double a = std::sqrt((1 + std::sin(degToRad(phi))) / (1 - std::sin(degToRad(phi))));
  EXPECT_NEAR(t.parameters.derivativeCorner, wc / a, 1e-9 * wc);
  EXPECT_NEAR(t.parameters.tamingCorner, wc * a, 1e-9 * wc);
  const Controller c = makePid(t.parameters);
  EXPECT_NEAR(std::abs(c.linearPart.at(wc) * kStage.at(wc)), 1.0, 1e-12);
  EXPECT_NEAR(dfPhaseMarginDeg(c), 45.0, 1e-6);
}

TEST(Tuning, FixedGammaKeepsUnitGainAtCrossover) {
  const double wc = hzToRadPerSec(150.0);
  for (double gamma : {-0.5, 0.0, 0.5, 1.0}) {
    const ResetPidTuning t = tuneResetPid(kStage, wc, 45.0, gamma, 0.7);
    EXPECT_EQ(t.parameters.gamma, gamma);
    EXPECT_NEAR(std::abs(controllerResponse(makeResetPid(t.parameters), wc) * kStage.at(wc)), 1.0, 1e-12);
  }
}

TEST(Tuning, UnreachablePhaseMarginIsADesignError) {
  const double wc = hzToRadPerSec(150.0);
  EXPECT_THROW(tuneResetPid(kStage, wc, 89.0, std::nullopt, 0.7), DesignError);
  EXPECT_THROW(tunePid(kStage, wc, 150.0), DesignError);  // needs more than 90° of lead
  EXPECT_THROW(tunePid(kStage, wc, -20.0), DesignError);  // needs a negative lead (φ ≈ −6.6°)
  EXPECT_THROW(tuneResetPid(kStage, wc, 45.0, 1.5, 0.7), InputError);
  EXPECT_THROW(tuneResetPid(kStage, wc, 45.0, std::nullopt, 0.0), InputError);
}

TEST(Tuning, PhaseRangeBracketsTheSolvedGamma) {
  const double wc = hzToRadPerSec(150.0);
  const PhaseRange r = resetPidPhaseRange(kStage, wc, 0.7, {});
  EXPECT_LT(r.minDeg, -135.0);
  EXPECT_GT(r.maxDeg, -135.0);
}

TEST(Tuning, MatchHighFrequencyGainEqualisesTheProbe) {
  const double wc = hzToRadPerSec(150.0), whf = hzToRadPerSec(1500.0);
  const Controller pid = makePid(tunePid(kStage, wc, 45.0).parameters);
  const ResetPidParameters a = tuneResetPid(kStage, wc, 45.0, std::nullopt, 0.7).parameters;
  const ResetPidParameters b = matchHighFrequencyGain(a, pid, whf);
  EXPECT_NEAR(std::abs(controllerResponse(makeResetPid(b), whf)), std::abs(controllerResponse(pid, whf)),
              1e-9 * std::abs(controllerResponse(pid, whf)));
  EXPECT_GT(b.kp, a.kp);  // the paper: B has more gain than A, hence a higher crossover
}

}  // namespace
}  // namespace resetlab
