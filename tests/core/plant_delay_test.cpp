// SPDX-License-Identifier: GPL-3.0-or-later
// A plant delay τ in the frequency analysis (DESIGN §3.12): P(jω)e^{−jωτ}. The phase drops by
// exactly ωτ, and the tuning rules give back the phase margin with a lead retuned by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "resetlab/reset/controller.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/plant/plant_response.hpp"
#include "resetlab/study/study.hpp"
#include "resetlab/structures/tuning.hpp"

namespace resetlab {
namespace {

constexpr double kDelay = 1e-4;  // s, the shipped example's
const MassSpringDamper kStage{1.759, 24.52, 2.137e5};

double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

TEST(PlantDelay, ThePhaseDropsByOmegaTauAndTheGainIsUnchanged) {
  const PlantResponse plain(kStage.transferFunction());
  const PlantResponse delayed(kStage.transferFunction(), kDelay);
  for (double hz : {1.0, 55.0, 150.0, 1000.0, 9000.0}) {
    const double w = 2.0 * std::numbers::pi * hz;
    EXPECT_NEAR(std::abs(delayed.at(w)), std::abs(plain.at(w)), 1e-15 * std::abs(plain.at(w))) << hz;
    EXPECT_NEAR(delayed.continuousPhase(w) - plain.continuousPhase(w), -w * kDelay, 1e-12) << hz;
  }
}

TEST(PlantDelay, PidRetunedByHandForTheDelay) {
  // DESIGN §3.5 by hand with ∠P(jω_c) lowered by ω_cτ = 5.4° at 150 Hz:
  //   φ = −180° + PM − (∠P − ω_cτ − atan(ω_i/ω_c) − atan(ω_c/ω_l)),
  //   a = √((1 + sin φ)/(1 − sin φ)), ω_d = ω_c/a, ω_t = aω_c.
  const double wc = 2.0 * std::numbers::pi * 150.0;
  const double plantDeg = degrees(std::atan2(-kStage.damping * wc, kStage.stiffness - kStage.mass * wc * wc));
  const double phi = -180.0 + 45.0 - (plantDeg - degrees(wc * kDelay) - degrees(std::atan(0.1)) - degrees(std::atan(1.0 / 7.0)));
  const double s = std::sin(phi * std::numbers::pi / 180.0);
  const double a = std::sqrt((1.0 + s) / (1.0 - s));
  const PidTuning t = tunePid(PlantResponse(kStage.transferFunction(), kDelay), wc, 45.0);
  EXPECT_NEAR(t.leadPhaseDeg, phi, 1e-9);
  EXPECT_NEAR(t.parameters.derivativeCorner, wc / a, 1e-9 * wc);
  EXPECT_NEAR(t.parameters.tamingCorner, a * wc, 1e-9 * wc);
  // The delayed loop crosses at ω_c with the phase margin asked for.
  const Complex l = controllerResponse(makePid(t.parameters), wc) * kStage.transferFunction().at(wc) *
                    std::exp(Complex(0.0, -wc * kDelay));
  EXPECT_NEAR(std::abs(l), 1.0, 1e-9);
  EXPECT_NEAR(180.0 + degrees(std::arg(l)), 45.0, 1e-7);
}

TEST(PlantDelay, EveryControllerOfThePaperKeepsItsPhaseMarginOnTheDelayedStage) {
  Design d = paperDesign();
  d.plant.delay = kDelay;
  const std::shared_ptr<const StudyResult> study = runStudy(d, StudyRequest{});
  for (const ControllerResult& c : study->controllers) {
    ASSERT_TRUE(c.ok()) << c.spec.name << ": " << c.error.value_or("");
    const double wc = c.crossover;
    const Complex l = controllerResponse(c.controller, wc) * kStage.transferFunction().at(wc) *
                      std::exp(Complex(0.0, -wc * kDelay));
    EXPECT_NEAR(std::abs(l), 1.0, 1e-6) << c.spec.name;
    EXPECT_NEAR(180.0 + degrees(std::arg(l)), c.spec.phaseMarginDeg, 1e-4) << c.spec.name;
    ASSERT_TRUE(c.metrics.phaseMarginDeg.has_value());
    EXPECT_NEAR(*c.metrics.phaseMarginDeg, c.spec.phaseMarginDeg, 0.05) << c.spec.name;
  }
}

}  // namespace
}  // namespace resetlab
