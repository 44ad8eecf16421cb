// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/stability/stability.hpp"

#include <gtest/gtest.h>

#include "resetlab/stability/frf_stability.hpp"
#include "resetlab/lti/loop_metrics.hpp"
#include "resetlab/plant/plant.hpp"
#include "resetlab/structures/structures.hpp"
#include "resetlab/structures/tuning.hpp"

namespace resetlab {
namespace {

TEST(HBeta, FirstOrderResetOnFirstOrderPlantHasTheHandDerivedInterval) {
  // FORE 1/(s+1) (reset with γ = 0), Σ_nr = 1, P = 1/(s+1). State [x_r; y]:
  //   A_cl = [−1 −1; 1 −1], B₀ = [1; 0].
  //   H₀ = (s+1)/((s+1)² + 1), H₁ = 1/((s+1)² + 1)  (with C₀ = [1, β]).
  //   Re H_β(jω)·|(jω+1)² + 1|² = (2 + 2β) + ω²(1 − β), and lim ω² Re H_β = 1 − β.
  // Positive for all ω ⟺ β ∈ (−1, 1).
  Controller c;
  c.resetElement = gfore(1.0, 0.0);
  c.linearPart = tf({1.0}, {1.0});
  const StabilityReport r = analyseStability(c, tf({1.0}, {1.0, 1.0}));
  EXPECT_TRUE(r.baseLinearStable);
  EXPECT_EQ(r.hBeta, HBetaVerdict::Certified) << r.reason;
  ASSERT_TRUE(r.betaInterval);
  EXPECT_NEAR(r.betaInterval->first, -1.0, 1e-9);
  EXPECT_NEAR(r.betaInterval->second, 1.0, 1e-9);
}

TEST(HBeta, ClosedLoopMatricesFromTheInterconnection) {
  // Same loop: the derived A_cl (not the paper's typo-laden "C₀") is [−1 −1; 1 −1].
  const HBetaSystem s = hBetaSystem(gfore(1.0, 0.0), ss(tf({1.0}, {1.0, 1.0})));
  Eigen::MatrixXd expected(2, 2);
  expected << -1.0, -1.0, 1.0, -1.0;
  EXPECT_TRUE(s.aCl.isApprox(expected, 1e-14));
}

TEST(HBeta, ControllerAOnTheDefaultStageIsNotCertified) {
  // DESIGN §3.7: with α < 1 the base linear Reset PID is a lag network; its base linear loop on
  // the default stage is unstable with poles near 75 ± 700j rad/s.
  const TransferFunction stage = defaultStage().transferFunction();
  const ResetPidTuning a = tuneResetPid(stage, hzToRadPerSec(150.0), 45.0, std::nullopt, 0.7);
  const StabilityReport r = analyseStability(makeResetPid(a.parameters), stage);
  EXPECT_FALSE(r.baseLinearStable);
  EXPECT_EQ(r.hBeta, HBetaVerdict::NotCertified);
  ASSERT_FALSE(r.rightmostPoles.empty());
  EXPECT_NEAR(r.rightmostPoles[0].real(), 75.0, 5.0);
  EXPECT_NEAR(std::abs(r.rightmostPoles[0].imag()), 700.0, 20.0);
  EXPECT_NE(r.reason.find("unstable"), std::string::npos);
}

TEST(HBeta, StableBaseButNoBetaIsNotCertified) {
  // Clegg integrator, Σ_nr = 0.5, P = 1/(s+1)². Base loop s(s+1)² + 0.5 = s³ + 2s² + s + 0.5 is
  // Hurwitz (Routh: 2·1 > 0.5). H₀ = (s+1)²/(s(s+1)² + 0.5), H₁ = 0.5/(s(s+1)² + 0.5), and
  // Re H_β(jω)·|D|² = 0.5[(1 + 0.5β) − ω²(1 + 2β)], positive on (−2, −0.5) — but H_β has relative
  // degree 1 only through H₀ and lim ω² Re H_β(jω) = −C₀A_clB₀ = −(A_R + β C_nrp B_nrp C_R) = 0
  // for every β (A_R = 0, relative degree 2 plant): the strict limit condition fails.
  Controller c;
  c.resetElement = cleggIntegrator(0.0);
  c.linearPart = tf({0.5}, {1.0});
  const StabilityReport r = analyseStability(c, tf({1.0}, {1.0, 2.0, 1.0}));
  EXPECT_TRUE(r.baseLinearStable);
  EXPECT_EQ(r.hBeta, HBetaVerdict::NotCertified) << r.reason;
  EXPECT_NE(r.reason.find("ω → ∞"), std::string::npos) << r.reason;
}

TEST(HBeta, LinearControllerIsNotChecked) {
  Controller c;
  c.linearPart = tf({2.0}, {1.0});
  const StabilityReport r = analyseStability(c, tf({1.0}, {1.0, 1.0}));
  EXPECT_TRUE(r.baseLinearStable);  // closed loop 2/(s+3)
  EXPECT_EQ(r.hBeta, HBetaVerdict::NotChecked);
}

}  // namespace
}  // namespace resetlab

namespace resetlab {
namespace {

TEST(HBeta, TwoResetStatesAreDecidedByTheLmi) {
  // Two GFOREs in parallel, both reset: the LMI of h_beta_lmi.hpp decides (its oracle, a
  // brute-force frequency check, is in h_beta_lmi_test.cpp); the base linear loop is still
  // analysed: (1/(s+1) + 1/(s+2))·1/(s+1) in unity feedback.
  Eigen::MatrixXd a(2, 2), b(2, 1), c(1, 2), d(1, 1), rho(2, 2);
  a << -1.0, 0.0, 0.0, -2.0;
  b << 1.0, 1.0;
  c << 1.0, 1.0;
  d << 0.0;
  rho << 0.0, 0.0, 0.0, 0.0;
  Controller ctl;
  ctl.resetElement = resetElement(a, b, c, d, rho);
  ctl.linearPart = tf({1.0}, {1.0});
  const StabilityReport r = analyseStability(ctl, tf({1.0}, {1.0, 1.0}));
  ASSERT_TRUE(r.lmi);
  EXPECT_EQ(r.hBeta, r.lmi->verdict);
  EXPECT_NE(r.hBeta, HBetaVerdict::NotChecked);
  EXPECT_NE(r.reason.find("2 reset states"), std::string::npos) << r.reason;
  // Closed loop: (s+2)(s+1)² + (2s+3) = s³ + 4s² + 7s + 5 — Hurwitz (Routh: 4·7 > 5).
  EXPECT_TRUE(r.baseLinearStable);
}

}  // namespace
}  // namespace resetlab

namespace resetlab {
namespace {

TEST(HBeta, GammaOneIsTheBaseLinearLoop) {
  // γ = 1 never resets: no H_β question, the verdict is the base linear loop's. FORE 1/(s+1)
  // with P = 1/(s+1): closed loop (s+1)² + 1, poles −1 ± j.
  Controller c;
  c.resetElement = gfore(1.0, 1.0);
  c.linearPart = tf({1.0}, {1.0});
  const StabilityReport r = analyseStability(c, tf({1.0}, {1.0, 1.0}));
  EXPECT_EQ(r.hBeta, HBetaVerdict::NotChecked);
  EXPECT_TRUE(r.baseLinearStable);
  ASSERT_EQ(r.rightmostPoles.size(), 2u);
  EXPECT_NEAR(r.rightmostPoles[0].real(), -1.0, 1e-12);
  EXPECT_NEAR(std::abs(r.rightmostPoles[0].imag()), 1.0, 1e-12);
  EXPECT_NE(r.reason.find("γ = 1"), std::string::npos);
}

}  // namespace
}  // namespace resetlab

namespace resetlab {
namespace {

// The FORE on P = 1/(s + 1) of the first test: β ∈ (−1, 1) by hand.
Controller foreOnFirstOrder() {
  Controller c;
  c.resetElement = gfore(1.0, 0.0);
  return c;
}

TEST(HBetaChain, UnitBlocksGiveTheSeriesInterval) {
  // C_pre = s/s and C_s = 1 take the chain's test, which must be the series one.
  Controller c = foreOnFirstOrder();
  c.pre = tf({1.0, 0.0}, {1.0, 0.0});
  c.shapingFilter = tf({1.0}, {1.0});
  const StabilityReport r = analyseStability(c, tf({1.0}, {1.0, 1.0}));
  ASSERT_EQ(r.hBeta, HBetaVerdict::Certified) << r.reason;
  EXPECT_NEAR(r.betaInterval->first, -1.0, 1e-6);
  EXPECT_NEAR(r.betaInterval->second, 1.0, 1e-6);
  EXPECT_TRUE(r.baseLinearStable);
}

TEST(HBetaChain, OneResetStateOfTwoIsChecked) {
  // The FORE with a second state that is neither reset nor seen (A_ρ = diag(0, 1), C_R = [1 0]):
  // the same interval as the one-state element.
  Eigen::MatrixXd a(2, 2), b(2, 1), cr(1, 2), d(1, 1), rho(2, 2);
  a << -1.0, 0.0, 0.0, -5.0;
  b << 1.0, 1.0;
  cr << 1.0, 0.0;
  d << 0.0;
  rho << 0.0, 0.0, 0.0, 1.0;
  Controller c = foreOnFirstOrder();
  c.resetElement = resetElement(a, b, cr, d, rho);
  const StabilityReport r = analyseStability(c, tf({1.0}, {1.0, 1.0}));
  ASSERT_EQ(r.hBeta, HBetaVerdict::Certified) << r.reason;
  EXPECT_NEAR(r.betaInterval->first, -1.0, 1e-6);
  EXPECT_NEAR(r.betaInterval->second, 1.0, 1e-6);
  // A coupled reset row is not the theorem's x_r⁺ = γx_r.
  rho << 0.0, 0.5, 0.0, 1.0;
  c.resetElement = resetElement(a, b, cr, d, rho);
  EXPECT_EQ(analyseStability(c, tf({1.0}, {1.0, 1.0})).hBeta, HBetaVerdict::NotChecked);
}

TEST(HBetaChain, ShapedStateSpaceTestAgreesWithTheTestFromData) {
  // DESIGN §3.12: the FRF test has M₂ = L C_s C_R; on a parametric plant it must give the
  // state-space verdict and, for a GFORE (C_R = 1, so β′ = β), the same interval.
  const TransferFunction plant = tf({1.0}, {1.0, 1.0});
  for (const TransferFunction& cs : {tf({1.0 / 2.0, 1.0}, {1.0 / 20.0, 1.0}), tf({1.0 / 20.0, 1.0}, {1.0 / 2.0, 1.0}),
                                     tf({1.0}, {0.01, 0.2, 1.0})}) {
    Controller c = foreOnFirstOrder();
    c.shapingFilter = cs;
    const StabilityReport expected = analyseStability(c, plant);
    const std::vector<double> omega = logspace(1e-4, 1e5, 40000);
    std::vector<Complex> loop, reset, shaping;
    for (double w : omega) {
      loop.push_back(plant.at(w));
      reset.push_back(1.0 / (Complex(0.0, w) + 1.0));
      shaping.push_back(cs.at(w));
    }
    NyquistReport base;
    base.verdict = NyquistVerdict::Stable;
    const StabilityReport fromData = hBetaFromFrf({omega, loop, reset, {}, shaping, 0}, base);
    EXPECT_EQ(fromData.hBeta, expected.hBeta) << expected.reason << " | " << fromData.reason;
    if (expected.betaInterval && fromData.betaInterval) {
      EXPECT_NEAR(fromData.betaInterval->first, expected.betaInterval->first, 1e-3);
      EXPECT_NEAR(std::min(fromData.betaInterval->second, 1e6), std::min(expected.betaInterval->second, 1e6), 1e-3);
    }
  }
}

TEST(HBetaChain, ThePciBaseLoopIsStableButItsRealisationHasAModeAtTheOrigin) {
  // PCI: R and C_par integrate the same signal; their difference is a mode at s = 0 that no
  // feedback moves. The input–output base loop is the PID's; H_β, which needs A_cl Hurwitz,
  // cannot certify.
  const TransferFunction stage = defaultStage().transferFunction();
  const PidTuning pid = tunePid(stage, hzToRadPerSec(150.0), 45.0);
  const StabilityReport r = analyseStability(makePciPid({pid.parameters, 0.5}), stage);
  EXPECT_TRUE(r.baseLinearStable);
  EXPECT_EQ(r.hBeta, HBetaVerdict::NotCertified);
  EXPECT_NE(r.reason.find("cannot move"), std::string::npos) << r.reason << " poles " << r.rightmostPoles[0];
  // The base loop is the PID's loop: the same poles.
  const StabilityReport linear = analyseStability(makePid(pid.parameters), stage);
  ASSERT_FALSE(r.rightmostPoles.empty());
  EXPECT_NEAR(std::abs(r.rightmostPoles[0] - linear.rightmostPoles[0]), 0.0, 1e-6 * std::abs(linear.rightmostPoles[0]));
}

}  // namespace
}  // namespace resetlab
