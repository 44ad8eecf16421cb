// SPDX-License-Identifier: GPL-3.0-or-later
// Closed-loop harmonics (DESIGN §3.11) against hand-derived HOSISFs from the closed-form SIDFs of
// DESIGN §3.4, the linear sensitivity, the DF sensitivity of loop.hpp, brute-force sampling of
// the harmonic sums, and the sampled loop of simulation.hpp.
#include "resetlab/harmonics/closed_loop_harmonics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "resetlab/reset/controller.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/reset/loop.hpp"
#include "resetlab/harmonics/reset_count.hpp"
#include "resetlab/simulation/simulation.hpp"
#include "resetlab/structures/structure_tuning.hpp"
#include "resetlab/structures/structures.hpp"
#include "resetlab/study/study.hpp"
#include "resetlab/structures/tuning.hpp"
#include "test_helpers.hpp"

namespace resetlab {
namespace {

using testing::complexNear;

const StudyResult& paperStudy() {
  static const StudyResult study = *runStudy(paperDesign());
  return study;
}

const ControllerResult& paperController(const std::string& name) {
  const ControllerResult* c = paperStudy().find(name);
  if (!c || !c->ok()) throw std::runtime_error("the paper design has no usable controller " + name);
  return *c;
}

// Brute force: max |Σ_n |c_n| sin(nθ + ∠c_n)| and its sign changes on a dense grid of one
// period, with std::sin at every sample and harmonic. With 60000 samples the sampled peak lies
// within (15·2π/60000)²/8 ≈ 3e-7 (relative) of the true one for orders up to 15.
struct Dense {
  double peak = 0.0;
  int crossings = 0;
};

Dense dense(const std::vector<Complex>& byOddOrder, int samples = 60000) {
  Dense d;
  int first = 0, last = 0;
  for (int k = 0; k < samples; ++k) {
    const double theta = 2.0 * kPi * k / samples;
    double x = 0.0;
    for (std::size_t m = 0; m < byOddOrder.size(); ++m)
      x += std::abs(byOddOrder[m]) * std::sin(static_cast<double>(2 * m + 1) * theta + std::arg(byOddOrder[m]));
    d.peak = std::max(d.peak, std::abs(x));
    const int sign = (x > 0.0) - (x < 0.0);
    if (sign == 0) continue;
    if (first == 0) first = sign;
    if (last != 0 && sign != last) ++d.crossings;
    last = sign;
  }
  if (first != 0 && first != last) ++d.crossings;
  return d;
}

std::vector<Complex> errorHarmonics(const ClosedLoopHarmonics& h, std::size_t i) {
  std::vector<Complex> out;
  for (int n = 1; n <= h.maxOrder; n += 2) out.push_back(h.sensitivity(i, n));
  return out;
}

std::vector<Complex> resetInputHarmonics(const ClosedLoopHarmonics& h, std::size_t i) {
  std::vector<Complex> out;
  for (int n = 1; n <= h.maxOrder; n += 2) out.push_back(h.resetInputSensitivity(i, n));
  return out;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(ClosedLoopHarmonics, GammaOneHasNoHigherHarmonicsAndIsTheLinearSensitivity) {
  // Reset PID A as the paper's rule tunes it (the study's reset_a).
  ResetPidParameters p = tuneResetPid(paperStudy().plant, hzToRadPerSec(150.0), 45.0, std::nullopt, 0.7).parameters;
  p.gamma = 1.0;
  const Controller c = makeResetPid(p);
  const TransferFunction plant = *paperStudy().plant.model();
  const TransferFunction linear = baseLinearTransferFunction(c);
  const std::vector<double> omega = logspace(hzToRadPerSec(1.0), hzToRadPerSec(2000.0), 25);
  const ClosedLoopHarmonics h = closedLoopHarmonics(lureForm(c, plant), omega, 15);
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const Complex s = 1.0 / (1.0 + linear.at(omega[i]) * plant.at(omega[i]));
    EXPECT_TRUE(complexNear(h.sensitivity(i, 1), s, 1e-10)) << "ω = " << omega[i];
    for (int n = 3; n <= 15; n += 2) {
      EXPECT_EQ(h.sensitivity(i, n), Complex(0.0)) << "n = " << n;
      EXPECT_EQ(h.resetInputSensitivity(i, n), Complex(0.0)) << "n = " << n;
    }
    EXPECT_NEAR(h.pseudoSensitivity[i], std::abs(s), 1e-10 * std::abs(s)) << "ω = " << omega[i];
    EXPECT_EQ(h.sigma2[i], 0.0);
    EXPECT_EQ(h.predictedResetsPerPeriod[i], 2);
  }
}

// A Clegg integrator (γ = 0) followed by C_pos(s) = K(s/2 + 1)/(s/20 + 1) on P(s) = 1/(s + 1).
// DESIGN §3.4: H₁ = (1 + j4/π)/(jω), H_n = 4/(πnω) for odd n ≥ 3; R_bl = 1/s. With C_pre = 1 and
// C_par = 0 the maps are G_wz = G_wy = 1, G_uz = G_uy = −P C_pos, so
//   S¹ = 1/(1 + P C_pos H₁),  S^n_wz = S^n_wy = −P C_pos H_n S¹ e^{j(n−1)∠S¹}/(1 + P C_pos R_bl),
// with P C_pos and R_bl at jnω.
TEST(ClosedLoopHarmonics, CleggIntegratorLoopMatchesHandDerivedHosisfs) {
  const double k = 3.0;
  Controller c;
  c.resetElement = cleggIntegrator(0.0);
  c.linearPart = tf({k / 2.0, k}, {1.0 / 20.0, 1.0});
  const TransferFunction plant = tf({1.0}, {1.0, 1.0});
  const auto pc = [k](double w) {
    const Complex s(0.0, w);
    return k * (s / 2.0 + 1.0) / (s / 20.0 + 1.0) / (s + 1.0);
  };
  const std::vector<double> omega = {0.3, 1.0, 2.5, 7.0, 40.0};
  const int order = 15;
  const ClosedLoopHarmonics h = closedLoopHarmonics(lureForm(c, plant), omega, order);
  ASSERT_EQ(h.harmonicCount(), 8);
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const double w = omega[i];
    const Complex h1 = Complex(1.0, 4.0 / kPi) / Complex(0.0, w);
    const Complex s1 = 1.0 / (1.0 + pc(w) * h1);
    std::vector<Complex> expected = {s1};
    for (int n = 3; n <= order; n += 2) {
      const Complex rbl = 1.0 / Complex(0.0, n * w);
      const Complex hn = 4.0 / (kPi * n * w);
      expected.push_back(-pc(n * w) * hn * s1 * std::polar(1.0, (n - 1) * std::arg(s1)) / (1.0 + pc(n * w) * rbl));
    }
    double energy = 0.0;
    for (std::size_t m = 0; m < expected.size(); ++m) {
      const int n = static_cast<int>(2 * m + 1);
      EXPECT_TRUE(complexNear(h.sensitivity(i, n), expected[m], 1e-10)) << "ω = " << w << ", n = " << n;
      EXPECT_TRUE(complexNear(h.resetInputSensitivity(i, n), expected[m], 1e-10)) << "ω = " << w << ", n = " << n;
      energy += std::norm(expected[m]);
    }
    EXPECT_EQ(h.sensitivity(i, 2), Complex(0.0));
    const Dense d = dense(expected);
    EXPECT_NEAR(h.pseudoSensitivity[i], d.peak, 1e-6 * d.peak) << "ω = " << w;
    EXPECT_NEAR(h.sigma2[i], (std::sqrt(energy) - std::abs(s1)) / std::abs(s1), 1e-10) << "ω = " << w;
    EXPECT_EQ(h.predictedResetsPerPeriod[i], d.crossings) << "ω = " << w;
  }
}

// A GFORE (ω_r = 1, γ = 0) with a feed-through D_R = 0.5, which lureForm moves into C_par, with
// C_pos = 2 on P(s) = 1/(s + 1), at ω = 1 where DESIGN §3.4 tabulates H₁, H₃, H₅ (4 digits).
// With C_par = D_R the harmonics circulate through the whole base linear loop:
//   S¹ = 1/(1 + P C_pos (H₁ + D_R)),
//   S^n_wz = −P C_pos H_n S¹ e^{j(n−1)∠S¹}/(1 + P C_pos (R_bl + D_R)),  R_bl = 1/(s + 1).
TEST(ClosedLoopHarmonics, FeedThroughOfTheResetElementActsInParallel) {
  ResetElement r = gfore(1.0, 0.0);
  r.D_R(0, 0) = 0.5;
  Controller c;
  c.resetElement = r;
  c.linearPart = tf({2.0}, {1.0});
  const TransferFunction plant = tf({1.0}, {1.0, 1.0});
  const auto pc = [](double w) { return 2.0 / Complex(1.0, w); };
  const std::vector<double> omega = {1.0};
  const ClosedLoopHarmonics h = closedLoopHarmonics(lureForm(c, plant), omega, 5);

  const Complex h1(0.6660, -0.3340), h3(0.0996, 0.0332), h5(0.0639, 0.0128);
  const Complex s1 = 1.0 / (1.0 + pc(1.0) * (h1 + 0.5));
  EXPECT_TRUE(complexNear(h.sensitivity(0, 1), s1, 2e-4));
  EXPECT_TRUE(complexNear(h.sensitivity(0, 1), response(ResponseKind::Sensitivity, c, plant, 1.0), 1e-12));
  const auto harmonic = [&](int n, Complex hn) {
    const Complex rbl = 1.0 / Complex(1.0, n);
    return -pc(n) * hn * s1 * std::polar(1.0, (n - 1) * std::arg(s1)) / (1.0 + pc(n) * (rbl + 0.5));
  };
  // Relative tolerances from the table's last digit (|H₃| ≈ 0.105, |H₅| ≈ 0.065).
  EXPECT_TRUE(complexNear(h.sensitivity(0, 3), harmonic(3, h3), 2e-3));
  EXPECT_TRUE(complexNear(h.sensitivity(0, 5), harmonic(5, h5), 3e-3));
  // y = z when C_pre = 1, so the two maps share their harmonics.
  for (int n : {1, 3, 5}) EXPECT_EQ(h.resetInputSensitivity(0, n), h.sensitivity(0, n));
}

TEST(ClosedLoopHarmonics, FirstHarmonicIsTheDescribingFunctionSensitivity) {
  const std::vector<double> omega = logspace(hzToRadPerSec(1.0), hzToRadPerSec(2000.0), 200);
  for (const char* name : {"reset_a", "reset_b"}) {
    const Controller& c = paperController(name).controller;
    const ClosedLoopHarmonics h = closedLoopHarmonics(lureForm(c, paperStudy().plant), omega, 15);
    for (std::size_t i = 0; i < omega.size(); ++i) {
      const Complex df = response(ResponseKind::Sensitivity, c, paperStudy().plant, omega[i]);
      ASSERT_TRUE(complexNear(h.sensitivity(i, 1), df, 1e-12)) << name << " at " << radPerSecToHz(omega[i]) << " Hz";
    }
  }
}

TEST(ClosedLoopHarmonics, PseudoSensitivityIsTheDensePeakOfTheHarmonicSum) {
  const std::vector<double> omega = logspace(hzToRadPerSec(1.0), hzToRadPerSec(2000.0), 10);
  for (const char* name : {"reset_a", "reset_b"}) {
    const ClosedLoopHarmonics h =
        closedLoopHarmonics(lureForm(paperController(name).controller, paperStudy().plant), omega, 15);
    for (std::size_t i = 0; i < omega.size(); ++i) {
      const Dense z = dense(errorHarmonics(h, i));
      EXPECT_NEAR(h.pseudoSensitivity[i], z.peak, 1e-6 * z.peak) << name << " at " << radPerSecToHz(omega[i]) << " Hz";
      EXPECT_EQ(h.predictedResetsPerPeriod[i], dense(resetInputHarmonics(h, i)).crossings)
          << name << " at " << radPerSecToHz(omega[i]) << " Hz";
    }
  }
}

// The loop suppresses the harmonics nω only up to about the crossover, so the sum needs orders
// well past ω_c/ω. N = 15 is converged to 0.05 dB down to 4ω_c/15 (40 Hz for A, 53 Hz for B).
TEST(ClosedLoopHarmonics, FifteenHarmonicsAgreeWithThirtyOneDownToAQuarterOfTheCrossover) {
  for (const char* name : {"reset_a", "reset_b"}) {
    const ControllerResult& c = paperController(name);
    const std::vector<double> omega = logspace(4.0 * c.crossover / 15.0, hzToRadPerSec(2000.0), 120);
    const LureLoop loop = lureForm(c.controller, paperStudy().plant);
    const ClosedLoopHarmonics h15 = closedLoopHarmonics(loop, omega, 15);
    const ClosedLoopHarmonics h31 = closedLoopHarmonics(loop, omega, 31);
    for (std::size_t i = 0; i < omega.size(); ++i)
      EXPECT_NEAR(toDb(h15.pseudoSensitivity[i]), toDb(h31.pseudoSensitivity[i]), 0.05)
          << name << " at " << radPerSecToHz(omega[i]) << " Hz";
  }
}

// Below that, N ≥ 8ω_c/ω (harmonics up to eight times the crossover) is converged to 0.05 dB.
TEST(ClosedLoopHarmonics, LowFrequenciesConvergeWithHarmonicsUpToEightTimesTheCrossover) {
  for (const char* name : {"reset_a", "reset_b"}) {
    const ControllerResult& c = paperController(name);
    const LureLoop loop = lureForm(c.controller, paperStudy().plant);
    for (double hz : {5.0, 10.0, 20.0}) {
      const std::vector<double> omega = {hzToRadPerSec(hz)};
      const int order = static_cast<int>(std::ceil(8.0 * c.crossover / omega[0])) | 1;
      const double low = closedLoopHarmonics(loop, omega, order).pseudoSensitivity[0];
      const double high = closedLoopHarmonics(loop, omega, 2 * order + 1).pseudoSensitivity[0];
      EXPECT_NEAR(toDb(low), toDb(high), 0.05) << name << " at " << hz << " Hz, N = " << order;
    }
  }
}

// The sampled loop (DESIGN §3.8) with a sine a·sin(ωt) as measurement noise, r = 0: after settling
// (≥ 0.2 s and ≥ 20 periods), the peak of |e|/a = |y + n|/a over 12 whole periods and the resets
// in each period.
struct SampledRun {
  double peakDb = 0.0;
  int maxResets = 0;
  int minResets = 0;
};

SampledRun sineAtTheSensor(const Controller& c, const MassSpringDamper& stage, double hz) {
  const double fs = 20000.0, a = 100e-9;
  const double samplesPerPeriod = fs / hz;
  const auto settle = static_cast<std::size_t>(std::ceil(std::max(0.2, 20.0 / hz) * fs));
  const auto total = settle + static_cast<std::size_t>(std::ceil(12.0 * samplesPerPeriod));
  SimulationInput in;
  in.reference.assign(total, 0.0);
  for (std::size_t k = 0; k < total; ++k)
    in.noise.push_back(a * std::sin(2.0 * kPi * hz * static_cast<double>(k) / fs));
  const SimulationResult run = simulateClosedLoop(c, stage, fs, in);
  EXPECT_FALSE(run.diverged);
  std::vector<double> error;
  for (std::size_t k = settle; k < run.y.size(); ++k) error.push_back((run.y[k] + in.noise[k]) / a);
  const PeriodResetCounts counts = resetsPerPeriod(std::span(run.reset).subspan(settle), samplesPerPeriod);
  const PeriodPeaks peaks = peakPerPeriod(error, samplesPerPeriod);
  EXPECT_GE(peaks.perPeriod.size(), 10u);
  return {toDb(peaks.max), counts.max, *std::min_element(counts.perPeriod.begin(), counts.perPeriod.end())};
}

void expectAgreementWithTheSampledLoop(const Controller& c, const MassSpringDamper& stage,
                                       const std::vector<double>& hz) {
  std::vector<double> omega;
  for (double f : hz) omega.push_back(hzToRadPerSec(f));
  const ClosedLoopHarmonics h = closedLoopHarmonics(lureForm(c, stage.transferFunction()), omega, 15);
  for (std::size_t i = 0; i < hz.size(); ++i) {
    const SampledRun run = sineAtTheSensor(c, stage, hz[i]);
    EXPECT_EQ(run.maxResets, 2) << hz[i] << " Hz";
    EXPECT_EQ(run.minResets, 2) << hz[i] << " Hz";
    EXPECT_EQ(h.predictedResetsPerPeriod[i], 2) << hz[i] << " Hz";
    EXPECT_NEAR(toDb(h.pseudoSensitivity[i]), run.peakDb, 0.5) << hz[i] << " Hz";
  }
}

TEST(ClosedLoopHarmonics, PseudoSensitivityMatchesTheSampledLoopAboveCrossoverOnResetPidA) {
  expectAgreementWithTheSampledLoop(paperController("reset_a").controller, paperStudy().design.plant.model,
                                    {300.0, 500.0, 1000.0, 1500.0});
}

TEST(ClosedLoopHarmonics, PseudoSensitivityMatchesTheSampledLoopOnAnotherStageAndCrossover) {
  // A lighter, softer stage (resonance 39.8 Hz) with an 80 Hz crossover and 50° phase margin.
  const MassSpringDamper stage{0.8, 10.0, 5.0e4};
  const ResetPidTuning t = tuneResetPid(stage.transferFunction(), hzToRadPerSec(80.0), 50.0, std::nullopt, 0.7);
  expectAgreementWithTheSampledLoop(makeResetPid(t.parameters), stage, {200.0, 300.0, 500.0, 1000.0});
}

TEST(ClosedLoopHarmonics, LureFormOfAChainKeepsItsBlocks) {
  // C_pre, C_par (plus R's feed-through), C_pos and C_s go where they are.
  Controller c;
  c.resetElement = resetElement(Eigen::MatrixXd::Constant(1, 1, -2.0), Eigen::MatrixXd::Constant(1, 1, 2.0),
                                Eigen::MatrixXd::Constant(1, 1, 1.0), Eigen::MatrixXd::Constant(1, 1, 0.25),
                                Eigen::MatrixXd::Constant(1, 1, 0.1));
  c.pre = tf({1.0, 3.0}, {1.0, 30.0});
  c.parallel = tf({2.0}, {1.0, 1.0});
  c.linearPart = tf({5.0}, {0.1, 1.0});
  c.shapingFilter = tf({1.0, 1.0}, {0.1, 1.0});
  const TransferFunction plant = tf({1.0}, {1.0, 1.0, 0.0});
  const LureLoop loop = lureForm(c, plant);
  EXPECT_EQ(loop.reset.D_R(0, 0), 0.0);
  for (double w : {0.3, 4.0, 70.0}) {
    EXPECT_TRUE(complexNear(loop.pre(w), c.pre.at(w), 1e-15));
    EXPECT_TRUE(complexNear(loop.parallel(w), c.parallel.at(w) + 0.25, 1e-15));
    EXPECT_TRUE(complexNear(loop.post(w), c.linearPart.at(w), 1e-15));
    EXPECT_TRUE(complexNear(loop.shaping(w), c.shapingFilter->at(w), 1e-15));
  }
}

TEST(ClosedLoopHarmonics, AUnitShapingFilterChangesNothing) {
  const std::vector<double> omega = logspace(hzToRadPerSec(5.0), hzToRadPerSec(2000.0), 40);
  const Controller& a = paperController("reset_a").controller;
  Controller shaped = a;
  shaped.shapingFilter = tf({1.0}, {1.0});
  const ClosedLoopHarmonics plain = closedLoopHarmonics(lureForm(a, paperStudy().plant), omega, 15);
  const ClosedLoopHarmonics unit = closedLoopHarmonics(lureForm(shaped, paperStudy().plant), omega, 15);
  for (std::size_t i = 0; i < plain.errorHarmonics.size(); ++i) {
    ASSERT_TRUE(complexNear(unit.errorHarmonics[i], plain.errorHarmonics[i], 1e-12)) << i;
    ASSERT_TRUE(complexNear(unit.resetInputHarmonics[i], plain.resetInputHarmonics[i], 1e-12)) << i;
  }
  EXPECT_EQ(unit.predictedResetsPerPeriod, plain.predictedResetsPerPeriod);
}

TEST(ClosedLoopHarmonics, ChainsAndShapingFiltersMatchTheSampledLoopAboveCrossover) {
  // The generalised Lur'e form against the simulation: the GFORE after Σ_nr (C_pre ≠ 1), the
  // PID with a Clegg integrator (C_par = 1), and Reset PID A resetting on a lead–lag C_s e.
  const PlantResponse& plant = paperStudy().plant;
  const MassSpringDamper& stage = paperStudy().design.plant.model;
  const double wc = hzToRadPerSec(150.0);
  ResetPidParameters after = tuneResetPid(plant, wc, 45.0, std::nullopt, 0.7).parameters;
  after.placement = ResetPlacement::AfterLinearPart;
  expectAgreementWithTheSampledLoop(makeResetPid(after), stage, {300.0, 500.0, 1000.0});
  const PidTuning pid = tunePid(plant, wc, 45.0);
  expectAgreementWithTheSampledLoop(makeCleggPid({pid.parameters, 0.0}), stage, {300.0, 500.0, 1000.0});
  const TransferFunction cs = tf({1.0 / hzToRadPerSec(300.0), 1.0}, {1.0 / hzToRadPerSec(3000.0), 1.0});
  const ResetPidParameters shaped =
      tuneResetPid(plant, wc, 45.0, std::nullopt, 0.7, {}, ResetPlacement::BeforeLinearPart, cs).parameters;
  expectAgreementWithTheSampledLoop(makeResetPid(shaped, cs), stage, {300.0, 500.0, 1000.0});
}

TEST(ClosedLoopHarmonics, BadInputIsRejectedWithAMessageNamingIt) {
  const LureLoop loop = lureForm(paperController("reset_a").controller, paperStudy().plant);
  const std::vector<double> omega = {100.0};
  EXPECT_NE(messageOf([&] { closedLoopHarmonics(loop, omega, 4); }).find("maxOrder must be odd and >= 1"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { closedLoopHarmonics(loop, omega, 0); }).find("got 0"), std::string::npos);
  EXPECT_NE(messageOf([&] { closedLoopHarmonics(loop, omega, -3); }).find("maxOrder"), std::string::npos);
  for (double bad : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    const std::vector<double> w = {10.0, bad};
    EXPECT_NE(messageOf([&] { closedLoopHarmonics(loop, w, 15); }).find("omega[1] must be finite and > 0"),
              std::string::npos)
        << bad;
  }
  const std::string linear = messageOf([&] { lureForm(paperController("pid").controller, paperStudy().plant); });
  EXPECT_NE(linear.find("linear"), std::string::npos) << linear;
  EXPECT_NE(linear.find("no higher harmonics"), std::string::npos) << linear;

  LureLoop feedThrough = loop;
  feedThrough.reset.D_R(0, 0) = 0.1;
  EXPECT_NE(messageOf([&] { closedLoopHarmonics(feedThrough, omega, 15); }).find("strictly proper"), std::string::npos);
  LureLoop noPlant = loop;
  noPlant.plant = nullptr;
  EXPECT_NE(messageOf([&] { closedLoopHarmonics(noPlant, omega, 15); }).find("plant"), std::string::npos);

  const ClosedLoopHarmonics h = closedLoopHarmonics(loop, omega, 15);
  EXPECT_NE(messageOf([&] { h.sensitivity(0, 17); }).find("order must be in [1, 15]"), std::string::npos);
  EXPECT_NE(messageOf([&] { h.sensitivity(1, 1); }).find("index 1"), std::string::npos);
}

}  // namespace
}  // namespace resetlab
