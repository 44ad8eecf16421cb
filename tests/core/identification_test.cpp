// SPDX-License-Identifier: GPL-3.0-or-later
// Closed-loop identification (DESIGN §3.10). On a linear loop the identified S and T must equal
// the exact frequency response of the discrete closed loop, computed here in closed form:
//  - plant, ZOH: P_d(z) = (1 − z⁻¹) Z{P(s)/s}. With P(s) = 1/(m(s − p₁)(s − p₂)),
//    P(s)/s = r₀/s + r₁/(s − p₁) + r₂/(s − p₂), r₀ = 1/k, r_i = 1/(m p_i (p_i − p_j)), and
//    Z{e^{pt}} = z/(z − e^{ph}), so P_d(z) = r₀ + (z − 1)(r₁/(z − e^{p₁h}) + r₂/(z − e^{p₂h}));
//  - controller, Tustin: C_d(z) = C(s) at s = (2/h)(z − 1)/(z + 1);
//  - L = C_d P_d at z = e^{jωh}; S = 1/(1 + L), T = L/(1 + L).
#include "resetlab/simulation/identification.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <atomic>
#include <cmath>
#include <mutex>
#include <set>

#include "resetlab/reset/controller.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/structures/tuning.hpp"

namespace resetlab {
namespace {

Complex zohPlant(const MassSpringDamper& p, double h, Complex z) {
  const double sigma = -p.damping / (2.0 * p.mass);
  const Complex root = std::sqrt(Complex(sigma * sigma - p.stiffness / p.mass));
  const Complex p1 = sigma + root, p2 = sigma - root;
  const Complex r1 = 1.0 / (p.mass * p1 * (p1 - p2)), r2 = 1.0 / (p.mass * p2 * (p2 - p1));
  return 1.0 / p.stiffness + (z - 1.0) * (r1 / (z - std::exp(p1 * h)) + r2 / (z - std::exp(p2 * h)));
}

Complex tustinController(const TransferFunction& c, double h, Complex z) { return c(2.0 / h * (z - 1.0) / (z + 1.0)); }

double dbDifference(Complex a, Complex b) { return 20.0 * std::log10(std::abs(a) / std::abs(b)); }
double degDifference(Complex a, Complex b) { return radToDeg(std::arg(a / b)); }

Controller paperPid() {
  return makePid(tunePid(defaultStage().transferFunction(), 2.0 * kPi * 150.0, 45.0).parameters);
}

TEST(Identification, LinearLoopEqualsTheExactDiscreteClosedLoop) {
  const double fs = 20000.0, h = 1.0 / fs;
  const Controller pid = paperPid();
  const MassSpringDamper stage = defaultStage();
  const IdentificationSpec spec;  // the paper's grid: 40 points, 10 Hz – 2 kHz
  const IdentificationResult r = identifyClosedLoop(pid, stage, fs, spec);
  ASSERT_EQ(r.omega.size(), 40u);
  EXPECT_FALSE(r.cancelled);
  for (std::size_t i = 0; i < r.omega.size(); ++i) {
    ASSERT_EQ(r.computed[i], 1);
    ASSERT_EQ(r.diverged[i], 0);
    const Complex z = std::polar(1.0, r.omega[i] * h);
    const Complex l = tustinController(pid.linearPart, h, z) * zohPlant(stage, h, z);
    const Complex s = 1.0 / (1.0 + l), t = l / (1.0 + l);
    const double hz = radPerSecToHz(r.omega[i]);
    EXPECT_NEAR(dbDifference(r.sensitivity[i], s), 0.0, 0.1) << hz << " Hz";
    EXPECT_NEAR(degDifference(r.sensitivity[i], s), 0.0, 0.5) << hz << " Hz";
    EXPECT_NEAR(dbDifference(r.complementary[i], t), 0.0, 0.1) << hz << " Hz";
    EXPECT_NEAR(degDifference(r.complementary[i], t), 0.0, 0.5) << hz << " Hz";
    // The DF estimates are the continuous loop's, for a linear controller C(jω)P(jω).
    const Complex lc = pid.linearPart.at(r.omega[i]) * stage.transferFunction().at(r.omega[i]);
    EXPECT_NEAR(std::abs(r.sensitivityDf[i] - 1.0 / (1.0 + lc)), 0.0, 1e-12 * std::abs(1.0 / (1.0 + lc)));
    EXPECT_NEAR(std::abs(r.complementaryDf[i] - lc / (1.0 + lc)), 0.0, 1e-12 * std::abs(lc / (1.0 + lc)));
  }
}

// At f dividing f_s the window holds exactly measure_periods periods and the fit is exact.
TEST(Identification, WholePeriodPointIsExactToRounding) {
  const double fs = 20000.0, h = 1.0 / fs;
  const Controller pid = paperPid();
  const std::vector<double> omega = {2.0 * kPi * 100.0, 2.0 * kPi * 250.0};
  const IdentificationResult r = identifyClosedLoop(pid, defaultStage(), fs, omega, IdentificationSpec{});
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const Complex z = std::polar(1.0, omega[i] * h);
    const Complex l = tustinController(pid.linearPart, h, z) * zohPlant(defaultStage(), h, z);
    EXPECT_LT(std::abs(r.complementary[i] - l / (1.0 + l)), 1e-6 * std::abs(l / (1.0 + l)));
    EXPECT_LT(std::abs(r.sensitivity[i] + r.complementary[i] - 1.0), 1e-12);  // S + T = 1
  }
}

IdentificationSpec smallGrid() {
  IdentificationSpec s;
  s.points = 6;
  s.startHz = 50.0;
  s.stopHz = 1000.0;
  return s;
}

// The points run in parallel: each must equal the same frequency identified alone.
TEST(Identification, ParallelSweepEqualsPointByPoint) {
  const Controller c = makeResetPid({9.24e5, 2.0 * kPi * 15.0, 2.0 * kPi * 30.0, 2.0 * kPi * 1050.0, 0.7, 0.3});
  const IdentificationSpec spec = smallGrid();
  const IdentificationResult all = identifyClosedLoop(c, defaultStage(), 20000.0, spec);
  const std::vector<double> grid = identificationGrid(spec);
  ASSERT_EQ(all.omega.size(), grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const std::vector<double> one = {grid[i]};
    const IdentificationResult alone = identifyClosedLoop(c, defaultStage(), 20000.0, one, spec);
    EXPECT_EQ(all.sensitivity[i], alone.sensitivity[0]) << i;
    EXPECT_EQ(all.complementary[i], alone.complementary[0]) << i;
    EXPECT_EQ(all.diverged[i], alone.diverged[0]) << i;
  }
}

TEST(Identification, ProgressReportsEveryPointOnce) {
  std::mutex m;
  std::set<std::size_t> indices, finished;
  IdentificationOptions o;
  o.progress = [&](const IdentificationPoint& p) {
    const std::lock_guard<std::mutex> lock(m);
    indices.insert(p.index);
    finished.insert(p.finished);
    EXPECT_EQ(p.total, 6u);
  };
  const IdentificationResult r = identifyClosedLoop(paperPid(), defaultStage(), 20000.0, smallGrid(), o);
  EXPECT_EQ(indices, (std::set<std::size_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(finished, (std::set<std::size_t>{1, 2, 3, 4, 5, 6}));
  for (std::uint8_t c : r.computed) EXPECT_EQ(c, 1);
}

TEST(Identification, CancelStopsTheSweep) {
  std::atomic<bool> cancel{true};
  IdentificationOptions o;
  o.cancel = &cancel;
  const IdentificationResult r = identifyClosedLoop(paperPid(), defaultStage(), 20000.0, smallGrid(), o);
  EXPECT_TRUE(r.cancelled);
  for (std::uint8_t c : r.computed) EXPECT_EQ(c, 0);
  for (Complex s : r.sensitivity) EXPECT_TRUE(std::isnan(s.real()));
  // Cancelling from the progress callback of the first finished point stops the points in flight
  // and those not started: at most one point per thread finishes.
  std::atomic<bool> later{false};
  IdentificationOptions o2;
  o2.cancel = &later;
  o2.progress = [&](const IdentificationPoint&) { later = true; };
  const IdentificationResult r2 = identifyClosedLoop(paperPid(), defaultStage(), 20000.0, smallGrid(), o2);
  EXPECT_TRUE(r2.cancelled);
  const auto done = std::count(r2.computed.begin(), r2.computed.end(), std::uint8_t{1});
  EXPECT_GE(done, 1);
  EXPECT_LE(done, static_cast<long>(parallelThreads()));
}

TEST(Identification, UnstableLoopIsFlaggedNotNumbered) {
  PidParameters p = tunePid(defaultStage().transferFunction(), 2.0 * kPi * 150.0, 45.0).parameters;
  p.kp *= 100.0;
  const std::vector<double> omega = {2.0 * kPi * 100.0};
  const IdentificationResult r = identifyClosedLoop(makePid(p), defaultStage(), 20000.0, omega, IdentificationSpec{});
  EXPECT_EQ(r.diverged[0], 1);
  EXPECT_EQ(r.computed[0], 1);
  EXPECT_TRUE(std::isnan(r.sensitivity[0].real()));
}

TEST(Identification, GridAndBadInput) {
  const std::vector<double> g = identificationGrid(smallGrid());
  ASSERT_EQ(g.size(), 6u);
  EXPECT_NEAR(g.front(), 2.0 * kPi * 50.0, 1e-9);
  EXPECT_NEAR(g.back(), 2.0 * kPi * 1000.0, 1e-9);
  EXPECT_NEAR(g[1] / g[0], std::pow(20.0, 1.0 / 5.0), 1e-12);
  IdentificationSpec one;
  one.points = 1;
  EXPECT_EQ(identificationGrid(one).size(), 1u);
  const Controller pid = paperPid();
  const std::vector<double> nyquist = {2.0 * kPi * 10000.0};
  EXPECT_THROW(identifyClosedLoop(pid, defaultStage(), 20000.0, nyquist, IdentificationSpec{}), InputError);
  IdentificationSpec bad;
  bad.amplitude = 0.0;
  EXPECT_THROW(identifyClosedLoop(pid, defaultStage(), 20000.0, bad), InputError);
  bad = IdentificationSpec{};
  bad.measurePeriods = 0;
  EXPECT_THROW(identifyClosedLoop(pid, defaultStage(), 20000.0, bad), InputError);
  bad = IdentificationSpec{};
  bad.stopHz = 5.0;
  EXPECT_THROW(identifyClosedLoop(pid, defaultStage(), 20000.0, bad), InputError);
}

}  // namespace
}  // namespace resetlab

namespace resetlab {
namespace {

// The paper's Reset PID A (Kp 9.24e5, γ = −0.3605 solved for 45° at 150 Hz; DESIGN §3.5).
Controller paperResetA() {
  return makeResetPid(tuneResetPid(defaultStage().transferFunction(), hzToRadPerSec(150.0), 45.0, std::nullopt, 0.7)
                          .parameters);
}

// The sweep counts the resets per period of each run and measures the peak |y + n|/a. A linear
// loop never resets (count 0) and, in steady state, its peak error is the identified |S|: the
// error is a pure sine there.
TEST(Identification, ALinearLoopResetsNeverAndPeaksAtItsGain) {
  const std::vector<double> omega = {hzToRadPerSec(100.0), hzToRadPerSec(400.0)};
  const IdentificationResult r = identifyClosedLoop(paperPid(), defaultStage(), 20000.0, omega, smallGrid());
  for (std::size_t i = 0; i < omega.size(); ++i) {
    EXPECT_EQ(r.resetsPerPeriod[i], 0) << i;
    // The samples of one period miss the true peak of the sine by at most 1 − cos(π f/f_s).
    const double s = std::abs(r.sensitivity[i]);
    EXPECT_LE(r.peak[i], s * (1.0 + 1e-4)) << i;
    EXPECT_GE(r.peak[i], s * std::cos(kPi * radPerSecToHz(omega[i]) / 20000.0) * (1.0 - 1e-6)) << i;
  }
  EXPECT_TRUE(dfUnreliableBands(r).empty());
}

// Above twice the crossover the sampled loop of Reset PID A resets exactly twice per period (as
// the DF assumes); at 20 Hz, far below it, many more times (DESIGN §3.11: expect such bands below
// the crossover on the paper's designs).
TEST(Identification, CountsTheResetsPerPeriodOfTheSampledLoop) {
  const std::vector<double> omega = {hzToRadPerSec(20.0), hzToRadPerSec(400.0), hzToRadPerSec(1000.0)};
  const IdentificationResult r = identifyClosedLoop(paperResetA(), defaultStage(), 20000.0, omega, smallGrid());
  EXPECT_GT(r.resetsPerPeriod[0], 2);
  EXPECT_EQ(r.resetsPerPeriod[1], 2);
  EXPECT_EQ(r.resetsPerPeriod[2], 2);
  for (double p : r.peak) EXPECT_TRUE(std::isfinite(p) && p > 0.0);
  const std::vector<DfUnreliableBand> bands = dfUnreliableBands(r);
  ASSERT_EQ(bands.size(), 1u);
  EXPECT_DOUBLE_EQ(bands[0].lowHz, 20.0);
  EXPECT_DOUBLE_EQ(bands[0].highHz, 20.0);
  EXPECT_EQ(bands[0].maxResetsPerPeriod, r.resetsPerPeriod[0]);
}

}  // namespace
}  // namespace resetlab
