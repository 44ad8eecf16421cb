// SPDX-License-Identifier: GPL-3.0-or-later
// The move-and-settle time (DESIGN §4) against closed forms: an error E₀e^{−t/τ} after a move's
// end settles at τ·ln(E₀/band); a sampled loop (ZOH mass with damping under proportional control)
// whose error is the sum of its two discrete modes settles where the slow mode crosses the band;
// an error that never leaves the band settles at 0, one still outside it when the next move starts
// does not settle, and the worst move is the one reported.
#include "resetlab/simulation/move_settle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "resetlab/base/errors.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/reset/controller.hpp"
#include "resetlab/simulation/simulation.hpp"
#include "resetlab/study/metric_table.hpp"

namespace resetlab {
namespace {

constexpr double kH = 1.0 / 20000.0;  // s, the paper's f_s
constexpr double kBand = 10e-9;       // m, scenario.settle_band_nm's default

// An error of `before` until sample `end`, then ±E₀e^{−(k − end)h/τ}, `samples` long.
std::vector<double> exponentialAfter(std::size_t end, std::size_t samples, double e0, double tau, double before) {
  std::vector<double> e(samples, before);
  for (std::size_t k = end; k < samples; ++k) e[k] = e0 * std::exp(-static_cast<double>(k - end) * kH / tau);
  return e;
}

TEST(MoveAndSettle, AnExponentialSettlesAtTauTimesTheLogOfItsRatioToTheBand) {
  const double tau = 0.01;
  for (const double e0 : {400e-9, -400e-9, 35e-9}) {
    const std::vector<double> e = exponentialAfter(100, 4000, e0, tau, 2e-6);  // a large error during the move
    const MoveSettle s = moveAndSettle(e, kH, std::vector<std::size_t>{0}, std::vector<std::size_t>{100}, kBand);
    ASSERT_TRUE(s.worst) << e0;
    // The first sample at or after τ ln(|E₀|/band): within one sample of the closed form, never before it.
    const double closedForm = tau * std::log(std::abs(e0) / kBand);
    EXPECT_GE(*s.worst, closedForm - 1e-12) << e0;
    EXPECT_LT(*s.worst, closedForm + kH) << e0;
    EXPECT_EQ(s.worstMove, 0u);
    ASSERT_EQ(s.moves.size(), 1u);
    EXPECT_EQ(s.moves[0], s.worst);
  }
}

// A unit mass with damping c and no stiffness, P(s) = 1/(s(s + c)), under u = K e, sampled with
// a ZOH at h and a step reference r at t = 0 (a move that ends at once). With Φ = e^{Ah} and
// Γ = ∫₀ʰ e^{Aτ}B dτ of ẋ = [x₂, −c x₂ + u], the error is e_k = −x₁ + r with
// z_{k+1} = (Φ − ΓK[1 0]) z_k, z = x − [r, 0]: e_k = α λ₁^k + β λ₂^k, λ the eigenvalues of that
// matrix, α + β = e₀ = r and αλ₁ + βλ₂ = e₁ = r(1 − KΓ₁). The fast mode is gone long before the
// slow one reaches the band, so the error settles at the first k with α λ₁^k ≤ band:
// k = ⌈ln(band/α)/ln λ₁⌉.
TEST(MoveAndSettle, ASampledLoopSettlesWhereItsSlowModeCrossesTheBand) {
  const double c = 10100.0, gain = 1.0e6, r = 400e-9;  // continuous poles near −100 and −10⁴ rad/s
  const double decay = std::exp(-c * kH);
  const double phi12 = (1.0 - decay) / c, phi22 = decay;
  const double gamma1 = (kH - (1.0 - decay) / c) / c, gamma2 = (1.0 - decay) / c;
  const double trace = 1.0 - gain * gamma1 + phi22;
  const double det = (1.0 - gain * gamma1) * phi22 + gain * gamma2 * phi12;
  const double root = std::sqrt(trace * trace - 4.0 * det);
  const double slow = (trace + root) / 2.0, fast = (trace - root) / 2.0;
  ASSERT_GT(fast, 0.0);
  ASSERT_LT(slow, 1.0);
  const double e1 = r * (1.0 - gain * gamma1);
  const double alpha = (e1 - fast * r) / (slow - fast), beta = r - alpha;
  const auto closedForm = [&](std::size_t k) {
    return alpha * std::pow(slow, static_cast<double>(k)) + beta * std::pow(fast, static_cast<double>(k));
  };
  const auto settleSample = static_cast<std::size_t>(std::ceil(std::log(kBand / alpha) / std::log(slow)));
  ASSERT_GT(settleSample, 100u);
  ASSERT_LT(std::abs(beta) * std::pow(fast, 100.0), 1e-6 * kBand);  // the fast mode is gone

  Controller gainOnly;
  gainOnly.linearPart = tf({gain}, {1.0});
  MassSpringDamper stage;
  stage.mass = 1.0;
  stage.damping = c;
  stage.stiffness = 0.0;
  SimulationInput step;
  step.reference.assign(2 * settleSample, r);
  const SimulationResult run = simulateClosedLoop(gainOnly, stage, 1.0 / kH, step);
  ASSERT_EQ(run.e.size(), step.reference.size());
  for (std::size_t k : {std::size_t{0}, std::size_t{1}, std::size_t{10}, settleSample - 1, settleSample})
    EXPECT_NEAR(run.e[k], closedForm(k), 1e-9 * r) << "sample " << k;

  const MoveSettle s = moveAndSettle(run.e, kH, std::vector<std::size_t>{0}, std::vector<std::size_t>{0}, kBand);
  ASSERT_TRUE(s.worst);
  EXPECT_NEAR(*s.worst, static_cast<double>(settleSample) * kH, 1e-12);
}

TEST(MoveAndSettle, AnErrorThatNeverLeavesTheBandSettlesAtZero) {
  std::vector<double> e(500, 0.0);
  for (std::size_t k = 0; k < e.size(); ++k) e[k] = 0.9 * kBand * std::sin(0.01 * static_cast<double>(k));
  e[10] = 5.0 * kBand;  // during the move: it does not count
  const MoveSettle s = moveAndSettle(e, kH, std::vector<std::size_t>{0}, std::vector<std::size_t>{20}, kBand);
  ASSERT_TRUE(s.worst);
  EXPECT_EQ(*s.worst, 0.0);
}

TEST(MoveAndSettle, AnErrorOutsideTheBandWhenTheNextMoveStartsDoesNotSettle) {
  // Three moves: the first settles in its dwell, the second is still 2·band off when the third
  // starts, the third settles before the run ends.
  std::vector<double> e(3000, 0.0);
  const std::vector<std::size_t> starts{0, 1000, 2000}, ends{500, 1500, 2500};
  for (std::size_t k = 500; k < 1000; ++k) e[k] = 300e-9 * std::exp(-static_cast<double>(k - 500) * kH / 0.002);
  for (std::size_t k = 1500; k <= 2000; ++k) e[k] = 2.0 * kBand;  // up to the third move's first sample
  for (std::size_t k = 2500; k < 3000; ++k) e[k] = 100e-9 * std::exp(-static_cast<double>(k - 2500) * kH / 0.001);
  const MoveSettle s = moveAndSettle(e, kH, starts, ends, kBand);
  ASSERT_EQ(s.moves.size(), 3u);
  ASSERT_TRUE(s.moves[0]);
  EXPECT_NEAR(*s.moves[0], 0.002 * std::log(30.0), kH);
  EXPECT_FALSE(s.moves[1]);
  ASSERT_TRUE(s.moves[2]);
  EXPECT_NEAR(*s.moves[2], 0.001 * std::log(10.0), kH);
  EXPECT_FALSE(s.worst);
  EXPECT_EQ(s.worstMove, 1u);
  // Back to back (the next move starts where this one ends), a move settles at 0 or not at all.
  const std::vector<double> two{0.0, 5e-9, 20e-9, 0.0};
  const MoveSettle backToBack =
      moveAndSettle(two, kH, std::vector<std::size_t>{0, 1, 2}, std::vector<std::size_t>{1, 2, 3}, kBand);
  ASSERT_TRUE(backToBack.moves[0]);
  EXPECT_EQ(*backToBack.moves[0], 0.0);
  EXPECT_FALSE(backToBack.moves[1]);
}

TEST(MoveAndSettle, TheWorstMoveIsReported) {
  std::vector<double> e(2000, 0.0);
  const std::vector<std::size_t> starts{0, 1000}, ends{100, 1100};
  for (std::size_t k = 100; k < 1000; ++k) e[k] = 50e-9 * std::exp(-static_cast<double>(k - 100) * kH / 0.001);
  for (std::size_t k = 1100; k < 2000; ++k) e[k] = 50e-9 * std::exp(-static_cast<double>(k - 1100) * kH / 0.003);
  const MoveSettle s = moveAndSettle(e, kH, starts, ends, kBand);
  ASSERT_TRUE(s.worst);
  EXPECT_EQ(s.worstMove, 1u);
  EXPECT_NEAR(*s.worst, 0.003 * std::log(5.0), kH);
}

// The metric tracking.settle_ms of the study: with a band wider than any error of the run (the
// paper's tracking errors stay below 1 µm), every move has settled when it ends: 0 ms.
TEST(MoveAndSettle, TheMetricOfAStudyWhoseErrorNeverLeavesTheBandIsZero) {
  Design d = paperDesign();
  d.scenario.settleBand = 1e-6;
  StudyRequest request;
  request.timeDomain = true;
  const auto study = runStudy(d, request);
  const MetricDescriptor& settle = *findMetric("tracking.settle_ms");
  for (const ControllerResult& c : study->controllers) {
    ASSERT_TRUE(c.trackingRun) << c.spec.name;
    const std::vector<double>& e = c.trackingRun->e;
    for (std::size_t k = study->inputs->firstMoveEnd; k < e.size(); ++k)
      ASSERT_LT(std::abs(e[k]), d.scenario.settleBand) << c.spec.name << " sample " << k;
    const MetricValue v = readMetric(settle, c, *study);
    ASSERT_TRUE(v.isNumber()) << c.spec.name;
    EXPECT_EQ(v.number, 0.0) << c.spec.name;
  }
  // Without the runs it is not computed.
  const auto noRuns = runStudy(d);
  EXPECT_EQ(readMetric(settle, noRuns->controllers[0], *noRuns).state, MetricValue::State::NotComputed);
}

TEST(MoveAndSettle, BadInputSaysWhatWasExpected) {
  const std::vector<double> e(10, 0.0);
  const std::vector<std::size_t> zero{0}, nine{9}, twelve{12};
  EXPECT_THROW(moveAndSettle(e, kH, zero, nine, -1e-9), InputError);
  EXPECT_THROW(moveAndSettle(e, 0.0, zero, nine, kBand), InputError);
  EXPECT_THROW(moveAndSettle(e, kH, zero, twelve, kBand), InputError);
  EXPECT_THROW(moveAndSettle(e, kH, std::vector<std::size_t>{}, std::vector<std::size_t>{}, kBand), InputError);
  EXPECT_THROW(moveAndSettle(e, kH, std::vector<std::size_t>{0, 3}, std::vector<std::size_t>{5, 9}, kBand), InputError);
  try {
    moveAndSettle(e, kH, nine, zero, kBand);
    FAIL();
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("move 1 ends before it starts"), std::string::npos) << err.what();
  }
}

}  // namespace
}  // namespace resetlab
