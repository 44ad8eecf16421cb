// SPDX-License-Identifier: GPL-3.0-or-later
// The reset structures of DESIGN §3.13 against closed forms derived by hand: the Clegg integrator
// of §3.4, the PCI's weights, γ = 1 (A_ρ = I) as the linear network, and the CgLp's limits.
#include "resetlab/structures/structures.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/lti/loop_metrics.hpp"
#include "resetlab/structures/tuning.hpp"
#include "test_helpers.hpp"

namespace resetlab {
namespace {

using testing::complexNear;

const Complex j(0.0, 1.0);

// Θ∞ of a one-state element with A_R = 0 or ω ≫ |A_R|: 4(1 − γ)/(π(1 + γ)).
double thetaInfinity(double gamma) { return 4.0 * (1.0 - gamma) / (kPi * (1.0 + gamma)); }

TEST(Clegg, DescribingFunctionIsTheTabulatedOne) {
  // DESIGN §3.4: |H₁|·ω = √(1 + 16/π²) = 1.61899, ∠H₁ = −38.146°, H_n = 4/(πnω) for odd n.
  const Controller c = makeClegg({1.0, 0.0});
  for (double w : {0.2, 1.0, 50.0, 3e3}) {
    const Complex h = controllerResponse(c, w);
    EXPECT_NEAR(std::abs(h) * w, 1.61899, 1e-5) << "ω = " << w;
    EXPECT_NEAR(radToDeg(std::arg(h)), -38.146, 1e-3) << "ω = " << w;
    for (int n : {3, 5, 7, 9}) EXPECT_TRUE(complexNear(controllerResponse(c, w, n), 4.0 / (kPi * n * w), 1e-9)) << n;
    for (int n : {2, 4}) EXPECT_EQ(controllerResponse(c, w, n), Complex(0.0));
  }
}

TEST(Clegg, GainAndGammaScaleTheClosedForm) {
  // k[1/s]_γ: H₁ = (k/jω)(1 + jΘ∞), H₃ = kΘ∞/(3ω).
  for (double gamma : {-0.5, 0.3}) {
    const double k = 2.5, w = 7.0;
    const Controller c = makeClegg({k, gamma});
    EXPECT_TRUE(complexNear(controllerResponse(c, w), k / (j * w) * (1.0 + j * thetaInfinity(gamma)), 1e-12));
    EXPECT_TRUE(complexNear(controllerResponse(c, w, 3), k * thetaInfinity(gamma) / (3.0 * w), 1e-12));
  }
}

TEST(Pci, WeightZeroIsTheLinearIntegratorAndOneTheClegg) {
  const double k = 3.0;
  for (double w : {0.5, 4.0, 90.0}) {
    EXPECT_TRUE(complexNear(controllerResponse(makePci({k, 0.0}), w), k / (j * w), 1e-12));
    EXPECT_EQ(controllerResponse(makePci({k, 0.0}), w, 3), Complex(0.0));
    EXPECT_TRUE(complexNear(controllerResponse(makePci({k, 1.0}), w), controllerResponse(makeClegg({k, 0.0}), w), 1e-12));
    EXPECT_TRUE(complexNear(controllerResponse(makePci({k, 1.0}), w, 5), 4.0 * k / (5.0 * kPi * w), 1e-12));
  }
}

TEST(Pci, DescribingFunctionIsLinearInTheWeight) {
  // p·(k/jω)(1 + j4/π) + (1 − p)·k/jω = (k/jω)(1 + j4p/π).
  const double k = 1.5, p = 0.3, w = 11.0;
  EXPECT_TRUE(complexNear(controllerResponse(makePci({k, p}), w), k / (j * w) * (1.0 + j * 4.0 * p / kPi), 1e-12));
  EXPECT_THROW(makePci({k, 1.2}), InputError);
}

TEST(Fore, IsTheGforeOfTheTable) {
  // DESIGN §3.4: GFORE ω_r = 1 at ω = 1, γ = 0: H₁ = 0.6660 − 0.3340j; times the gain k.
  const Controller c = makeFore({2.0, 1.0, 0.0});
  EXPECT_TRUE(complexNear(controllerResponse(c, 1.0), 2.0 * Complex(0.6660, -0.3340), 1e-4 / 0.745));
  EXPECT_TRUE(complexNear(controllerResponse(c, 1.0, 3), 2.0 * Complex(0.0996, 0.0332), 1e-4 / 0.105));
}

// γ = 1 (A_ρ = I): every structure is its linear network, written here from its definition.
TEST(Structures, GammaOneIsTheLinearNetwork) {
  const double w0 = 40.0;
  const CglpParameters cglp{w0, 0.7, 20.0 * w0, 1.0};
  const PidParameters pid{3.0, w0 / 10.0, w0 / 2.0, 2.0 * w0, 7.0 * w0};
  const auto lagLead = [&](double w) {  // 1/(jω/(αω_r) + 1) · (jω/ω_r + 1)/(jω/ω_t + 1)
    return 1.0 / (j * w / (0.7 * w0) + 1.0) * (j * w / w0 + 1.0) / (j * w / (20.0 * w0) + 1.0);
  };
  const auto pidOf = [&](double w) {
    return pid.kp * (1.0 + pid.integratorCorner / (j * w)) * (j * w / pid.derivativeCorner + 1.0) /
           (j * w / pid.tamingCorner + 1.0) / (j * w / pid.lowPassCorner + 1.0);
  };
  for (double w : {1.0, 13.0, 40.0, 170.0, 2e3}) {
    EXPECT_TRUE(complexNear(controllerResponse(makeCglp(cglp), w), lagLead(w), 1e-12)) << w;
    EXPECT_TRUE(complexNear(controllerResponse(makeCglpPid({pid, cglp}), w), lagLead(w) * pidOf(w), 1e-12)) << w;
    EXPECT_TRUE(complexNear(controllerResponse(makeClegg({2.0, 1.0}), w), 2.0 / (j * w), 1e-12)) << w;
    EXPECT_TRUE(complexNear(controllerResponse(makeFore({2.0, w0, 1.0}), w), 2.0 * w0 / (j * w + w0), 1e-12)) << w;
    EXPECT_TRUE(complexNear(controllerResponse(makeCleggPid({pid, 1.0}), w), pidOf(w), 1e-12)) << w;
    Controller pci = makePciPid({pid, 0.6});
    pci.resetElement->aRho.setIdentity();
    EXPECT_TRUE(complexNear(controllerResponse(pci, w), pidOf(w), 1e-12)) << w;
    for (const Controller& c : {makeCglp(cglp), makeClegg({2.0, 1.0}), makeFore({2.0, w0, 1.0}), pci})
      EXPECT_EQ(controllerResponse(c, w, 3), Complex(0.0));
  }
}

TEST(Structures, ResetPidAfterItsLinearPartHasTheSameDescribingFunction) {
  // Σ_nr·Σ_r or Σ_r·Σ_nr: R's input is the sinusoid Σ_nr e, so the first harmonic is the same;
  // the third turns with three times Σ_nr's phase: H₃(Σ_r)|Σ_nr(jω)|e^{3j∠Σ_nr(jω)}.
  const double wc = hzToRadPerSec(150.0);
  ResetPidParameters p{9.24e5, wc / 10.0, wc / 5.0, 7.0 * wc, 0.7, -0.36};
  const Controller before = makeResetPid(p);
  p.placement = ResetPlacement::AfterLinearPart;
  const Controller after = makeResetPid(p);
  EXPECT_EQ(after.linearPart, tf({p.kp}, {1.0}));  // C_pos = Kp, C_pre = Σ_nr/Kp
  for (double w : {10.0, 300.0, wc, 5e3}) {
    EXPECT_TRUE(complexNear(controllerResponse(after, w), controllerResponse(before, w), 1e-12)) << w;
    Complex nr = p.kp;
    for (const TransferFunction& f : linearFactors(p)) nr *= f.at(w);
    const Complex h3 = sidf(resetElementOf(p), w, 3) * std::polar(std::abs(nr), 3.0 * std::arg(nr));
    EXPECT_TRUE(complexNear(controllerResponse(after, w, 3), h3, 1e-12)) << w;
    EXPECT_FALSE(complexNear(controllerResponse(before, w, 3), h3, 1e-3)) << w;
  }
}

TEST(Cglp, TendsToTheLinearNetworkAsGammaTendsToOne) {
  const double w0 = 10.0;
  for (double gamma : {1.0 - 1e-4, 1.0 - 1e-7}) {
    const Controller c = makeCglp({w0, 1.0, 100.0 * w0, gamma});
    for (double w : {3.0, 10.0, 100.0, 1e4}) {
      const Complex linear = (j * w / w0 + 1.0) / ((j * w / w0 + 1.0) * (j * w / (100.0 * w0) + 1.0));
      // Θ ∝ (1 − γ): the distance shrinks in proportion.
      EXPECT_TRUE(complexNear(controllerResponse(c, w), linear, 2.0 * (1.0 - gamma))) << w;
    }
  }
}

struct CglpPhaseCase {
  double gamma;
  double gforeDeg;  // DESIGN §3.4: −90° + atan(4(1−γ)/(π(1+γ)))
};

std::string caseName(const CglpPhaseCase& c) { return "gamma " + formatNumber(c.gamma); }
void PrintTo(const CglpPhaseCase& c, std::ostream* os) { *os << caseName(c); }

class CglpHighFrequencyPhase : public ::testing::TestWithParam<CglpPhaseCase> {};

TEST_P(CglpHighFrequencyPhase, IsTheGforeLimitPlusTheLeadsPhase) {
  // For ω ≫ αω_r the GFORE's DF phase tends to the table value −90° + atan Θ∞; the lead adds
  // atan(ω/ω_r) − atan(ω/ω_t) exactly.
  const auto [gamma, gforeDeg] = GetParam();
  const double wr = 1.0, wt = 1e9, w = 1e5;
  const Complex h = controllerResponse(makeCglp({wr, 1.0, wt, gamma}), w);
  const double leadDeg = radToDeg(std::atan(w / wr) - std::atan(w / wt));
  EXPECT_NEAR(gforeDeg, -90.0 + radToDeg(std::atan(thetaInfinity(gamma))), 0.006);
  EXPECT_NEAR(radToDeg(std::arg(h)), gforeDeg + leadDeg, 0.01);
  // The broadband lead at almost unit gain: |C_L| → √(1 + Θ∞²) for α = 1.
  EXPECT_NEAR(std::abs(h), std::sqrt(1.0 + thetaInfinity(gamma) * thetaInfinity(gamma)), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(DesignTable, CglpHighFrequencyPhase,
                         ::testing::Values(CglpPhaseCase{-0.5, -14.67}, CglpPhaseCase{0.0, -38.15},
                                           CglpPhaseCase{0.5, -67.00}, CglpPhaseCase{0.8, -81.95}),
                         testing::CaseNames());

TEST(Structures, ThePhaseOfTheFactorsIsTheArgumentOfTheResponse) {
  // controllerPhase sums continuous factor phases; at a frequency where the total stays inside
  // (−180°, 180°] it is the argument of the response.
  const double w0 = 2.0 * kPi * 150.0;
  const PidParameters pid{1.0, w0 / 10.0, w0 / 3.0, 3.0 * w0, 7.0 * w0};
  const CglpPidParameters cg{pid, {w0 / 5.0, 0.7, 10.0 * w0, 0.2}};
  EXPECT_NEAR(controllerPhase(cg, w0), std::arg(controllerResponse(makeCglpPid(cg), w0)), 1e-12);
  EXPECT_NEAR(controllerPhase(CleggPidParameters{pid, 0.0}, w0),
              std::arg(controllerResponse(makeCleggPid({pid, 0.0}), w0)), 1e-12);
  EXPECT_NEAR(controllerPhase(PciPidParameters{pid, 0.4}, w0), std::arg(controllerResponse(makePciPid({pid, 0.4}), w0)),
              1e-12);
}

}  // namespace
}  // namespace resetlab
