// SPDX-License-Identifier: GPL-3.0-or-later
// The sensor, actuator and computation delay of the sampled loop (rig.hpp, DESIGN §3.17).
// Oracles: a rig that cannot act (resolution far below the signals, a limit no force reaches)
// gives today's runs; a saturated actuator on a free mass gives x = F t²/(2m) at the samples (the
// ZOH is exact for a constant force), one sample later with one sample of computation delay; a
// quantiser reads q·round(v/q) (C's round: half away from zero).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <iostream>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "resetlab/base/errors.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/simulation/quantiser.hpp"
#include "resetlab/simulation/simulation.hpp"
#include "resetlab/study/study.hpp"
#include "test_helpers.hpp"

namespace resetlab {
namespace {

constexpr double kFs = 20000.0;
constexpr double kPi = std::numbers::pi;

double maxAbsDifference(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double m = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

TEST(Rig, ARigThatCannotActGivesTodaysRuns) {
  Design ideal = paperDesign();
  Design rig = ideal;
  rig.scenario.rig.sensorResolution = 1e-15;
  rig.scenario.rig.forceLimit = 1e9;
  Design limitOnly = ideal;
  limitOnly.scenario.rig.forceLimit = 1e9;
  StudyRequest request;
  request.timeDomain = true;
  const auto a = runStudy(ideal, request), b = runStudy(rig, request), c = runStudy(limitOnly, request);
  for (const ControllerResult& x : a->controllers) {
    const ControllerResult& y = *b->find(x.spec.name);
    const ControllerResult& z = *c->find(x.spec.name);
    ASSERT_TRUE(x.tracking && y.tracking && x.noise && y.noise) << x.spec.name;
    // A limit no force reaches changes nothing at all.
    EXPECT_EQ(z.trackingRun->e, x.trackingRun->e) << x.spec.name;
    EXPECT_EQ(z.noiseRun->e, x.noiseRun->e) << x.spec.name;
    std::cout << "[ measured ] " << x.spec.name << ": tracking RMS " << x.tracking->rms << " vs " << y.tracking->rms
              << " m, max " << x.tracking->max << " vs " << y.tracking->max << " m; noise RMS " << x.noise->rms
              << " vs " << y.noise->rms << " m, max " << x.noise->max << " vs " << y.noise->max << " m; max |Δe| "
              << maxAbsDifference(y.trackingRun->e, x.trackingRun->e) << " m\n";
    EXPECT_EQ(y.trackingRun->resetCount, x.trackingRun->resetCount) << x.spec.name;
    // The 1e-15 m quantiser moves the PID's and A's results by less than 1e-12 m. B's base
    // linear loop is unstable: there a change of 5e-16 m in e moves a reset instant, and its
    // tracking max by tens of pm, so B is held to 0.5 % only.
    const double tol = x.spec.name == "reset_b" ? 5e-3 : 0.0;
    const auto near = [tol](double got, double want) { return std::abs(got - want) <= std::max(1e-12, tol * want); };
    EXPECT_TRUE(near(y.tracking->rms, x.tracking->rms)) << x.spec.name;
    EXPECT_TRUE(near(y.tracking->max, x.tracking->max)) << x.spec.name;
    EXPECT_TRUE(near(y.noise->rms, x.noise->rms)) << x.spec.name;
    EXPECT_TRUE(near(y.noise->max, x.noise->max)) << x.spec.name;
    if (tol == 0.0) {
      EXPECT_LE(maxAbsDifference(y.trackingRun->e, x.trackingRun->e), 1e-11) << x.spec.name;
    }
  }
}

TEST(Rig, ASaturatedActuatorFollowsTheHandIntegratedStep) {
  const MassSpringDamper mass{2.0, 0.0, 0.0};
  Controller gain;
  gain.linearPart = tf({1e9}, {1.0});
  SimulationInput in;
  in.reference.assign(400, 1e-3);
  const double h = 1.0 / kFs;
  for (const int delay : {0, 1, 3}) {
    SimulationOptions options;
    options.rig.forceLimit = 1.5;
    options.rig.computationDelay = delay;
    const SimulationResult run = simulateClosedLoop(gain, mass, kFs, in, options);
    ASSERT_EQ(run.y.size(), in.reference.size());
    for (std::size_t k = 0; k < run.y.size(); ++k) {
      const double t = static_cast<double>(k) * h - delay * h;
      const double expected = t > 0.0 ? 1.5 * t * t / (2.0 * mass.mass) : 0.0;
      ASSERT_NEAR(run.y[k], expected, 1e-12 * 1.5 * 0.02 * 0.02 / 4.0 + 1e-18) << "sample " << k << " delay " << delay;
      ASSERT_NEAR(run.u[k], 1e9 * (1e-3 - run.y[k]), 1e-6);  // u is the command, before the actuator
    }
  }
  // A 4-bit DAC over ±1.5 N has the step 0.1875 N and reaches +1.5 N itself (round(8) = 8).
  SimulationOptions options;
  options.rig.forceLimit = 1.5;
  options.rig.dacBits = 4;
  EXPECT_DOUBLE_EQ(options.rig.dacStep(), 0.1875);
  const SimulationResult run = simulateClosedLoop(gain, mass, kFs, in, options);
  const double t = 399 * h;
  EXPECT_NEAR(run.y[399], 1.5 * t * t / (2.0 * mass.mass), 1e-15);
  // A command inside the range lands on the nearest DAC level: a gain of 1e3 on 1 mm is 1 N,
  // read as 5·0.1875 = 0.9375 N (5.33 levels).
  Controller small;
  small.linearPart = tf({1e3}, {1.0});
  SimulationInput one;
  one.reference.assign(2, 1e-3);
  const SimulationResult r2 = simulateClosedLoop(small, mass, kFs, one, options);
  EXPECT_DOUBLE_EQ(r2.y[1], 0.9375 * h * h / (2.0 * mass.mass));
}

// y = 0 at rest; the sensor reads Q_s(n), which a unit gain passes to u_0 = −Q_s(n_0).
TEST(Rig, AQuantisedSensorAtRestReadsTheNearestLevel) {
  Controller unit;
  unit.linearPart = tf({1.0}, {1.0});
  const double q = 0.25;
  const double n[] = {0.0, 0.1, 0.124, 0.125, 0.126, -0.125, 0.625, -0.625, 0.37, -0.9};
  const double level[] = {0.0, 0.0, 0.0, 0.25, 0.25, -0.25, 0.75, -0.75, 0.25, -1.0};
  for (std::size_t i = 0; i < std::size(n); ++i) {
    SimulationInput in;
    in.reference.assign(1, 0.0);
    in.noise.assign(1, n[i]);
    SimulationOptions options;
    options.divergenceBound = 10.0;
    options.rig.sensorResolution = q;
    const SimulationResult run = simulateClosedLoop(unit, MassSpringDamper{}, kFs, in, options);
    EXPECT_EQ(run.u[0], -level[i]) << "n = " << n[i];
    EXPECT_EQ(-run.u[0], q * std::round(n[i] / q));
  }
}

std::string scenarioWith(const std::string& keys) {
  return R"({"schema": "resetlab.design/1", "scenario": {)" + keys + "}}";
}

void expectRefused(const std::string& text, const std::string& key) {
  testing::expectInputErrorNaming([&] { (void)parseDesign(text, "test"); }, key);
}

TEST(Rig, BadRigKeysNameTheKey) {
  expectRefused(scenarioWith(R"("sensor": {"resolution_m": -1e-9})"), "scenario.sensor.resolution_m");
  expectRefused(scenarioWith(R"("sensor": {"resolution_m": 1e-6})"), "scenario.sensor.resolution_m");
  expectRefused(scenarioWith(R"("actuator": {"force_limit_n": -3})"), "scenario.actuator.force_limit_n");
  expectRefused(scenarioWith(R"("actuator": {"dac_bits": 16})"), "scenario.actuator.dac_bits");
  expectRefused(scenarioWith(R"("actuator": {"force_limit_n": 10, "dac_bits": 40})"), "scenario.actuator.dac_bits");
  expectRefused(scenarioWith(R"("computation_delay_samples": -1)"), "scenario.computation_delay_samples");
  expectRefused(scenarioWith(R"("computation_delay_samples": 1.5)"), "scenario.computation_delay_samples");
  expectRefused(scenarioWith(R"("sensor": {"resolution": 1e-9})"), "resolution");
  SimulationOptions nan;
  nan.rig.sensorResolution = std::nan("");
  EXPECT_THROW((void)simulateClosedLoop(Controller{}, MassSpringDamper{}, kFs, SimulationInput{{0.0}, {}, {}}, nan), InputError);
  const Design d = parseDesign(scenarioWith(R"("sensor": {"resolution_m": 1e-9},
      "actuator": {"force_limit_n": 50, "dac_bits": 16}, "computation_delay_samples": 1)"),
                               "test");
  EXPECT_EQ(d.scenario.rig, (Rig{1e-9, 50.0, 16, 1}));
  EXPECT_EQ(parseDesign(serializeDesign(d, "."), "again").scenario.rig, d.scenario.rig);
  // Off, the saved design has none of the keys.
  EXPECT_EQ(serializeDesign(paperDesign(), ".").find("computation_delay"), std::string::npos);
}

// The runs of every controller of two example designs (the paper's loops and the structures of
// structures_design.json, so both sample kernels), under a full rig with each computation delay.
struct RigCase {
  std::string name;
  Controller controller;
  StageDynamics plant;
};
std::vector<RigCase> rigCases() {
  std::vector<RigCase> cases;
  for (const char* file : {"rig_reset_laws_design.json", "structures_design.json"}) {
    const Design design = loadDesign(std::string(RESETLAB_EXAMPLES_DIR) + "/" + file);
    const auto study = runStudy(design, StudyRequest{});
    for (const ControllerResult& c : study->controllers)
      if (c.ok()) cases.push_back({std::string(file) + " " + c.spec.name, c.controller, design.plant.model});
  }
  return cases;
}
SimulationInput rigInput(std::size_t samples) {
  SimulationInput in;
  for (std::size_t k = 0; k < samples; ++k) {
    in.reference.push_back(400e-9 * std::sin(2 * kPi * 50 * static_cast<double>(k) / kFs));
    in.noise.push_back(40e-9 * std::sin(2 * kPi * 3011 * static_cast<double>(k) / kFs + 1.0));
  }
  return in;
}
SimulationOptions fullRig(int delay) {
  SimulationOptions options;
  options.rig = Rig{1e-9, 10.0, 16, delay};
  return options;
}

// DESIGN §3.17: the plant receives u_dac of d_c samples earlier, then the plant delay. So d_c
// samples of computation delay are a plant delay of d_c/f_s with none: the same forces reach the
// stage at the same samples. The two runs take different paths through the sampled loop (the
// next reading computed ahead of the controller, or after it).
TEST(Rig, AComputationDelayIsAPlantDelayOfWholeSamples) {
  const SimulationInput in = rigInput(4000);
  for (const RigCase& c : rigCases()) {
    for (const int d : {1, 2, 3}) {
      SimulationOptions plantDelay = fullRig(0);
      plantDelay.plantDelay = d / kFs;
      const SimulationResult a = simulateClosedLoop(c.controller, c.plant, kFs, in, fullRig(d));
      const SimulationResult b = simulateClosedLoop(c.controller, c.plant, kFs, in, plantDelay);
      ASSERT_EQ(a.y.size(), b.y.size()) << c.name << ", d_c = " << d;
      EXPECT_EQ(a.reset, b.reset) << c.name << ", d_c = " << d;
      double scale = 0.0;
      for (double y : b.y) scale = std::max(scale, std::abs(y));
      EXPECT_LE(maxAbsDifference(a.y, b.y), 1e-12 * scale) << c.name << ", d_c = " << d;
      EXPECT_LE(maxAbsDifference(a.u, b.u), 1e-9 * 10.0) << c.name << ", d_c = " << d;
    }
  }
}

// A loop advanced in blocks of any size is the loop run at once, bit for bit: the reading that is
// computed ahead, the delayed commands and the law's state carry across the blocks.
TEST(Rig, ARunInBlocksIsTheRunAtOnce) {
  const SimulationInput in = rigInput(3000);
  const std::size_t blocks[] = {1, 2, 3, 7, 64, 1000};
  for (RigCase c : rigCases()) {
    if (c.controller.resetElement) c.controller.resetLaw.band = 5e-9;
    for (const int d : {0, 1, 2, 5}) {
      const SimulationOptions options = fullRig(d);
      const SimulationResult once = simulateClosedLoop(c.controller, c.plant, kFs, in, options);
      ClosedLoopSimulator simulator(c.controller, c.plant, kFs, options);
      std::vector<double> y(in.reference.size());
      std::vector<std::uint8_t> reset(in.reference.size());
      std::size_t k = 0;
      for (std::size_t b = 0; k < y.size(); ++b) {
        const std::size_t m = std::min(blocks[b % std::size(blocks)], y.size() - k);
        const auto part = [&](const std::vector<double>& v) { return std::span<const double>(v).subspan(k, m); };
        ASSERT_EQ(simulator.advance(m, part(in.reference), {}, part(in.noise), std::span<double>(y).subspan(k, m),
                                    std::span<std::uint8_t>(reset).subspan(k, m)),
                  m)
            << c.name;
        k += m;
      }
      EXPECT_EQ(y, once.y) << c.name << ", d_c = " << d;
      EXPECT_EQ(reset, once.reset) << c.name << ", d_c = " << d;
      EXPECT_EQ(simulator.resetCount(), once.resetCount) << c.name << ", d_c = " << d;
    }
  }
}

TEST(Rig, TheQuantiserIsQTimesRoundOfVOverQBitForBit) {
  // The oracle is the definition, q·round(v/q) with C's round, compared as bits (−0 included):
  // random values over many magnitudes, the exact ties (m + ½)q and their neighbours.
  std::uint64_t state = 12345;
  const auto next = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1p-53;
  };
  for (const double q : {1e-9, 20.0 / 65536.0, 0.1, 3.0, 1e-300, 1e300, 0x1p-20}) {
    const detail::Quantiser quantise(q);
    const auto check = [&](double v) {
      const double expected = q * std::round(v / q);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(quantise(v)), std::bit_cast<std::uint64_t>(expected))
          << "q = " << q << ", v = " << v;
    };
    for (int i = 0; i < 200000; ++i) {
      const double v = (next() - 0.5) * q * std::pow(2.0, 60.0 * next() - 4.0);
      check(v);
      check(-v);
    }
    for (int m = -2000; m <= 2000; ++m) {
      const double tie = (m + 0.5) * q;
      for (double v : {tie, std::nextafter(tie, 0.0), std::nextafter(tie, 2.0 * tie), m * q})
        check(v);
    }
    for (const double v : {0.0, -0.0, 1e-310, -1e-310, 0x1p51 * q, 0x1p53 * q, 1e308, -1e308,
                           std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()})
      if (std::isnan(v)) {
        EXPECT_TRUE(std::isnan(quantise(v)));
      } else {
        check(v);
      }
  }
}

}  // namespace
}  // namespace resetlab
