// SPDX-License-Identifier: GPL-3.0-or-later
// The circle criterion for a HIGS (circle_criterion.hpp, DESIGN §3.19). Oracles, derived by hand:
//  - a HIGS on a first-order stable plant P = 1/(s + a) (C_pos = 1): G = P, Re G(jω) = a/(ω² + a²) > 0,
//    so Re(1 + k_h G) > 1 for every k_h, with its infimum 1 as ω → ∞;
//  - the counter-case, a HIGS before the gain ω_n² on P = 1/(s² + 2ζω_n s + ω_n²): with x = ω/ω_n,
//    Re G = (1 − x²)/((1 − x²)² + 4ζ²x²), whose minimum −1/(4ζ(1 + ζ)) lies at x² = 1 + 2ζ (set
//    y = x² − 1 and differentiate y/(y² + 4ζ²y + 4ζ²)): the criterion certifies k_h < 4ζ(1 + ζ) only.
//    At k_h = 2, ω_h = 2π·30 rad/s (its integrator mode alone is unstable there: ω_h > 2ζω_n), the
//    sampled loop diverges (printed below, not asserted: the criterion is sufficient only).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "resetlab/lti/loop_metrics.hpp"
#include "resetlab/simulation/simulation.hpp"
#include "resetlab/stability/circle_criterion.hpp"
#include "resetlab/stability/frf_stability.hpp"
#include "resetlab/stability/stability.hpp"

namespace resetlab {
namespace {

constexpr double kPi = 3.14159265358979323846;

Controller higsAlone(double omegaH, double kH, double gain = 1.0) {
  Controller c;
  c.higs = higs(omegaH, kH);
  c.linearPart = {{gain}, {1.0}};
  return c;
}

TEST(CircleCriterion, FirstOrderStablePlantIsCertifiedForEveryGain) {
  const double a = 40.0;
  const TransferFunction plant = tf({1.0}, {1.0, a});
  for (const double k : {0.01, 1.0, 100.0, 1e5}) {
    const CircleCriterionReport r = circleCriterion(higsAlone(30.0, k), plant);
    EXPECT_EQ(r.verdict, CircleVerdict::Certified) << k << ": " << r.reason;
    EXPECT_NEAR(r.margin, 1.0, 1e-12) << k;
    EXPECT_TRUE(std::isinf(r.worstHz)) << r.worstHz;
    EXPECT_TRUE(std::isinf(r.largestSectorGain));
  }
  const StabilityReport s = analyseStability(higsAlone(30.0, 2.0), plant);
  ASSERT_TRUE(s.circleCriterion.has_value());
  EXPECT_EQ(s.circleCriterion->verdict, CircleVerdict::Certified);
  EXPECT_EQ(s.hBeta, HBetaVerdict::NotChecked);
  EXPECT_NE(s.reason.find("circle criterion"), std::string::npos) << s.reason;
}

constexpr double kZeta = 0.1, kNatural = 2.0 * kPi * 50.0;
const MassSpringDamper kResonant{1.0, 2.0 * kZeta * kNatural, kNatural * kNatural};

TEST(CircleCriterion, ResonantPlantFailsAboveItsHandDerivedGain) {
  const double minRe = -1.0 / (4.0 * kZeta * (1.0 + kZeta));
  const double worstHz = kNatural * std::sqrt(1.0 + 2.0 * kZeta) / (2.0 * kPi);
  const TransferFunction plant = kResonant.transferFunction();
  const CircleCriterionReport fails = circleCriterion(higsAlone(2.0 * kPi * 30.0, 2.0, kNatural * kNatural), plant);
  EXPECT_EQ(fails.verdict, CircleVerdict::NotCertified) << fails.reason;
  EXPECT_NEAR(fails.margin, 1.0 + 2.0 * minRe, 1e-9);
  EXPECT_NEAR(fails.worstHz, worstHz, 1e-6 * worstHz);
  EXPECT_NEAR(fails.largestSectorGain, -1.0 / minRe, 1e-9);
  EXPECT_NE(fails.reason.find("sufficient only"), std::string::npos) << fails.reason;
  const CircleCriterionReport holds = circleCriterion(higsAlone(2.0 * kPi * 30.0, 0.4, kNatural * kNatural), plant);
  EXPECT_EQ(holds.verdict, CircleVerdict::Certified) << holds.reason;
  EXPECT_NEAR(holds.margin, 1.0 + 0.4 * minRe, 1e-9);

  // The same from the frequency response, over a dense grid (the zero-output loop is open: G stable).
  const std::vector<double> omega = logspace(1.0, 1e5, 20000);
  std::vector<Complex> g(omega.size());
  for (std::size_t i = 0; i < omega.size(); ++i) g[i] = kNatural * kNatural * plant.at(omega[i]);
  NyquistReport open;
  open.verdict = NyquistVerdict::Stable;
  const CircleCriterionReport data = circleCriterionFromFrf(omega, g, 2.0, open);
  EXPECT_EQ(data.verdict, CircleVerdict::NotCertified);
  EXPECT_NEAR(data.margin, fails.margin, 1e-4);
  EXPECT_NEAR(data.worstHz, worstHz, 1e-3 * worstHz);

  // What the sampled loop does where the criterion fails: reported, not asserted (the criterion
  // is sufficient only).
  SimulationInput input;
  input.reference.assign(40000, 0.0);
  for (std::size_t i = 0; i < input.reference.size(); ++i)
    input.reference[i] = 1e-6 * std::sin(2.0 * kPi * 10.0 * static_cast<double>(i) / 20000.0);
  const SimulationResult run =
      simulateClosedLoop(higsAlone(2.0 * kPi * 30.0, 2.0, kNatural * kNatural), kResonant, 20000.0, input);
  double peak = 0.0;
  for (std::size_t i = run.e.size() / 2; i < run.e.size(); ++i) peak = std::max(peak, std::abs(run.e[i]));
  std::cout << "[ measured ] k_h = 2 (criterion fails): the simulation " << (run.diverged ? "diverges" : "stays bounded")
            << ", max |e| over the last second " << peak << " m for |r| = 1e-6 m\n";
}

TEST(CircleCriterion, ZeroOutputLoopWithAnIntegratorIsNotCertified) {
  Controller c = higsAlone(30.0, 1.0);
  c.linearPart = integralAction(10.0);  // (1 + 10/s): the zero-output (open) loop has a pole at 0
  const CircleCriterionReport r = circleCriterion(c, tf({1.0}, {1.0, 40.0}));
  EXPECT_EQ(r.verdict, CircleVerdict::NotCertified);
  EXPECT_NE(r.reason.find("output set to zero"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace resetlab
