// SPDX-License-Identifier: GPL-3.0-or-later
// The CgLp with feed-through (structure `cglp_feedthrough`) against DESIGN §3.16's oracle, which
// two independent computations agree on (θ there is rounded to 4 decimals, so the corners agree
// to about 1e-5 relative), and against the same element written as the general chain.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/plant/plant.hpp"
#include "resetlab/structures/structure_registry.hpp"
#include "test_helpers.hpp"

namespace resetlab {
namespace {

using testing::complexNear;
using testing::testName;

struct Oracle {
  double thetaDeg, cornerHz;                          // given: θ at f_c = 100 Hz, f_l
  double poleHz, resetHz, feedthrough, gain, gainDb;  // expected
};

void PrintTo(const Oracle& o, std::ostream* os) { *os << "θ = " << o.thetaDeg << "°, f_l = " << o.cornerHz << " Hz"; }

ControllerSpec specFor(const Oracle& o) {
  ControllerSpec s = structureOf("cglp_feedthrough").defaults("ft", "CgLp with feed-through");
  s.crossoverHz = 100.0;
  s.parameters.set("cglp_phase_deg", o.thetaDeg);
  s.parameters.set("cglp_corner_ratio", o.cornerHz / 100.0);
  s.parameters.set("gamma", 0.0);
  return s;
}

TunedController tuned(const ControllerSpec& spec) {
  const PlantResponse stage(defaultStage().transferFunction());
  return structureOf(spec).tune(spec, TuningContext{stage, hzToRadPerSec(1500.0), [](const std::string&) {
                                                      return static_cast<const Controller*>(nullptr);
                                                    }});
}

double value(const TunedController& t, const std::string& key) {
  for (const TunedValue& v : t.values)
    if (v.key == key) return v.value;
  ADD_FAILURE() << "no tuned value " << key;
  return 0.0;
}

class CglpFeedthrough : public ::testing::TestWithParam<Oracle> {};

TEST_P(CglpFeedthrough, MeetsTheClosedFormOracle) {
  const Oracle o = GetParam();
  const TunedController t = tuned(specFor(o));
  EXPECT_NEAR(value(t, "cglp.pole_corner_hz") / o.poleHz, 1.0, 1e-5);
  EXPECT_NEAR(value(t, "cglp.reset_corner_hz") / o.resetHz, 1.0, 2e-6);  // the oracle's 6 digits; ω_r does not depend on θ
  EXPECT_NEAR(value(t, "cglp.feedthrough") / o.feedthrough, 1.0, 2e-5);
  EXPECT_NEAR(value(t, "cglp.gain") / o.gain, 1.0, 1e-5);
  // The element's DF at ω_c: the phase asked for, at a gain near one.
  ASSERT_TRUE(t.lead.reset);
  const double wc = hzToRadPerSec(100.0);
  const Complex n1 = controllerResponse(*t.lead.reset, wc);
  EXPECT_NEAR(radToDeg(std::arg(n1)), o.thetaDeg, 1e-9);
  EXPECT_NEAR(toDb(std::abs(n1)), o.gainDb, 5e-4);
}

std::string oracleName(const ::testing::TestParamInfo<Oracle>& info) {
  return testName("theta_" + std::to_string(static_cast<int>(std::round(info.param.thetaDeg * 10))) + "_fl_" +
                  std::to_string(static_cast<int>(info.param.cornerHz)));
}

INSTANTIATE_TEST_SUITE_P(Design316, CglpFeedthrough,
                         ::testing::Values(Oracle{8.5308, 70.0, 134.3988, 43.2367, 1.086976, 0.479162, 0.1187},
                                           Oracle{16.6992, 50.0, 169.2122, 30.8834, 0.419420, 0.704513, 0.292}),
                         oracleName);

TEST(CglpFeedthrough, TheFirstOracleSDescribingFunctionAndThirdHarmonic) {
  const TunedController t = tuned(specFor({8.5308, 70.0, 0, 0, 0, 0, 0}));
  const double wc = hzToRadPerSec(100.0);
  const Complex n1 = controllerResponse(*t.lead.reset, wc);
  EXPECT_TRUE(complexNear(n1, Complex(1.002541, 0.150381), 2e-6));
  EXPECT_NEAR(std::abs(controllerResponse(*t.lead.reset, wc, 3)) / std::abs(n1), 0.08179, 5e-5);
}

TEST(CglpFeedthrough, IsTheElementOfDesign316WrittenAsTheGeneralChain) {
  // R: ẋ = −ω_r x + e, u_R = ω_r x + D_r e, x ← 0; then k_c (s/ω_l + 1)/(s/ω_f + 1), built by hand
  // from the tuned corners, against the structure's own lead block at every frequency.
  const TunedController t = tuned(specFor({8.5308, 70.0, 0, 0, 0, 0, 0}));
  const double wr = hzToRadPerSec(value(t, "cglp.reset_corner_hz"));
  const double wl = hzToRadPerSec(value(t, "cglp.lead_corner_hz"));
  const double wf = hzToRadPerSec(value(t, "cglp.pole_corner_hz"));
  Controller chain;
  chain.resetElement = resetElement(Eigen::MatrixXd::Constant(1, 1, -wr), Eigen::MatrixXd::Constant(1, 1, 1.0),
                                    Eigen::MatrixXd::Constant(1, 1, wr),
                                    Eigen::MatrixXd::Constant(1, 1, value(t, "cglp.feedthrough")), Eigen::MatrixXd::Zero(1, 1));
  chain.linearPart = tf({value(t, "cglp.gain") / wl, value(t, "cglp.gain")}, {1.0 / wf, 1.0});
  for (double hz : {10.0, 70.0, 100.0, 300.0, 2000.0})
    for (int order : {1, 3, 5})
      EXPECT_TRUE(complexNear(controllerResponse(*t.lead.reset, hzToRadPerSec(hz), order),
                              controllerResponse(chain, hzToRadPerSec(hz), order), 1e-12))
          << hz << " Hz, order " << order;
  // D_r = ω_l/(ω_f − ω_l) and k_c = (ω_f − ω_l)/ω_f: k_c (1 + D_r) = 1, the gain stays near one.
  EXPECT_NEAR(value(t, "cglp.gain") * (1.0 + value(t, "cglp.feedthrough")), 1.0, 1e-12);
}

TEST(CglpFeedthrough, TheWholeControllerMeetsTheLoopTargets) {
  // The PID's lead supplies the rest of the phase margin; Kp makes |L_DF(jω_c)| = 1.
  ControllerSpec spec = specFor({8.5308, 70.0, 0, 0, 0, 0, 0});
  spec.phaseMarginDeg = 45.0;
  const TunedController t = tuned(spec);
  const TransferFunction stage = defaultStage().transferFunction();
  const double wc = hzToRadPerSec(100.0);
  const Complex loop = controllerResponse(t.controller, wc) * stage.at(wc);
  EXPECT_NEAR(std::abs(loop), 1.0, 1e-9);
  EXPECT_NEAR(180.0 + radToDeg(std::arg(loop)), 45.0, 1e-6);
}

TEST(CglpFeedthrough, APhaseNoPoleCanGiveSaysSo) {
  ControllerSpec spec = specFor({8.5308, 70.0, 0, 0, 0, 0, 0});
  spec.parameters.set("cglp_phase_deg", 85.0);
  try {
    (void)tuned(spec);
    FAIL() << "no DesignError";
  } catch (const DesignError& e) {
    EXPECT_NE(std::string(e.what()).find("CgLp with feed-through"), std::string::npos) << e.what();
  }
}

TEST(CglpFeedthrough, ReadsFromADesignFileAndNamesABadKey) {
  const std::string text = R"({"schema": "resetlab.design/1", "controllers": [
      {"name": "ft", "kind": "cglp_feedthrough", "crossover_hz": 150, "cglp_phase_deg": 12, "cglp_corner_ratio": 0.6}]})";
  const Design d = parseDesign(text, "ft.json");
  EXPECT_EQ(d.controllers[0].parameters.number("cglp_phase_deg"), 12.0);
  EXPECT_EQ(d.controllers[0].parameters.number("gamma"), 0.0);  // the default
  EXPECT_EQ(serializeDesign(parseDesign(serializeDesign(d), "again")), serializeDesign(d));
  std::string bad = text;
  bad.replace(bad.find("12"), 2, "95");
  try {
    parseDesign(bad, "ft.json");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("controllers[0].cglp_phase_deg must be in (0, 90) degrees, got 95"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace resetlab
