// SPDX-License-Identifier: GPL-3.0-or-later
// Describing-function oracles of DESIGN §3.4 (closed forms from Guo, Wang, Xie 2009 and
// Saikumar, Heinen, HosseinNia 2021).
#include "resetlab/reset_element.hpp"

#include <gtest/gtest.h>

#include "resetlab/errors.hpp"
#include "resetlab/loop_metrics.hpp"
#include "test_helpers.hpp"

namespace resetlab {
namespace {

using testing::complexNear;

TEST(ResetElementDf, CleggIntegratorMagnitudeAndPhase) {
  // H₁ = (1/jω)(1 + j4/π): |H₁|ω = √(1 + 16/π²), ∠H₁ = −90° + atan(4/π) = −38.146°.
  const ResetElement clegg = cleggIntegrator(0.0);
  for (double w : {0.1, 1.0, 37.0, 1e4}) {
    const Complex h = describingFunction(clegg, w);
    EXPECT_NEAR(std::abs(h) * w, std::sqrt(1.0 + 16.0 / (kPi * kPi)), 1e-9);
    EXPECT_NEAR(std::abs(h) * w, 1.61899, 1e-5);
    EXPECT_NEAR(radToDeg(std::arg(h)), -38.146, 1e-3);
  }
}

TEST(ResetElementDf, CleggIntegratorHigherHarmonics) {
  // H_n = 4/(π n ω) for odd n, 0 for even n.
  const ResetElement clegg = cleggIntegrator(0.0);
  const double w = 3.0;
  for (int n : {3, 5, 7, 9}) EXPECT_TRUE(complexNear(sidf(clegg, w, n), 4.0 / (kPi * n * w), 1e-9)) << "n = " << n;
  for (int n : {2, 4, 6}) EXPECT_EQ(sidf(clegg, w, n), Complex(0.0)) << "n = " << n;
}

struct GforePhaseCase {
  double gamma;
  double expectedDeg;
};

class GforeHighFrequencyPhase : public ::testing::TestWithParam<GforePhaseCase> {};

TEST_P(GforeHighFrequencyPhase, MatchesClosedForm) {
  // −90° + atan(4(1−γ)/(π(1+γ))) for ω ≫ ω_r.
  const auto [gamma, expectedDeg] = GetParam();
  const ResetElement r = gfore(1.0, gamma);
  const double closedForm = -90.0 + radToDeg(std::atan(4.0 * (1.0 - gamma) / (kPi * (1.0 + gamma))));
  const double phase = radToDeg(std::arg(describingFunction(r, 1e6)));
  EXPECT_NEAR(phase, closedForm, 1e-4);
  EXPECT_NEAR(phase, expectedDeg, 0.01);
}

INSTANTIATE_TEST_SUITE_P(DesignTable, GforeHighFrequencyPhase,
                         ::testing::Values(GforePhaseCase{-0.5, -14.67}, GforePhaseCase{0.0, -38.15},
                                           GforePhaseCase{0.5, -67.00}, GforePhaseCase{0.8, -81.95}));

TEST(ResetElementDf, GforeAtCornerTabulatedValues) {
  // DESIGN §3.4: ω_r = 1, ω = 1.
  EXPECT_TRUE(complexNear(sidf(gfore(1.0, 0.0), 1.0, 1), {0.6660, -0.3340}, 1e-4 / 0.745));
  EXPECT_TRUE(complexNear(sidf(gfore(1.0, 0.0), 1.0, 3), {0.0996, 0.0332}, 1e-4 / 0.105));
  EXPECT_TRUE(complexNear(sidf(gfore(1.0, 0.0), 1.0, 5), {0.0639, 0.0128}, 1e-4 / 0.065));
  EXPECT_TRUE(complexNear(sidf(gfore(1.0, 0.5), 1.0, 1), {0.5813, -0.4187}, 1e-4 / 0.716));
}

TEST(ResetElementDf, GammaOneIsTheLinearResponse) {
  for (double w : {0.01, 0.3, 1.0, 4.0, 1e3}) {
    const Complex linear = 1.0 / (Complex(0.0, w) / 2.0 + 1.0);
    EXPECT_TRUE(complexNear(describingFunction(gfore(2.0, 1.0), w), linear, 1e-12));
    EXPECT_EQ(sidf(gfore(2.0, 1.0), w, 3), Complex(0.0));
  }
}

TEST(ResetElementDf, GeneralPathAgreesWithTheClosedForm) {
  // The same GFORE written as a two-state element with a non-reset (A_ρ = 1) decoupled second
  // state that does not reach the output: the general matrix path must give the scalar result.
  Eigen::MatrixXd a(2, 2), b(2, 1), c(1, 2), d(1, 1), rho(2, 2);
  a << -3.0, 0.0, 0.0, -7.0;
  b << 3.0, 1.0;
  c << 1.0, 0.0;
  d << 0.0;
  rho << 0.2, 0.0, 0.0, 1.0;
  const ResetElement two = resetElement(a, b, c, d, rho);
  EXPECT_EQ(two.resetStateCount(), 1);
  for (double w : {0.5, 3.0, 30.0})
    for (int n : {1, 3, 5})
      EXPECT_TRUE(complexNear(sidf(two, w, n), sidf(gfore(3.0, 0.2), w, n), 1e-10)) << "ω=" << w << " n=" << n;
}

TEST(ResetElementDf, BatchEqualsPointwise) {
  const ResetElement r = gfore(hzToRadPerSec(100.0), -0.3);
  const std::vector<double> w = logspace(1.0, 1e5, 50);
  const std::vector<Complex> batch = sidf(r, w, 1);
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_EQ(batch[i], describingFunction(r, w[i]));
}

TEST(ResetElementDf, Theta1ClosedForm) {
  // Clegg integrator (a = 0, γ = 0): Θ = (2ω²/π)(1)(2)/ω² = 4/π at every ω.
  EXPECT_NEAR(theta1(0.0, 0.0, 5.0), 4.0 / kPi, 1e-12);
  EXPECT_EQ(theta1(-2.0, 1.0, 5.0), 0.0);  // no reset, no Θ
}

TEST(ResetElementDf, RejectsBadInput) {
  EXPECT_THROW(sidf(gfore(1.0, 0.0), 1.0, 0), InputError);
  EXPECT_THROW(describingFunction(gfore(1.0, 0.0), 0.0), InputError);
  EXPECT_THROW(describingFunction(gfore(1.0, 0.0), -1.0), InputError);
  EXPECT_THROW(gfore(0.0, 0.0), InputError);
  EXPECT_THROW(resetElement(Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Zero(1, 2),
                            Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Zero(2, 2)),
               InputError);
}

}  // namespace
}  // namespace resetlab
