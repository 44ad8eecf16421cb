// SPDX-License-Identifier: GPL-3.0-or-later
// Describing-function oracles of DESIGN §3.4 (closed forms from Guo, Wang, Xie 2009 and
// Saikumar, Heinen, HosseinNia 2021).
#include "resetlab/reset/reset_element.hpp"

#include <gtest/gtest.h>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/lti/loop_metrics.hpp"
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

std::string caseName(const GforePhaseCase& c) { return "gamma " + formatNumber(c.gamma); }
void PrintTo(const GforePhaseCase& c, std::ostream* os) { *os << caseName(c); }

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
                                           GforePhaseCase{0.5, -67.00}, GforePhaseCase{0.8, -81.95}),
                         testing::CaseNames());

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

// The shaping-filter HOSIDF of DESIGN §3.13 (Karbasizadeh & HosseinNia).
TEST(ShapedSidf, UnitShapingFilterIsThePlainSidf) {
  // C_s = 1: φ = −∠1 = 0, and the shaped form is §3.2–3.3 (scalar and matrix paths).
  Eigen::MatrixXd a(2, 2), b(2, 1), c(1, 2), d(1, 1), rho(2, 2);
  a << -3.0, 1.0, -2.0, -7.0;
  b << 3.0, 1.0;
  c << 1.0, 0.5;
  d << 0.2;
  rho << -0.4, 0.0, 0.0, 0.3;
  const ResetElement two = resetElement(a, b, c, d, rho);
  const double phi = shapingPhase(tf({1.0}, {1.0}), 2.0);
  EXPECT_EQ(phi, 0.0);
  for (double w : {0.3, 2.0, 40.0}) {
    for (int n : {1, 2, 3, 5}) {
      EXPECT_TRUE(complexNear(shapedSidf(gfore(2.0, -0.3), w, n, phi), sidf(gfore(2.0, -0.3), w, n), 1e-12)) << w << " " << n;
      EXPECT_TRUE(complexNear(shapedSidf(cleggIntegrator(0.2), w, n, phi), sidf(cleggIntegrator(0.2), w, n), 1e-12));
      EXPECT_TRUE(complexNear(shapedSidf(two, w, n, phi), sidf(two, w, n), 1e-11)) << w << " " << n;
    }
  }
}

TEST(ShapedSidf, DesignOracleValues) {
  // DESIGN §3.13: GFORE ω_r = 1 resetting on C_s e, checked there against an open-loop simulation.
  const TransferFunction cs1 = tf({1.0 / 0.5, 1.0}, {1.0 / 5.0, 1.0});
  const double phi1 = shapingPhase(cs1, 1.0);
  EXPECT_NEAR(std::abs(shapedSidf(gfore(1.0, 0.0), 1.0, 1, phi1) - Complex(0.4591, -0.1730)), 0.0, 1e-4);
  EXPECT_NEAR(std::abs(shapedSidf(gfore(1.0, 0.0), 1.0, 3, phi1) - Complex(-0.1468, 0.0133)), 0.0, 1e-4);
  const TransferFunction cs2 = tf({1.0 / 2.0, 1.0}, {1.0 / 20.0, 1.0});
  EXPECT_NEAR(std::abs(shapedSidf(gfore(1.0, 0.3), 3.0, 1, shapingPhase(cs2, 3.0)) - Complex(0.1574, -0.1697)), 0.0, 1e-4);
}

TEST(ShapedSidf, MatrixPathAgreesWithTheClosedForm) {
  // The GFORE with a decoupled, unseen, non-reset second state takes the matrix path.
  Eigen::MatrixXd a(2, 2), b(2, 1), c(1, 2), d(1, 1), rho(2, 2);
  a << -3.0, 0.0, 0.0, -7.0;
  b << 3.0, 1.0;
  c << 1.0, 0.0;
  d << 0.0;
  rho << 0.2, 0.0, 0.0, 1.0;
  const ResetElement two = resetElement(a, b, c, d, rho);
  for (double phi : {-1.2, 0.4, 2.5})
    for (double w : {0.5, 3.0, 30.0})
      for (int n : {1, 3, 5})
        EXPECT_TRUE(complexNear(shapedSidf(two, w, n, phi), shapedSidf(gfore(3.0, 0.2), w, n, phi), 1e-10))
            << "φ=" << phi << " ω=" << w << " n=" << n;
}

TEST(ShapedSidf, HalfATurnOfTheTriggerChangesNothing) {
  // C_s and −C_s cross zero at the same instants: φ and φ + π give the same HOSIDFs.
  for (int n : {1, 3, 5})
    EXPECT_TRUE(complexNear(shapedSidf(gfore(1.0, -0.2), 2.0, n, 0.3), shapedSidf(gfore(1.0, -0.2), 2.0, n, 0.3 + kPi), 1e-12));
}

TEST(ShapedSidf, GammaOneIsLinearWhateverTheFilter) {
  const ResetElement r = gfore(2.0, 1.0);
  for (double phi : {-0.7, 0.9}) {
    EXPECT_TRUE(complexNear(shapedSidf(r, 4.0, 1, phi), 1.0 / (Complex(0.0, 4.0) / 2.0 + 1.0), 1e-12));
    EXPECT_EQ(shapedSidf(r, 4.0, 3, phi), Complex(0.0));
  }
  EXPECT_THROW(shapedSidf(r, 4.0, 1, std::nan("")), InputError);
  EXPECT_THROW(shapedSidf(r, 0.0, 1, 0.1), InputError);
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
