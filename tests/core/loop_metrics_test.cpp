// SPDX-License-Identifier: GPL-3.0-or-later
// Textbook loops with margins derived by hand.
#include "resetlab/lti/loop_metrics.hpp"

#include <gtest/gtest.h>

#include "resetlab/base/errors.hpp"
#include "resetlab/plant/plant.hpp"
#include "resetlab/structures/tuning.hpp"

namespace resetlab {
namespace {

MetricProbes wideGrid() {
  MetricProbes p;
  p.gridStart = 1e-3;
  p.gridStop = 1e3;
  p.lowFrequency = 0.1;
  p.highFrequency = 10.0;
  return p;
}

TEST(LoopMetrics, IntegratorWithLag) {
  // L = 1/(s(s+1)): |L| = 1 at ω⁴ + ω² − 1 = 0 → ω_c = √((√5 − 1)/2) = 0.78615;
  // PM = 90° − atan(ω_c) = 51.827°; the phase never reaches −180°: no gain margin.
  // T = 1/(s² + s + 1): |T|² = 1/2 at ω⁴ − ω² − 1 = 0 → ω_b = √((1 + √5)/2) = 1.27202.
  const auto L = [](double w) { const Complex s(0, w); return 1.0 / (s * (s + 1.0)); };
  const LoopMetrics m = loopMetrics(L, L, wideGrid());
  const double wc = std::sqrt((std::sqrt(5.0) - 1.0) / 2.0);
  ASSERT_TRUE(m.crossover);
  EXPECT_NEAR(*m.crossover, wc, 1e-9);
  EXPECT_NEAR(*m.phaseMarginDeg, 90.0 - radToDeg(std::atan(wc)), 1e-7);
  EXPECT_NEAR(*m.phaseMarginDeg, 51.827, 1e-3);
  EXPECT_FALSE(m.gainMarginDb);
  ASSERT_TRUE(m.bandwidth);
  EXPECT_NEAR(*m.bandwidth, std::sqrt((1.0 + std::sqrt(5.0)) / 2.0), 1e-9);
  // Controller gains at the probes: |L(j0.1)| = 1/(0.1·√1.01).
  EXPECT_NEAR(m.lowFrequencyGainDb, toDb(1.0 / (0.1 * std::sqrt(1.01))), 1e-9);
}

TEST(LoopMetrics, ThirdOrderLagGainMargin) {
  // L = 2/(s+1)³: phase −180° at ω = √3 (each pole 60°), |L| = 2/8 → GM = 20 log 4 = 12.041 dB.
  // |L| = 1 at (1 + ω²)^{3/2} = 2 → ω_c = √(2^{2/3} − 1) = 0.76642; PM = 180° − 3 atan(ω_c).
  const auto L = [](double w) { const Complex s(0, w); return 2.0 / ((s + 1.0) * (s + 1.0) * (s + 1.0)); };
  const LoopMetrics m = loopMetrics(L, L, wideGrid());
  ASSERT_TRUE(m.gainMarginDb);
  EXPECT_NEAR(*m.gainMarginDb, 20.0 * std::log10(4.0), 1e-8);
  EXPECT_NEAR(*m.phaseCrossover, std::sqrt(3.0), 1e-9);
  const double wc = std::sqrt(std::pow(2.0, 2.0 / 3.0) - 1.0);
  EXPECT_NEAR(*m.crossover, wc, 1e-9);
  EXPECT_NEAR(*m.phaseMarginDeg, 180.0 - 3.0 * radToDeg(std::atan(wc)), 1e-7);
  // |S| peaks where |1 + L| is smallest; for this loop the closed form S = (s+1)³/((s+1)³ + 2)
  // at ω = √3: |(1+j√3)³| = 8, (1+j√3)³ = −8 → |S| = 8/6 → 2.499 dB; the peak is at least that.
  EXPECT_GE(m.peakSensitivityDb, toDb(8.0 / 6.0) - 1e-9);
}

TEST(LoopMetrics, NoCrossoverGivesEmptyMargins) {
  const auto L = [](double w) { return 0.5 / (Complex(0, w) + 1.0); };  // |L| < 1 everywhere
  const LoopMetrics m = loopMetrics(L, L, wideGrid());
  EXPECT_FALSE(m.crossover);
  EXPECT_FALSE(m.phaseMarginDeg);
  EXPECT_FALSE(m.gainMarginDb);
  EXPECT_FALSE(m.bandwidth);  // |T| = 1/3 at DC already below −3 dB
}

TEST(LoopMetrics, UnwrappedPhaseIsContinuous) {
  // 1/(s+1)⁴ goes to −360°: unwrapped, the phase at ω = 10 is −4 atan(10) = −335.7°.
  const std::vector<double> w = logspace(1e-2, 10.0, 200);
  std::vector<Complex> g;
  for (double x : w) g.push_back(std::pow(1.0 / (Complex(0, x) + 1.0), 4));
  const std::vector<double> p = unwrappedPhase(g);
  EXPECT_NEAR(radToDeg(p.back()), -4.0 * radToDeg(std::atan(10.0)), 1e-9);
}

TEST(LoopMetrics, Logspace) {
  const std::vector<double> w = logspace(1.0, 1000.0, 4);
  ASSERT_EQ(w.size(), 4u);
  EXPECT_NEAR(w[1], 10.0, 1e-12);
  EXPECT_NEAR(w[2], 100.0, 1e-10);
  EXPECT_EQ(w[3], 1000.0);
}

// The analysis grid (1000 base points, subdivided where the response moves fast) gives the same
// metrics as a uniform grid 16 times finer, on the paper's controllers across their design ranges
// and on a stage ten times less damped than the default.
void expectSameMetrics(const FrequencyFunction& loop, const FrequencyFunction& controller, const std::string& what) {
  MetricProbes fine;
  fine.gridPoints = 16000;
  const LoopMetrics a = loopMetrics(loop, controller);
  const LoopMetrics b = loopMetrics(loop, controller, fine);
  ASSERT_EQ(a.crossover.has_value(), b.crossover.has_value()) << what;
  if (a.crossover) {
    EXPECT_NEAR(*a.crossover / *b.crossover, 1.0, 1e-10) << what;
    EXPECT_NEAR(*a.phaseMarginDeg, *b.phaseMarginDeg, 1e-8) << what;
  }

  ASSERT_EQ(a.gainMarginDb.has_value(), b.gainMarginDb.has_value()) << what;
  if (a.gainMarginDb) {
    EXPECT_NEAR(*a.gainMarginDb, *b.gainMarginDb, 1e-8) << what;
  }
  ASSERT_EQ(a.bandwidth.has_value(), b.bandwidth.has_value()) << what;
  if (a.bandwidth) {
    EXPECT_NEAR(*a.bandwidth / *b.bandwidth, 1.0, 1e-10) << what;
  }
  EXPECT_NEAR(a.peakSensitivityDb, b.peakSensitivityDb, 1e-8) << what;
}

TEST(LoopMetrics, AnalysisGridAgreesWithAFineUniformGrid) {
  MassSpringDamper lightlyDamped;
  lightlyDamped.damping /= 10.0;
  for (const MassSpringDamper& stage : {MassSpringDamper{}, lightlyDamped}) {
    const TransferFunction plant = stage.transferFunction();
    for (double fc : {60.0, 150.0, 200.0, 400.0}) {
      const double wc = hzToRadPerSec(fc);
      try {
        const Controller pid = makePid(tunePid(plant, wc, 45.0).parameters);
        expectSameMetrics([&](double w) { return controllerResponse(pid, w) * plant.at(w); },
                          [&](double w) { return controllerResponse(pid, w); }, "PID at " + std::to_string(fc) + " Hz");
      } catch (const DesignError&) {
      }
      for (double gamma : {-0.8, -0.3, 0.0, 0.5, 0.9}) {
        for (double alpha : {0.3, 0.7, 1.5}) {
          const Controller c = makeResetPid(tuneResetPid(plant, wc, 45.0, gamma, alpha).parameters);
          expectSameMetrics([&](double w) { return controllerResponse(c, w) * plant.at(w); },
                            [&](double w) { return controllerResponse(c, w); },
                            "Reset PID at " + std::to_string(fc) + " Hz, γ = " + std::to_string(gamma) +
                                ", α = " + std::to_string(alpha));
        }
      }
    }
  }
}

TEST(LoopMetrics, AnalysisGridResolvesAResonance) {
  // A resonance with ζ = 0.001 turns the phase by 180° within ±0.1 % of its frequency, inside one
  // step of the base grid: the grid is subdivided there, so the phase never jumps by more than 15°.
  const auto L = [](double w) {
    const Complex s(0, w);
    return 1e4 / (s * s + 2.0 * 0.001 * 100.0 * s + 1e4);
  };
  const AnalysisGrid g = analysisGrid(L, wideGrid());
  EXPECT_GT(g.omega.size(), 1000u);
  for (std::size_t i = 1; i < g.omega.size(); ++i) {
    ASSERT_GT(g.omega[i], g.omega[i - 1]);
    EXPECT_LE(std::abs(std::arg(g.response[i] / g.response[i - 1])), degToRad(15.0) + 1e-12) << g.omega[i];
  }
}

}  // namespace
}  // namespace resetlab
