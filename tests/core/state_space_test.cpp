// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/lti/state_space.hpp"

#include <gtest/gtest.h>

#include "resetlab/reset/controller.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/plant/plant.hpp"
#include "test_helpers.hpp"

namespace resetlab {
namespace {

using testing::complexNear;

TEST(StateSpace, RealisationReproducesTheTransferFunction) {
  // A PID with corners spanning three decades and Kp ~ 1e6 on the default stage: the realisation
  // must be accurate despite the coefficient range.
  PidParameters p{4e5, 94.0, 270.0, 3270.0, 6600.0};
  const TransferFunction g = makePid(p).linearPart * defaultStage().transferFunction();
  const StateSpace sys = ss(g);
  EXPECT_EQ(sys.order(), 5);
  for (double w : {1.0, 100.0, 942.0, 1e4, 1e5}) EXPECT_TRUE(complexNear(sys.at(w), g.at(w), 1e-9)) << w;
}

TEST(StateSpace, BiproperRealisationHasFeedthrough) {
  const TransferFunction g = tf({2, 3}, {1, 4});  // (2s+3)/(s+4) → D = 2
  const StateSpace sys = ss(g);
  EXPECT_DOUBLE_EQ(sys.D(0, 0), 2.0);
  EXPECT_TRUE(complexNear(sys.at(1.5), g.at(1.5), 1e-13));
  EXPECT_THROW(ss(tf({1, 0, 0}, {1, 1})), InputError);
}

TEST(StateSpace, SeriesAndFeedbackMatchTransferFunctions) {
  const TransferFunction a = tf({1}, {1, 2}), b = tf({3, 1}, {1, 5, 6});
  const StateSpace s = series(ss(a), ss(b));
  const StateSpace f = feedback(ss(a * b));
  for (double w : {0.1, 2.0, 40.0}) {
    EXPECT_TRUE(complexNear(s.at(w), (a * b).at(w), 1e-12));
    EXPECT_TRUE(complexNear(f.at(w), feedback(a * b).at(w), 1e-12));
  }
}

TEST(StateSpace, PolesOfAKnownSystem) {
  // 1/((s+1)(s+2)(s²+2s+5)): poles −1, −2, −1 ± 2j; sorted by decreasing real part.
  const StateSpace sys = ss(tf({1}, polymul(polymul({1, 1}, {1, 2}), {1, 2, 5})));
  const Eigen::VectorXcd p = poles(sys);
  ASSERT_EQ(p.size(), 4);
  EXPECT_NEAR(p(0).real(), -1.0, 1e-12);
  EXPECT_NEAR(std::abs(p(0).imag()), 2.0, 1e-12);
  EXPECT_NEAR(p(3).real(), -2.0, 1e-12);
  EXPECT_TRUE(isHurwitz(sys.A));
  EXPECT_FALSE(isHurwitz(ss(tf({1}, {1, -1})).A));
}

TEST(Discretisation, ZohOfAFirstOrderLagIsExact) {
  // a/(s+a) with ZOH: Φ = e^{−ah}, Γ = 1 − e^{−ah} (for the realisation with C = a·…; compare the
  // discrete transfer function (1 − e^{−ah})/(z − e^{−ah}) instead of matrices).
  const double a = 30.0, h = 1e-3;
  const DiscreteStateSpace d = c2dZoh(ss(tf({a}, {1, a})), h);
  const double phi = std::exp(-a * h);
  for (double w : {1.0, 100.0, 2000.0}) {
    const Complex z = std::polar(1.0, w * h);
    EXPECT_TRUE(complexNear(d.at(w), (1.0 - phi) / (z - phi), 1e-12));
  }
}

TEST(Discretisation, ZohOfADoubleIntegrator) {
  // 1/s²: x = [x1; x2] with ZOH gives y_k transfer h²(z + 1)/(2(z − 1)²).
  const double h = 5e-5;
  const DiscreteStateSpace d = c2dZoh(ss(tf({1}, {1, 0, 0})), h);
  for (double w : {10.0, 1000.0}) {
    const Complex z = std::polar(1.0, w * h);
    EXPECT_TRUE(complexNear(d.at(w), h * h * (z + 1.0) / (2.0 * (z - 1.0) * (z - 1.0)), 1e-9));
  }
}

TEST(Discretisation, TustinMapsSToTheBilinearTransform) {
  // H_d(z) = G((2/h)(z − 1)/(z + 1)) for every z on the unit circle.
  const TransferFunction g = tf({2, 3, 1}, {1, 7, 9, 4});
  const double h = 1e-2;
  const DiscreteStateSpace d = c2dTustin(ss(g), h);
  for (double w : {0.5, 20.0, 200.0}) {
    const Complex z = std::polar(1.0, w * h);
    EXPECT_TRUE(complexNear(d.at(w), g((2.0 / h) * (z - 1.0) / (z + 1.0)), 1e-11));
  }
}

}  // namespace
}  // namespace resetlab
