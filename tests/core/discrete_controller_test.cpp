// SPDX-License-Identifier: GPL-3.0-or-later
// The sampled controller against the textbook discretisations: the ZOH of a GFORE
// (a = e^{−ω_r h}, b = 1 − a) and the Tustin image of the Reset PID's linear part, evaluated
// with s = (2/h)(z − 1)/(z + 1).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "resetlab/reset/controller.hpp"
#include "resetlab/simulation/discrete_controller.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/export/second_order_sections.hpp"
#include "resetlab/structures/structures.hpp"

namespace resetlab {
namespace {

constexpr double kFs = 20000.0;

ResetPidParameters paperLikeResetPid() {
  ResetPidParameters p;
  p.kp = 9.24e5;
  p.integratorCorner = 94.2;
  p.derivativeCorner = 188.5;
  p.lowPassCorner = 6597.0;
  p.alpha = 0.7;
  p.gamma = 0.2;
  return p;
}

TEST(DiscreteController, ResetElementIsTheZeroOrderHoldOfItsFlow) {
  const ResetPidParameters p = paperLikeResetPid();
  const DiscreteController c = discreteController(makeResetPid(p), kFs);
  ASSERT_TRUE(c.element);
  const double wr = p.alpha * p.derivativeCorner, h = 1.0 / kFs;
  ASSERT_EQ(c.element->order(), 1);
  const ElementDescription r = c.element->describe();
  EXPECT_EQ(r.flow.name, "zoh");
  EXPECT_NEAR(r.coefficient("A")->value(0, 0), std::exp(-wr * h), 1e-15);
  EXPECT_NEAR(r.coefficient("B")->value(0, 0), 1.0 - std::exp(-wr * h), 1e-15);
  EXPECT_EQ(r.coefficient("A_rho")->value(0, 0), p.gamma);
  EXPECT_TRUE(c.pre.isUnity());
  EXPECT_TRUE(c.parallel.isZero());
  EXPECT_FALSE(c.shaping);
}

TEST(DiscreteController, LinearPartIsTheTustinImage) {
  const ResetPidParameters p = paperLikeResetPid();
  const Controller controller = makeResetPid(p);
  const DiscreteController c = discreteController(controller, kFs);
  const double h = 1.0 / kFs;
  for (const double hz : {1.0, 150.0, 3000.0, 9000.0}) {
    const Complex z = std::polar(1.0, 2.0 * 3.14159265358979323846 * hz * h);
    const Complex s = (2.0 / h) * (z - 1.0) / (z + 1.0);
    const Complex expected = controller.linearPart(s);
    EXPECT_LE(std::abs(evaluate(c.post, z) - expected) / std::abs(expected), 1e-11) << hz << " Hz";
  }
}

TEST(DiscreteController, ALinearControllerHasNoResetElement) {
  PidParameters p;
  p.kp = 1e5;
  p.integratorCorner = 90.0;
  p.derivativeCorner = 300.0;
  p.tamingCorner = 3000.0;
  p.lowPassCorner = 6000.0;
  const DiscreteController c = discreteController(makePid(p), kFs);
  EXPECT_FALSE(c.element);
  EXPECT_EQ(c.post.order(), 3);
  EXPECT_EQ(c.stateCount(), 3);
}

TEST(DiscreteController, ShapingFilterIsDiscretisedToo) {
  const TransferFunction cs{{1.0 / 2000.0, 1.0}, {1.0 / 20000.0, 1.0}};
  const DiscreteController c = discreteController(makeResetPid(paperLikeResetPid(), cs), kFs);
  ASSERT_TRUE(c.shaping);
  EXPECT_EQ(c.shaping->order(), 1);
  EXPECT_EQ(c.stateCount(), 1 + 1 + 2);
}

TEST(DiscreteController, RejectsABadSamplingRate) {
  EXPECT_THROW(discreteController(makeResetPid(paperLikeResetPid()), 0.0), InputError);
  EXPECT_THROW(discreteController(makeResetPid(paperLikeResetPid()), std::nan("")), InputError);
}

}  // namespace
}  // namespace resetlab
