// SPDX-License-Identifier: GPL-3.0-or-later
// The numbers behind the paper's Figs. 4, 5a and 7b against closed forms: the scalar GFORE
// describing function of DESIGN §3.2 (Θ in closed form, not the matrix DF), the lead's peak, and
// the series PID and Reset PID written out factor by factor on the mass-spring-damper.
#include "resetlab/study/paper_controllers.hpp"
#include "resetlab/study/paper_claims.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include "resetlab/base/errors.hpp"
#include "resetlab/design/design_io.hpp"

namespace resetlab {
namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;

// The GFORE ω_r/(s + ω_r) reset with γ (A_R = −ω_r): H₁ = ω_r/(jω + ω_r) · (1 + jΘ(ω)),
// Θ = (2ω²/π)(1 − γ)(1 + e)/((1 + γe)(ω² + ω_r²)), e = e^{−πω_r/ω} (DESIGN §3.2).
cd gforeDf(double omega, double corner, double gamma) {
  const double e = std::exp(-kPi * corner / omega);
  const double theta = 2.0 * omega * omega / kPi * (1.0 - gamma) * (1.0 + e) / ((1.0 + gamma * e) * (omega * omega + corner * corner));
  return corner / (cd(0.0, omega) + corner) * cd(1.0, theta);
}

// The first ω (ω_r = 1) where |H₁| = 1/√2: a linear scan in steps of 10⁻³, then 200 halvings.
double cutoffByScan(double gamma) {
  const auto f = [&](double w) { return std::abs(gforeDf(w, 1.0, gamma)) - 1.0 / std::sqrt(2.0); };
  double a = 1e-3;
  for (double b = a + 1e-3; b < 100.0; a = b, b += 1e-3) {
    if (f(b) > 0.0) continue;
    for (int i = 0; i < 200; ++i) {
      const double m = 0.5 * (a + b);
      (f(m) > 0.0 ? a : b) = m;
    }
    return 0.5 * (a + b);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

TEST(GforeCutoffRatio, TheLinearLagHasItsCornerAtOmegaR) {
  // γ = 1: no reset, 1/(s/ω_r + 1) is −3 dB at ω_r exactly.
  EXPECT_NEAR(gforeCutoffRatio(1.0), 1.0, 1e-12);
}

TEST(GforeCutoffRatio, MatchesTheScalarDescribingFunction) {
  for (double gamma : {-0.9, -0.5, 0.0, 0.2, 0.5, 0.9}) {
    SCOPED_TRACE(gamma);
    const double ratio = gforeCutoffRatio(gamma);
    EXPECT_NEAR(ratio, cutoffByScan(gamma), 1e-10);
    EXPECT_NEAR(std::abs(gforeDf(ratio, 1.0, gamma)), 1.0 / std::sqrt(2.0), 1e-12);
  }
}

TEST(GforeCutoffRatio, RefusesAGammaOutsideItsRange) {
  EXPECT_THROW(gforeCutoffRatio(-1.0), InputError);
  EXPECT_THROW(gforeCutoffRatio(1.5), InputError);
  EXPECT_THROW(gforeCutoffRatio(std::numeric_limits<double>::quiet_NaN()), InputError);
}

TEST(LeadPhasePeak, IsAtTheGeometricMeanOfTheCorners) {
  // ∠((jω/ω_d + 1)/(jω/ω_t + 1)) peaks at √(ω_d ω_t) with sin φ = (ω_t − ω_d)/(ω_t + ω_d).
  const double wd = 2.0 * kPi * 62.0, wt = 2.0 * kPi * 363.0;
  const LeadPhasePeak p = leadPhasePeak(wd, wt);
  EXPECT_NEAR(p.omega / std::sqrt(wd * wt), 1.0, 1e-6);
  EXPECT_NEAR(p.phaseDeg, std::asin((wt - wd) / (wt + wd)) * 180.0 / kPi, 1e-9);
  EXPECT_THROW(leadPhasePeak(wt, wd), InputError);
  EXPECT_THROW(leadPhasePeak(0.0, wd), InputError);
}

// --- the paper design ---

struct Corners {
  double kp, wi, wd, wt, wl;
};

// The series PID of eq. pid1 and the Reset PID of eq. rpid1 (DF), written out.
cd pidResponse(const Corners& c, double w) {
  const cd s(0.0, w);
  return c.kp * (1.0 + c.wi / s) * (s / c.wd + 1.0) / (s / c.wt + 1.0) / (s / c.wl + 1.0);
}

cd resetPidDf(const ResetPidParameters& p, double w) {
  const cd s(0.0, w);
  return gforeDf(w, p.alpha * p.derivativeCorner, p.gamma) * p.kp * (1.0 + p.integratorCorner / s) *
         (1.0 + s / p.derivativeCorner) / (s / p.lowPassCorner + 1.0);
}

cd stage(const MassSpringDamper& m, double w) {
  const cd s(0.0, w);
  return 1.0 / (m.mass * s * s + m.damping * s + m.stiffness);
}

const StudyResult& paperStudy() {
  static const std::shared_ptr<const StudyResult> study = runStudy(paperDesign());
  return *study;
}

TEST(PaperClaims, MarksEachResetPidAtItsGamma) {
  const StudyResult& study = paperStudy();
  const PaperClaims claims = paperClaims(study);
  ASSERT_EQ(claims.cutoffs.size(), 2u);
  EXPECT_EQ(claims.cutoffs[0].controller, "reset_a");
  EXPECT_EQ(claims.cutoffs[1].controller, "reset_b");
  for (const ResetPidCutoff& c : claims.cutoffs) {
    const ResetPidParameters p = resetPidParametersOf(*study.find(c.controller)).value();
    EXPECT_EQ(c.gamma, p.gamma);
    EXPECT_EQ(c.alpha, 0.7);
    EXPECT_NEAR(c.cutoffRatio, cutoffByScan(p.gamma), 1e-10);
  }
}

TEST(PaperClaims, ThePidLeadPeaksAtTheCrossover) {
  // The PID's lead is centred on ω_c (ω_d = ω_c/a, ω_t = aω_c): its phase peaks at 150 Hz.
  const PaperClaims claims = paperClaims(paperStudy());
  ASSERT_TRUE(claims.pidLead);
  EXPECT_NEAR(claims.pidLead->omega / (2.0 * kPi * 150.0), 1.0, 1e-6);
  const PidParameters p = pidParametersOf(*paperStudy().find("pid")).value();
  EXPECT_NEAR(claims.pidLead->phaseDeg,
              std::asin((p.tamingCorner - p.derivativeCorner) / (p.tamingCorner + p.derivativeCorner)) * 180.0 / kPi, 1e-9);
}

TEST(PaperClaims, TheTheoreticalControllerBMatchesThePidAtTheHighFrequencyProbe) {
  const StudyResult& study = paperStudy();
  const PaperClaims claims = paperClaims(study);
  ASSERT_TRUE(claims.theoreticalB) << claims.theoreticalBError.value_or("");
  const TheoreticalControllerB& b = *claims.theoreticalB;
  const ResetPidParameters a = resetPidParametersOf(*study.find("reset_a")).value();
  const PidParameters pid = pidParametersOf(*study.find("pid")).value();
  const Corners pidCorners{pid.kp, pid.integratorCorner, pid.derivativeCorner, pid.tamingCorner, pid.lowPassCorner};
  const double hf = 2.0 * kPi * 1500.0, lf = 2.0 * kPi * 5.0;
  // Only Kp moves, until the gains at 1.5 kHz are equal.
  ResetPidParameters onlyKp = b.parameters;
  onlyKp.kp = a.kp;
  EXPECT_EQ(onlyKp, a);
  EXPECT_NEAR(b.kpFactor, b.parameters.kp / a.kp, 1e-15);
  EXPECT_NEAR(std::abs(resetPidDf(b.parameters, hf)) / std::abs(pidResponse(pidCorners, hf)), 1.0, 1e-9);
  // Its loop on the stage: |L(jω_cr)| = 1 and PM = 180° + ∠L(jω_cr).
  ASSERT_TRUE(b.metrics.crossover);
  const double wcr = *b.metrics.crossover;
  const cd loop = resetPidDf(b.parameters, wcr) * stage(study.design.plant.model, wcr);
  EXPECT_NEAR(std::abs(loop), 1.0, 1e-8);
  ASSERT_TRUE(b.metrics.phaseMarginDeg);
  EXPECT_NEAR(*b.metrics.phaseMarginDeg, 180.0 + std::arg(loop) * 180.0 / kPi, 1e-6);
  EXPECT_NEAR(b.metrics.lowFrequencyGainDb, 20.0 * std::log10(std::abs(resetPidDf(b.parameters, lf))), 1e-9);
  // The rule raises the gain, so the crossover moves up from A's 150 Hz.
  EXPECT_GT(b.kpFactor, 1.0);
  EXPECT_GT(wcr, 2.0 * kPi * 150.0);
}

TEST(PaperClaims, ADesignWithoutThePaperControllersHasEmptyParts) {
  Design d = paperDesign();
  d.controllers.erase(d.controllers.begin(), d.controllers.begin() + 2);  // only reset_b left
  const PaperClaims claims = paperClaims(*runStudy(d));
  ASSERT_EQ(claims.cutoffs.size(), 1u);
  EXPECT_EQ(claims.cutoffs[0].controller, "reset_b");
  EXPECT_FALSE(claims.pidLead);
  EXPECT_FALSE(claims.theoreticalB);
  EXPECT_FALSE(claims.theoreticalBError);
}

}  // namespace
}  // namespace resetlab
