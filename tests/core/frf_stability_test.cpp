// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/stability/frf_stability.hpp"

#include <gtest/gtest.h>

#include "resetlab/base/errors.hpp"
#include "resetlab/plant/plant.hpp"
#include "resetlab/structures/tuning.hpp"
#include "synthetic_frf.hpp"

namespace resetlab {
namespace {

struct Sweep {
  std::vector<double> omega;
  std::vector<Complex> loop;
};

Sweep sample(const TransferFunction& g, double start, double stop, int points) {
  Sweep s{logspace(start, stop, points), {}};
  s.loop = frequencyResponse(g, s.omega);
  return s;
}

Polynomial cube(double a) { return polymul(polymul({1.0, a}, {1.0, a}), {1.0, a}); }

TEST(FrfNyquist, ThirdOrderLagIsUnstableAboveTheRouthGain) {
  // 1 + K/(s+1)³: s³ + 3s² + 3s + 1 + K is Hurwitz iff 9 > 1 + K (Routh), i.e. K < 8; above it two
  // poles are unstable. The phase −3 atan ω reaches −180° at ω = √3, where |L| = K/8.
  const Sweep stable = sample(tf({5.0}, cube(1.0)), 1e-3, 1e3, 2000);
  const NyquistReport s = nyquistFromFrf(stable.omega, stable.loop);
  EXPECT_EQ(s.verdict, NyquistVerdict::Stable) << s.reason;
  EXPECT_EQ(s.encirclements, 0);

  const Sweep unstable = sample(tf({10.0}, cube(1.0)), 1e-3, 1e3, 2000);
  const NyquistReport u = nyquistFromFrf(unstable.omega, unstable.loop);
  EXPECT_EQ(u.verdict, NyquistVerdict::Unstable) << u.reason;
  EXPECT_EQ(u.encirclements, 2);
  ASSERT_EQ(u.criticalCrossingsHz.size(), 1u);
  EXPECT_NEAR(u.criticalCrossingsHz[0], radPerSecToHz(std::sqrt(3.0)), 1e-3 * radPerSecToHz(std::sqrt(3.0)));
  EXPECT_NE(u.reason.find("2 poles in the right half-plane"), std::string::npos) << u.reason;
}

TEST(FrfNyquist, TypeOneLoopWithTheIndentationAroundTheOrigin) {
  // 1 + K/(s(s+1)²): s³ + 2s² + s + K is Hurwitz iff 2 > K. The phase −90° − 2 atan ω is −180° at
  // ω = 1, where |L| = K/2.
  const Sweep stable = sample(tf({1.0}, {1.0, 2.0, 1.0, 0.0}), 1e-3, 1e3, 2000);
  const NyquistReport s = nyquistFromFrf(stable.omega, stable.loop, 1);
  EXPECT_EQ(s.verdict, NyquistVerdict::Stable) << s.reason;

  const Sweep unstable = sample(tf({3.0}, {1.0, 2.0, 1.0, 0.0}), 1e-3, 1e3, 2000);
  const NyquistReport u = nyquistFromFrf(unstable.omega, unstable.loop, 1);
  EXPECT_EQ(u.verdict, NyquistVerdict::Unstable) << u.reason;
  EXPECT_EQ(u.encirclements, 2);
  ASSERT_EQ(u.criticalCrossingsHz.size(), 1u);
  EXPECT_NEAR(u.criticalCrossingsHz[0], radPerSecToHz(1.0), 1e-3 * radPerSecToHz(1.0));
}

TEST(FrfNyquist, TypeZeroLoopStartingLeftOfMinusOneCountsTheClosingSegment) {
  // L = −2/(s+1): 1 + L = (s − 1)/(s + 1), one closed-loop pole at s = +1. The data never cross
  // the negative real axis; the segment closing L(−jω₁) → L(jω₁) at Re L ≈ −2 is the encirclement.
  const Sweep s = sample(tf({-2.0}, {1.0, 1.0}), 1e-3, 1e3, 500);
  const NyquistReport r = nyquistFromFrf(s.omega, s.loop);
  EXPECT_EQ(r.verdict, NyquistVerdict::Unstable) << r.reason;
  EXPECT_EQ(r.encirclements, 1);
}

TEST(FrfNyquist, DataThatEndAboveMinus20DbAreNotChecked) {
  // 5/(s+1)³ at 1 rad/s: |L| = 5/2^{3/2} = 4.95 dB.
  const Sweep s = sample(tf({5.0}, cube(1.0)), 1e-3, 1.0, 500);
  const NyquistReport r = nyquistFromFrf(s.omega, s.loop);
  EXPECT_EQ(r.verdict, NyquistVerdict::NotChecked);
  EXPECT_NE(r.reason.find("not checked: the data end at 0.1592 Hz with |L| = 4.95 dB"), std::string::npos) << r.reason;
}

TEST(FrfNyquist, ATypeOneLoopMustStartBelowItsCrossover) {
  const Sweep s = sample(tf({1.0}, {1.0, 2.0, 1.0, 0.0}), 2.0, 1e3, 500);  // |L(2j)| = 1/10
  const NyquistReport r = nyquistFromFrf(s.omega, s.loop, 1);
  EXPECT_EQ(r.verdict, NyquistVerdict::NotChecked);
  EXPECT_NE(r.reason.find("the data start at 0.3183 Hz"), std::string::npos) << r.reason;
}

TEST(FrfNyquist, SparseDataAreNotChecked) {
  const Sweep s = sample(tf({10.0}, cube(1.0)), 1e-3, 1e3, 5);
  const NyquistReport r = nyquistFromFrf(s.omega, s.loop);
  EXPECT_EQ(r.verdict, NyquistVerdict::NotChecked);
  EXPECT_NE(r.reason.find("sample the loop more densely"), std::string::npos) << r.reason;
}

TEST(FrfNyquist, BadArraysAreInputErrors) {
  const Sweep s = sample(tf({1.0}, cube(1.0)), 1e-3, 1e3, 50);
  EXPECT_THROW(nyquistFromFrf(s.omega, std::span(s.loop).first(49)), InputError);
  EXPECT_THROW(nyquistFromFrf(s.omega, s.loop, 2), InputError);
  std::vector<double> backwards(s.omega.rbegin(), s.omega.rend());
  EXPECT_THROW(nyquistFromFrf(backwards, s.loop), InputError);
}

// The FRF tests on a parametric stage sampled densely, against the state-space verdicts.
struct Verdicts {
  NyquistReport nyquist;
  StabilityReport hBeta;
};

Verdicts fromData(const Controller& c, const TransferFunction& plant, int points = 20000) {
  const std::vector<double> omega = logspace(hzToRadPerSec(1.0), hzToRadPerSec(1e4), points);
  const testing::LoopSamples s = testing::loopSamples(c, [&](double w) { return plant.at(w); }, omega);
  Verdicts v;
  v.nyquist = nyquistFromFrf(s.omega, s.baseLinearLoop,
                             testing::polesAtOrigin(baseLinearTransferFunction(c)) + testing::polesAtOrigin(plant));
  HBetaFrfBlocks blocks{s.omega, s.loop, s.reset, {}, {}, testing::polesAtOrigin(c.linearPart * plant)};
  if (c.resetElement) v.hBeta = hBetaFromFrf(blocks, v.nyquist);
  return v;
}

// Closed-loop poles of the base linear loop in the right half-plane (state space).
int unstablePoles(const Controller& c, const TransferFunction& plant) {
  const Eigen::VectorXcd p = poles(feedback(ss(baseLinearTransferFunction(c) * plant)));
  int count = 0;
  for (Eigen::Index i = 0; i < p.size(); ++i) count += p(i).real() > 0.0 ? 1 : 0;
  return count;
}

void expectAgreement(const Controller& c, const TransferFunction& plant, const std::string& what) {
  const StabilityReport expected = analyseStability(c, plant);
  const Verdicts got = fromData(c, plant);
  ASSERT_NE(got.nyquist.verdict, NyquistVerdict::NotChecked) << what << ": " << got.nyquist.reason;
  EXPECT_EQ(got.nyquist.verdict == NyquistVerdict::Stable, expected.baseLinearStable) << what << ": " << got.nyquist.reason;
  EXPECT_EQ(got.nyquist.encirclements, unstablePoles(c, plant)) << what;
  if (!c.resetElement) return;
  EXPECT_EQ(got.hBeta.hBeta, expected.hBeta) << what << "\n state space: " << expected.reason << "\n data: " << got.hBeta.reason;
  if (expected.betaInterval && got.hBeta.betaInterval) {
    // GFORE: C_R = 1, so β′ = β (see frf_stability.hpp).
    EXPECT_NEAR(got.hBeta.betaInterval->first, expected.betaInterval->first, 2e-4) << what;
    EXPECT_NEAR(got.hBeta.betaInterval->second, expected.betaInterval->second, 2e-4) << what;
  }
}

TEST(FrfStabilityAgreement, PaperControllersOnTheDefaultStage) {
  // DESIGN §3.7: the PID's loop is stable; the base linear loops of A and B are unstable, so
  // H_β cannot certify them — from the data as from the state space.
  const TransferFunction stage = defaultStage().transferFunction();
  expectAgreement(makePid(tunePid(stage, hzToRadPerSec(150.0), 45.0).parameters), stage, "PID");
  const Controller a = makeResetPid(tuneResetPid(stage, hzToRadPerSec(150.0), 45.0, std::nullopt, 0.7).parameters);
  const Controller b = makeResetPid(tuneResetPid(stage, hzToRadPerSec(200.0), 45.0, std::nullopt, 0.7).parameters);
  expectAgreement(a, stage, "Reset PID A");
  expectAgreement(b, stage, "Reset PID B");
  const Verdicts va = fromData(a, stage);
  EXPECT_EQ(va.nyquist.encirclements, 2);
  EXPECT_EQ(va.hBeta.hBeta, HBetaVerdict::NotCertified);
}

TEST(FrfStabilityAgreement, ResetPidCertifiedOnTheDefaultStageWithTheResetPoleAboveTheZero) {
  // α = 5 puts Σ_r's corner above the zero of Σ_nr: the base linear loop is stable and the state
  // space certifies β ∈ (0.093, 0.804) at 150 Hz; the data must certify the same interval.
  const TransferFunction stage = defaultStage().transferFunction();
  const Controller c = makeResetPid(tuneResetPid(stage, hzToRadPerSec(150.0), 45.0, 0.0, 5.0).parameters);
  ASSERT_EQ(analyseStability(c, stage).hBeta, HBetaVerdict::Certified);
  expectAgreement(c, stage, "Reset PID α = 5");
}

TEST(FrfStabilityAgreement, AcrossDampingCornerAndCrossover) {
  for (double zeta : {0.02, 0.3, 0.7}) {
    MassSpringDamper m = defaultStage();
    m.damping = zeta * 2.0 * std::sqrt(m.stiffness * m.mass);
    const TransferFunction plant = m.transferFunction();
    for (double fc : {100.0, 150.0, 300.0}) {
      const std::string where = "ζ = " + std::to_string(zeta) + ", f_c = " + std::to_string(fc) + " Hz";
      expectAgreement(makePid(tunePid(plant, hzToRadPerSec(fc), 45.0).parameters), plant, "PID, " + where);
      for (double alpha : {0.7, 2.0, 5.0}) {
        const Controller c = makeResetPid(tuneResetPid(plant, hzToRadPerSec(fc), 45.0, 0.0, alpha).parameters);
        expectAgreement(c, plant, "Reset PID α = " + std::to_string(alpha) + ", " + where);
      }
    }
  }
}

TEST(FrfStabilityAgreement, NotCertifiedWithAStableBaseLoop) {
  // A stable base linear loop whose H_β set is empty: β > 0 from ω = 0 (the integrator) but
  // β < −0.006 near 97 Hz. From data, the ω → 0 limit gives the same bound β′ > 0 (the first
  // point alone, at 1 Hz, would give β′ > −0.001).
  MassSpringDamper m = defaultStage();
  m.damping = 0.3 * 2.0 * std::sqrt(m.stiffness * m.mass);
  const TransferFunction plant = m.transferFunction();
  TuningRatios ratios;
  ratios.integrator = 3.0;
  const Controller c = makeResetPid(tuneResetPid(plant, hzToRadPerSec(100.0), 45.0, 0.0, 0.7, ratios).parameters);
  const StabilityReport expected = analyseStability(c, plant);
  ASSERT_TRUE(expected.baseLinearStable);
  ASSERT_EQ(expected.hBeta, HBetaVerdict::NotCertified) << expected.reason;
  expectAgreement(c, plant, "Reset PID with ω_c/ω_i = 3");
  const std::string reason = fromData(c, plant).hBeta.reason;
  EXPECT_NE(reason.find("positivity at ω → 0 needs β′ > 0 but at 96.7"), std::string::npos) << reason;
}

TEST(FrfHBeta, ForeOnAFirstOrderPlantHasTheHandDerivedInterval) {
  // stability_test.cpp derives β ∈ (−1, 1) for FORE 1/(s+1), Σ_nr = 1, P = 1/(s+1); C_R = 1 so
  // β′ = β. The data (10⁻³–10³ rad/s) end before the ω → ∞ bound β < 1 is reached exactly:
  // there Re H_β|D|² = 2 + 2β + ω²(1 − β) gives β < (2 + ω²)/(ω² − 2) = 1 + 4·10⁻⁶.
  Controller c;
  c.resetElement = gfore(1.0, 0.0);
  c.linearPart = tf({1.0}, {1.0});
  const TransferFunction plant = tf({1.0}, {1.0, 1.0});
  const std::vector<double> omega = logspace(1e-3, 1e3, 4000);
  const testing::LoopSamples s = testing::loopSamples(c, [&](double w) { return plant.at(w); }, omega);
  const NyquistReport base = nyquistFromFrf(s.omega, s.baseLinearLoop);
  ASSERT_EQ(base.verdict, NyquistVerdict::Stable) << base.reason;
  const StabilityReport r = hBetaFromFrf({s.omega, s.loop, s.reset, {}, {}, 0}, base);
  ASSERT_EQ(r.hBeta, HBetaVerdict::Certified) << r.reason;
  EXPECT_NEAR(r.betaInterval->first, -1.0, 1e-5);
  EXPECT_NEAR(r.betaInterval->second, 1.0 + 4e-6, 1e-7);
}

TEST(FrfHBeta, BetaPrimeIsTheOutputMatrixTimesBeta) {
  // The same FORE realised with C_R = 2, B_R = 1/2: the data (which see only the FRF) give
  // β′ ∈ (−1, 1) again, while the state space, whose β multiplies C_nrp, gives β = β′/C_R.
  Controller c;
  c.resetElement = resetElement(Eigen::MatrixXd::Constant(1, 1, -1.0), Eigen::MatrixXd::Constant(1, 1, 0.5),
                                Eigen::MatrixXd::Constant(1, 1, 2.0), Eigen::MatrixXd::Zero(1, 1),
                                Eigen::MatrixXd::Zero(1, 1));
  c.linearPart = tf({1.0}, {1.0});
  const TransferFunction plant = tf({1.0}, {1.0, 1.0});
  const StabilityReport state = analyseStability(c, plant);
  ASSERT_TRUE(state.betaInterval);
  EXPECT_NEAR(state.betaInterval->first, -0.5, 1e-9);
  EXPECT_NEAR(state.betaInterval->second, 0.5, 1e-9);
  const std::vector<double> omega = logspace(1e-3, 1e3, 4000);
  const testing::LoopSamples s = testing::loopSamples(c, [&](double w) { return plant.at(w); }, omega);
  const StabilityReport data = hBetaFromFrf({s.omega, s.loop, s.reset, {}, {}, 0}, nyquistFromFrf(s.omega, s.baseLinearLoop));
  ASSERT_TRUE(data.betaInterval) << data.reason;
  EXPECT_NEAR(data.betaInterval->first, 2.0 * state.betaInterval->first, 1e-5);
  EXPECT_NEAR(data.betaInterval->second, 2.0 * state.betaInterval->second, 1e-5);
}

TEST(FrfHBeta, TheHighFrequencyLimitOfACleggIntegratorIsBeyondTheData) {
  // stability_test.cpp: Clegg integrator, Σ_nr = 0.5, P = 1/(s+1)². Re H_β > 0 at every finite ω
  // for β ∈ (−2, −0.5), but lim ω² Re H_β = 0 for every β, so the state space refuses. Data end
  // at a finite frequency and cannot see a limit: over the data the condition holds. (For a
  // GFORE, A_R < 0, the limit is −A_R > 0 for every β and the two tests agree: see above.)
  Controller c;
  c.resetElement = cleggIntegrator(0.0);
  c.linearPart = tf({0.5}, {1.0});
  const TransferFunction plant = tf({1.0}, {1.0, 2.0, 1.0});
  EXPECT_EQ(analyseStability(c, plant).hBeta, HBetaVerdict::NotCertified);
  const std::vector<double> omega = logspace(1e-3, 1e3, 4000);
  const testing::LoopSamples s = testing::loopSamples(c, [&](double w) { return plant.at(w); }, omega);
  const StabilityReport data = hBetaFromFrf({s.omega, s.loop, s.reset, {}, {}, 0}, nyquistFromFrf(s.omega, s.baseLinearLoop, 1));
  ASSERT_EQ(data.hBeta, HBetaVerdict::Certified) << data.reason;
  EXPECT_NEAR(data.betaInterval->first, -2.0, 1e-3);
  EXPECT_NEAR(data.betaInterval->second, -0.5, 1e-3);
}

TEST(FrfHBeta, FollowsTheBaseLinearVerdict) {
  const Sweep s = sample(tf({10.0}, cube(1.0)), 1e-3, 1e3, 100);
  const std::vector<Complex> ones(s.omega.size(), Complex(1.0));
  NyquistReport base;
  base.verdict = NyquistVerdict::NotChecked;
  base.reason = "not checked: the data end at 1 Hz";
  EXPECT_EQ(hBetaFromFrf({s.omega, s.loop, ones, {}, {}, 0}, base).hBeta, HBetaVerdict::NotChecked);
  base.verdict = NyquistVerdict::Unstable;
  const StabilityReport r = hBetaFromFrf({s.omega, s.loop, ones, {}, {}, 0}, base);
  EXPECT_EQ(r.hBeta, HBetaVerdict::NotCertified);
  EXPECT_FALSE(r.baseLinearStable);
  EXPECT_THROW(hBetaFromFrf({s.omega, s.loop, std::span(ones).first(3), {}, {}, 0}, base), InputError);
}

}  // namespace
}  // namespace resetlab
