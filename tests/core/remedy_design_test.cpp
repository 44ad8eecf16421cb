// SPDX-License-Identifier: GPL-3.0-or-later
// The shaping-filter remedy of DESIGN §3.13 for the paper's Reset PID A (resources/examples/
// remedy_design.json), measured on the sampled loop the way the identification sweep measures it:
// a sensor sine, r = 0, resets counted per period from the reset flags (reset_count.hpp).
//
// What it shows. Below about 75 Hz, A resets more than twice per period (26 at 10 Hz, 6 at
// 40–70 Hz). The filter of reset_a_shaped, the best of a search over first-order lead–lags,
// biquads and their products (each re-tuned to 45° at 150 Hz), halves those counts and keeps two
// per period from about 60 Hz up, but it does not reach two below: A's base linear loop is
// unstable (poles near 75 ± 700j rad/s, DESIGN §3.7), so between two resets half a period apart
// its flow grows by e^{σ/2f} (×43 at 10 Hz, ×2.6 at 40 Hz), and a filter that moves the reset
// instants does not change the flow. A Reset PID with a stable base linear loop (α = 5) resets
// twice per period down to 10 Hz without any filter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <cstdint>
#include <string>
#include <vector>

#include "resetlab/design/design_io.hpp"
#include "resetlab/harmonics/reset_count.hpp"
#include "resetlab/simulation/simulation.hpp"
#include "resetlab/study/study.hpp"

namespace resetlab {
namespace {

const DesignSource& remedy() {
  static const DesignSource source = readDesignFile(std::string(RESETLAB_EXAMPLES_DIR) + "/remedy_design.json");
  return source;
}

const StudyResult& remedyStudy() {
  static const std::shared_ptr<const StudyResult> study = runStudy(remedy().design);
  return *study;
}

// The most resets in any of 10 whole periods after settling (≥ 0.2 s and ≥ 20 periods) under a
// 100 nm sensor sine at `hz`, and the fewest.
struct Counts {
  int max = 0;
  int min = 0;
};

Counts sensorSineResets(const Controller& c, const Design& d, double hz) {
  const double fs = d.samplingHz, perPeriod = fs / hz, a = d.scenario.identification.amplitude;
  const auto settle = static_cast<std::size_t>(std::ceil(std::max(0.2, 20.0 / hz) * fs));
  const auto window = static_cast<std::size_t>(std::round(10.0 * perPeriod));
  std::vector<double> noise(settle + window), y(settle + window);
  std::vector<std::uint8_t> resets(settle + window);
  for (std::size_t k = 0; k < noise.size(); ++k) noise[k] = a * std::sin(2.0 * kPi * hz * static_cast<double>(k) / fs);
  ClosedLoopSimulator sim(c, d.plant.model, fs);
  EXPECT_EQ(sim.advance(noise.size(), {}, {}, noise, y, resets), noise.size()) << "diverged at " << hz << " Hz";
  const PeriodResetCounts counts = resetsPerPeriod(std::span(resets).subspan(settle), perPeriod);
  return {counts.max, *std::min_element(counts.perPeriod.begin(), counts.perPeriod.end())};
}

const Controller& controller(const char* name) {
  const ControllerResult* c = remedyStudy().find(name);
  if (!c || !c->ok()) throw std::runtime_error(std::string("remedy design: ") + name + " cannot be computed");
  return c->controller;
}

TEST(RemedyDesign, HoldsThePapersThreeAndTheShapedA) {
  const Design& d = remedy().design;
  ASSERT_EQ(d.controllers.size(), 4u);
  const Design paper = paperDesign();
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(d.controllers[i], paper.controllers[i]) << i;
  ControllerSpec shaped = d.controllers[3];
  EXPECT_EQ(shaped.name, "reset_a_shaped");
  ASSERT_TRUE(shaped.shapingFilter);
  shaped.name = paper.controllers[1].name;
  shaped.label = paper.controllers[1].label;
  shaped.shapingFilter.reset();
  EXPECT_EQ(shaped, paper.controllers[1]);  // A, but for the filter
  EXPECT_EQ(serializeDesign(d), remedy().text);
}

TEST(RemedyDesign, TheFilterCutsTheExtraResetsButDoesNotReachTwoBelowSixtyHertz) {
  const Design& d = remedy().design;
  const Controller& a = controller("reset_a");
  const Controller& shaped = controller("reset_a_shaped");
  // Measured on this stage (the DF and every HOSIDF assume two):
  //   Hz        10   20   30   45   60   70
  //   A         26   14   10    6    6    6
  //   shaped    13    7    4    3    2    2
  // What the test holds: more than two for A throughout the band; with the filter at most half
  // of A's count (plus one) and never fewer than two; two from 60 Hz up; still more than two at
  // 10–20 Hz, where the unstable flow below needs them.
  for (double hz : {10.0, 20.0, 30.0, 45.0, 60.0, 70.0}) {
    const Counts before = sensorSineResets(a, d, hz), after = sensorSineResets(shaped, d, hz);
    EXPECT_GT(before.max, 2) << hz << " Hz";
    EXPECT_LE(after.max, before.max / 2 + 1) << hz << " Hz";
    EXPECT_GE(after.min, 2) << hz << " Hz";
    if (hz >= 60.0) {
      EXPECT_EQ(after.max, 2) << hz << " Hz";
    }
    if (hz <= 20.0) {
      EXPECT_GT(after.max, 2) << hz << " Hz";
    }
  }
  // Above the band both reset twice per period, as the DF assumes.
  for (double hz : {100.0, 300.0, 1000.0}) {
    EXPECT_EQ(sensorSineResets(a, d, hz).max, 2) << hz << " Hz";
    const Counts after = sensorSineResets(shaped, d, hz);
    EXPECT_EQ(after.max, 2) << hz << " Hz";
    EXPECT_EQ(after.min, 2) << hz << " Hz";
  }
}

TEST(RemedyDesign, WhyNotTwoTheBaseLinearFlowBetweenResetsIsUnstable) {
  // Both A and the shaped A keep A's unstable base linear loop: the filter moves the resets, not
  // the flow between them.
  for (const char* name : {"reset_a", "reset_a_shaped"}) {
    const ControllerResult& c = *remedyStudy().find(name);
    EXPECT_FALSE(c.stability.baseLinearStable) << name;
    ASSERT_FALSE(c.stability.rightmostPoles.empty());
    EXPECT_GT(c.stability.rightmostPoles[0].real(), 40.0) << name;  // σ in 1/s: e^{σ/2f} ≥ 2.7 at 10 Hz
  }
  // A with α = 5 has a stable base linear loop and resets twice per period at 10–40 Hz, unshaped.
  Design stable = remedy().design;
  stable.controllers.resize(2);
  stable.controllers[1].parameters.set("alpha", 5.0);
  const std::shared_ptr<const StudyResult> study = runStudy(stable);
  const ControllerResult& c = *study->find("reset_a");
  ASSERT_TRUE(c.ok()) << *c.error;
  EXPECT_TRUE(c.stability.baseLinearStable);
  for (double hz : {10.0, 20.0, 30.0, 40.0}) EXPECT_EQ(sensorSineResets(c.controller, stable, hz).max, 2) << hz << " Hz";
}

}  // namespace
}  // namespace resetlab
