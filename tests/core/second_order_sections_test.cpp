// SPDX-License-Identifier: GPL-3.0-or-later
// Second-order sections against the state-space form they come from (100 frequencies up to
// Nyquist, ≤ 1e-10 relative), and against a biquad written out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include "resetlab/export/controller_export.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/export/second_order_sections.hpp"
#include "resetlab/base/units.hpp"

namespace resetlab {
namespace {

// The worst relative difference |H_sos − H_ss|/|H_ss| at 100 log-spaced frequencies from 0.1 Hz
// to 0.999 of Nyquist.
double worstMismatch(const DiscreteLinearBlock& block, double samplingHz) {
  const SecondOrderSections sos = secondOrderSections(block);
  double worst = 0.0;
  for (int i = 0; i < 100; ++i) {
    const double hz = 0.1 * std::pow(0.999 * samplingHz / 2.0 / 0.1, i / 99.0);
    const Complex z = std::polar(1.0, hzToRadPerSec(hz) / samplingHz);
    const Complex ss = evaluate(block, z);
    worst = std::max(worst, std::abs(evaluate(sos, z) - ss) / std::abs(ss));
  }
  return worst;
}

TEST(SecondOrderSections, EveryBlockOfEveryExportedControllerMatchesItsStateSpace) {
  for (const std::string& file : {std::string(RESETLAB_EXAMPLES_DIR) + "/structures_design.json",
                                 std::string(RESETLAB_TEST_DATA_DIR) + "/export_design.json"}) {
    const DesignSource source = readDesignFile(file);
    for (const ControllerSpec& spec : source.design.controllers) {
      const ControllerExport e = controllerExport(source, spec.name);
      const DiscreteController& c = e.controller;
      for (const DiscreteLinearBlock* b : {&c.pre, &c.parallel, &c.post}) {
        if (b->order() == 0 && b->d == 0.0) continue;
        EXPECT_LE(worstMismatch(*b, c.samplingHz), 1e-10) << spec.name << ", a block of order " << b->order();
      }
      if (c.shaping) {
        EXPECT_LE(worstMismatch(*c.shaping, c.samplingHz), 1e-10) << spec.name << ", C_s";
      }
    }
  }
}

TEST(SecondOrderSections, ComplexPolesShareASection) {
  // x⁺ = A x + B v with poles 0.9 ± 0.2j and D = 0.5: one section, denominator
  // 1 − 1.8 z⁻¹ + 0.85 z⁻², gain D.
  DiscreteLinearBlock b;
  b.a.resize(2, 2);
  b.a << 0.9, 0.2, -0.2, 0.9;
  b.b = Eigen::Vector2d(1.0, 0.0);
  b.c = Eigen::Vector2d(0.3, -0.1);
  b.d = 0.5;
  const SecondOrderSections sos = secondOrderSections(b);
  ASSERT_EQ(sos.sections.size(), 1u);
  EXPECT_DOUBLE_EQ(sos.gain, 0.5);
  EXPECT_NEAR(sos.sections[0].a[1], -1.8, 1e-14);
  EXPECT_NEAR(sos.sections[0].a[2], 0.85, 1e-14);
  EXPECT_LE(worstMismatch(b, 20000.0), 1e-12);
}

TEST(SecondOrderSections, AStrictlyProperBlockGetsDelays) {
  // H(z) = 1/(z − 0.5) = z⁻¹/(1 − 0.5 z⁻¹): b = [0, 1, 0], a = [1, −0.5, 0], gain 1.
  DiscreteLinearBlock b;
  b.a = Eigen::MatrixXd::Constant(1, 1, 0.5);
  b.b = Eigen::VectorXd::Constant(1, 1.0);
  b.c = Eigen::VectorXd::Constant(1, 1.0);
  b.d = 0.0;
  const SecondOrderSections sos = secondOrderSections(b);
  ASSERT_EQ(sos.sections.size(), 1u);
  EXPECT_NEAR(sos.gain, 1.0, 1e-14);
  EXPECT_EQ(sos.sections[0].b, (std::array<double, 3>{0.0, 1.0, 0.0}));
  EXPECT_NEAR(sos.sections[0].a[1], -0.5, 1e-15);
  EXPECT_EQ(sos.sections[0].a[2], 0.0);
}

TEST(SecondOrderSections, AStaticGainHasNoSection) {
  DiscreteLinearBlock b;
  b.d = -2.5;
  const SecondOrderSections sos = secondOrderSections(b);
  EXPECT_TRUE(sos.sections.empty());
  EXPECT_EQ(sos.gain, -2.5);
  EXPECT_EQ(evaluate(sos, Complex(0.3, 0.4)), Complex(-2.5, 0.0));
}

TEST(SecondOrderSections, AnOddOrderEndsWithAFirstOrderSection) {
  DiscreteLinearBlock b;
  b.a = Eigen::Vector3d(0.99, 0.95, 0.5).asDiagonal();
  b.b = Eigen::Vector3d(1.0, 1.0, 1.0);
  b.c = Eigen::Vector3d(0.01, 0.05, 0.5);
  b.d = 1.0;
  const SecondOrderSections sos = secondOrderSections(b);
  ASSERT_EQ(sos.sections.size(), 2u);
  EXPECT_EQ(sos.sections[1].a[2], 0.0);
  EXPECT_EQ(sos.sections[1].b[2], 0.0);
  EXPECT_LE(worstMismatch(b, 20000.0), 1e-12);
}

}  // namespace
}  // namespace resetlab
