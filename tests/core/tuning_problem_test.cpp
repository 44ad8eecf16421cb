// SPDX-License-Identifier: GPL-3.0-or-later
// A tuning problem with its defaults, and the map between the unit cube and the parameters.
#include "resetlab/tuning/tuning_problem.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"

namespace resetlab {
namespace {

TEST(TuningProblem, DefaultsForAResetPid) {
  TuningSettings s;
  s.controller = "reset_b";
  const TuningProblem p = resolveTuningProblem(paperDesign(), s, -0.3682);
  ASSERT_EQ(p.variables.size(), 3u);
  EXPECT_EQ(p.variables[0].variable, "gamma");
  EXPECT_EQ(p.variables[0].low, -0.9);
  EXPECT_EQ(p.variables[0].high, 0.9);
  EXPECT_EQ(p.variables[0].start, -0.3682);  // "auto" starts where the tuning put it
  EXPECT_FALSE(p.variables[0].logarithmic);
  EXPECT_EQ(p.variables[1].variable, "alpha");
  EXPECT_EQ(p.variables[1].start, 0.7);
  EXPECT_EQ(p.variables[2].variable, "crossover");
  EXPECT_EQ(p.variables[2].low, 100.0);
  EXPECT_EQ(p.variables[2].high, 400.0);
  EXPECT_TRUE(p.variables[2].logarithmic);
  EXPECT_EQ(p.settings.constraints, defaultConstraints());
  EXPECT_FALSE(p.needsPseudoSensitivity());
}

TEST(TuningProblem, DefaultsForAPid) {
  TuningSettings s;
  s.controller = "pid";
  const TuningProblem p = resolveTuningProblem(paperDesign(), s, std::nullopt);
  ASSERT_EQ(p.variables.size(), 2u);
  EXPECT_EQ(p.variables[0].variable, "crossover");
  EXPECT_EQ(p.variables[1].variable, "phase_margin");
  EXPECT_EQ(p.variables[1].low, 30.0);
  EXPECT_EQ(p.variables[1].high, 70.0);
}

TEST(TuningProblem, CrossoverBoundsStopAtATenthOfTheSamplingRate) {
  Design d = paperDesign();
  d.controllers[2].crossoverHz = 1500.0;
  const VariableBounds b = defaultBounds("crossover", d.controllers[2], d);
  EXPECT_EQ(b.high, 2000.0);
  EXPECT_EQ(b.low, 750.0);
}

TEST(TuningProblem, UnitCubeMapsOntoTheBounds) {
  const TuningVariableRange lin{"gamma", -0.5, 0.5, 0.0, false};
  EXPECT_EQ(lin.fromUnit(0.0), -0.5);
  EXPECT_EQ(lin.fromUnit(1.0), 0.5);
  EXPECT_DOUBLE_EQ(lin.fromUnit(0.25), -0.25);
  EXPECT_EQ(lin.fromUnit(2.0), 0.5);  // clamped
  EXPECT_DOUBLE_EQ(lin.toUnit(0.25), 0.75);
  const TuningVariableRange log{"crossover", 100.0, 400.0, 200.0, true};
  EXPECT_NEAR(log.fromUnit(0.5), 200.0, 1e-12);  // geometric middle
  EXPECT_NEAR(log.toUnit(200.0), 0.5, 1e-15);
  EXPECT_EQ(log.toUnit(50.0), 0.0);
}

TEST(TuningProblem, SpecAtWritesTheValues) {
  TuningSettings s;
  s.controller = "reset_b";
  s.vary = {"gamma", "crossover", "lowpass_ratio"};
  const TuningProblem p = resolveTuningProblem(paperDesign(), s, -0.37);
  const std::vector<double> values{0.25, 180.0, 9.0};
  const ControllerSpec spec = p.specAt(values);
  ASSERT_TRUE(spec.parameters.number("gamma"));
  EXPECT_EQ(*spec.parameters.number("gamma"), 0.25);
  EXPECT_EQ(spec.crossoverHz, 180.0);
  EXPECT_EQ(spec.parameters.number("lowpass_ratio"), 9.0);
  EXPECT_EQ(spec.parameters.number("alpha"), 0.7);  // not varied
  EXPECT_THROW(p.specAt(std::vector<double>{0.25}), InputError);
}

TEST(TuningProblem, VaryingThePhaseMarginKeepsGammaAuto) {
  Design d = paperDesign();
  d.controllers[2].parameters.set("gamma", -0.2);  // a number in the file
  TuningSettings s;
  s.controller = "reset_b";
  s.vary = {"phase_margin"};
  const TuningProblem p = resolveTuningProblem(d, s, std::nullopt);
  const ControllerSpec spec = p.specAt(std::vector<double>{50.0});
  EXPECT_EQ(spec.phaseMarginDeg, 50.0);
  EXPECT_TRUE(spec.parameters.isAuto("gamma"));
}

TEST(TuningProblem, StartOutsideTheBoundsIsClampedForTheSearch) {
  TuningSettings s;
  s.controller = "reset_b";
  s.vary = {"alpha"};
  s.bounds["alpha"] = {1.0, 2.0};
  const TuningProblem p = resolveTuningProblem(paperDesign(), s, std::nullopt);
  EXPECT_EQ(p.variables[0].start, 0.7);
  EXPECT_EQ(p.startInBounds(), std::vector<double>{1.0});
}

TEST(TuningProblem, NeedsANamedController) {
  EXPECT_THROW(resolveTuningProblem(paperDesign(), TuningSettings{}, std::nullopt), InputError);
}

}  // namespace
}  // namespace resetlab
