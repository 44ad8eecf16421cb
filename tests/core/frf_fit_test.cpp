// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/plant/frf_fit.hpp"

#include <gtest/gtest.h>

#include "resetlab/base/errors.hpp"
#include "synthetic_frf.hpp"
#include "test_helpers.hpp"

namespace resetlab {
namespace {

MeasuredFrf defaultStageData(double delay = 0.0, int points = 1000) {
  return testing::sampledFrf(defaultStage().transferFunction(), testing::logspaceHz(1.0, 1e4, points), delay,
                             "stage.csv");
}

void expectParameters(const MassSpringDamper& got, const MassSpringDamper& truth, double relTol) {
  EXPECT_NEAR(got.mass, truth.mass, relTol * truth.mass);
  EXPECT_NEAR(got.damping, truth.damping, relTol * truth.damping);
  EXPECT_NEAR(got.stiffness, truth.stiffness, relTol * truth.stiffness);
}

TEST(FrfFit, RecoversTheDefaultStageFromNoiseFreeData) {
  MassSpringDamperFitOptions noDelay;
  noDelay.fixedDelay = 0.0;
  const MassSpringDamperFit fit = fitMassSpringDamper(defaultStageData(), 100.0, 300.0, noDelay);
  expectParameters(fit.model, defaultStage(), 1e-3);
  EXPECT_EQ(fit.delay, 0.0);
  EXPECT_FALSE(fit.delayFitted);
  EXPECT_EQ(fit.fitBandLowHz, 100.0);
  EXPECT_EQ(fit.fitBandHighHz, 300.0);
  EXPECT_GT(fit.bandPoints, 100u);  // 1000 points over four decades: ~119 per factor of 3
  EXPECT_LT(fit.worstMagnitudeErrorDb, 1e-3);
  EXPECT_LT(fit.worstPhaseErrorDeg, 1e-3);
}

TEST(FrfFit, AFittedDelayOnDataWithoutDelayStaysAtZero) {
  const MassSpringDamperFit fit = fitMassSpringDamper(defaultStageData(), 100.0, 300.0);
  EXPECT_TRUE(fit.delayFitted);
  EXPECT_GE(fit.delay, 0.0);
  EXPECT_LT(fit.delay, 1e-8);
  expectParameters(fit.model, defaultStage(), 1e-3);
}

TEST(FrfFit, RecoversTheStageFromDataWithOnePercentNoise) {
  MeasuredFrf frf = defaultStageData();
  testing::addComplexNoise(frf.response, 0.01, 7);
  MassSpringDamperFitOptions noDelay;
  noDelay.fixedDelay = 0.0;
  const MassSpringDamperFit fit = fitMassSpringDamper(frf, 100.0, 300.0, noDelay);
  expectParameters(fit.model, defaultStage(), 0.02);
  // The worst error over the band is the noise (RMS 1 % ⇒ peaks of a few %): ~0.3 dB, ~2°.
  EXPECT_LT(fit.worstMagnitudeErrorDb, 0.5);
  EXPECT_LT(fit.worstPhaseErrorDeg, 3.0);
}

TEST(FrfFit, RecoversADelay) {
  const double tau = 1e-4;
  const MassSpringDamperFit clean = fitMassSpringDamper(defaultStageData(tau), 100.0, 300.0);
  EXPECT_NEAR(clean.delay, tau, 1e-3 * tau);
  expectParameters(clean.model, defaultStage(), 1e-3);

  // With noise, and for delays that turn the phase at 10 kHz by several revolutions.
  for (const double delay : {1e-4, 3.7e-4, 8e-4}) {
    MeasuredFrf noisy = defaultStageData(delay);
    testing::addComplexNoise(noisy.response, 0.01, 11);
    const MassSpringDamperFit fit = fitMassSpringDamper(noisy, 100.0, 300.0);
    EXPECT_NEAR(fit.delay, delay, 0.02 * delay);
    expectParameters(fit.model, defaultStage(), 0.02);
  }
}

TEST(FrfFit, AFixedDelayIsKept) {
  MassSpringDamperFitOptions fixed;
  fixed.fixedDelay = 1e-4;
  const MassSpringDamperFit fit = fitMassSpringDamper(defaultStageData(1e-4), 100.0, 300.0, fixed);
  EXPECT_EQ(fit.delay, 1e-4);
  expectParameters(fit.model, defaultStage(), 1e-3);
  // The model's response carries the delay.
  const double w = hzToRadPerSec(200.0);
  EXPECT_TRUE(testing::complexNear(fit.response(w), defaultStage().transferFunction().at(w) * delayFactor(w, 1e-4), 1e-3));
}

TEST(FrfFit, WeightIsFlatOnTheBandAndFallsToTheFloor) {
  const double lo = 100.0, hi = 300.0, floor = 0.01;
  EXPECT_EQ(fitWeight(150.0, lo, hi, floor), 1.0);
  EXPECT_EQ(fitWeight(lo, lo, hi, floor), 1.0);
  // Half an octave (σ) outside: floor + (1 − floor)·e^{−1/2}; one octave: e^{−2}.
  EXPECT_NEAR(fitWeight(std::sqrt(2.0) * hi, lo, hi, floor), floor + (1.0 - floor) * std::exp(-0.5), 1e-15);
  EXPECT_NEAR(fitWeight(lo / std::sqrt(2.0), lo, hi, floor), floor + (1.0 - floor) * std::exp(-0.5), 1e-15);
  EXPECT_NEAR(fitWeight(lo / 2.0, lo, hi, floor), floor + (1.0 - floor) * std::exp(-2.0), 1e-15);
  EXPECT_NEAR(fitWeight(1e6, lo, hi, floor), floor, 1e-12);
}

TEST(FrfFit, ABandWithTooFewPointsIsADesignError) {
  const MeasuredFrf frf = defaultStageData(0.0, 30);  // 3 points in 100–300 Hz
  try {
    fitMassSpringDamper(frf, 100.0, 300.0);
    FAIL() << "fitted";
  } catch (const DesignError& e) {
    EXPECT_NE(std::string(e.what()).find("the crossover band 100–300 Hz holds"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at least 5"), std::string::npos) << e.what();
  }
}

TEST(FrfFit, ANonPhysicalFitIsADesignError) {
  // −1/(ms² + cs + k) is fitted exactly by m, c, k < 0.
  const MassSpringDamper m = defaultStage();
  const TransferFunction flipped = tf({-1.0}, {m.mass, m.damping, m.stiffness});
  MassSpringDamperFitOptions noDelay;
  noDelay.fixedDelay = 0.0;
  try {
    fitMassSpringDamper(testing::sampledFrf(flipped, testing::logspaceHz(1.0, 1e4, 400), 0.0, "flipped.csv"), 100.0,
                        300.0, noDelay);
    FAIL() << "fitted";
  } catch (const DesignError& e) {
    EXPECT_NE(std::string(e.what()).find("flipped.csv over 100–300 Hz is not physical"), std::string::npos) << e.what();
  }
}

TEST(FrfFit, BadBandsAndOptionsAreInputErrors) {
  const MeasuredFrf frf = defaultStageData(0.0, 200);
  EXPECT_THROW(fitMassSpringDamper(frf, 300.0, 100.0), InputError);
  EXPECT_THROW(fitMassSpringDamper(frf, 0.0, 100.0), InputError);
  MassSpringDamperFitOptions bad;
  bad.fixedDelay = -1e-3;
  EXPECT_THROW(fitMassSpringDamper(frf, 100.0, 300.0, bad), InputError);
  bad = {};
  bad.weightFloor = 0.0;
  EXPECT_THROW(fitMassSpringDamper(frf, 100.0, 300.0, bad), InputError);
}

}  // namespace
}  // namespace resetlab
