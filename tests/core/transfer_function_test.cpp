// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/lti/transfer_function.hpp"

#include <gtest/gtest.h>

#include "resetlab/base/errors.hpp"
#include "test_helpers.hpp"

namespace resetlab {
namespace {

using testing::complexNear;

TEST(TransferFunction, PolynomialArithmetic) {
  EXPECT_EQ(polymul({1, 2}, {1, 3}), (Polynomial{1, 5, 6}));  // (s+2)(s+3)
  EXPECT_EQ(polyadd({1, 0, 0}, {2, 1}), (Polynomial{1, 2, 1}));
  EXPECT_EQ(polyval({1, 5, 6}, Complex(-2.0)), Complex(0.0));
}

TEST(TransferFunction, FirstOrderLagAtItsCorner) {
  // 1/(s/ω + 1) at s = jω: 1/(1 + j) → −3.0103 dB, −45°.
  const TransferFunction g = lowPass(10.0);
  EXPECT_TRUE(complexNear(g.at(10.0), Complex(0.5, -0.5), 1e-14));
  EXPECT_TRUE(g.isStrictlyProper());
  EXPECT_EQ(g.order(), 1);
}

TEST(TransferFunction, SeriesAndFeedback) {
  // G = 1/(s+1); G·G = 1/(s+1)²; G/(1+G) = 1/(s+2).
  const TransferFunction g = tf({1}, {1, 1});
  const TransferFunction closed = feedback(g);
  for (double w : {0.0, 0.5, 3.0}) {
    EXPECT_TRUE(complexNear((g * g).at(w), 1.0 / ((Complex(0, w) + 1.0) * (Complex(0, w) + 1.0)), 1e-14));
    EXPECT_TRUE(complexNear(closed.at(w), 1.0 / (Complex(0, w) + 2.0), 1e-14));
  }
}

TEST(TransferFunction, PaperBuildingBlocks) {
  // (1 + ω_i/s) at ω_i: 1 − j; lead (s/ω_d + 1)/(s/ω_t + 1) at √(ω_d ω_t) has the maximum phase
  // asin((a² − 1)/(a² + 1)) with a² = ω_t/ω_d.
  EXPECT_TRUE(complexNear(integralAction(4.0).at(4.0), Complex(1.0, -1.0), 1e-14));
  const double wd = 2.0, wt = 18.0, a2 = wt / wd;
  EXPECT_NEAR(std::arg(lead(wd, wt).at(std::sqrt(wd * wt))), std::asin((a2 - 1) / (a2 + 1)), 1e-13);
  EXPECT_TRUE(complexNear(zero(5.0).at(5.0), Complex(1.0, 1.0), 1e-14));
  EXPECT_FALSE(zero(5.0).isProper());
}

TEST(TransferFunction, RejectsZeroDenominator) {
  EXPECT_THROW(tf({1}, {0, 0}), InputError);
  EXPECT_THROW(tf({1}, {}), InputError);
}

}  // namespace
}  // namespace resetlab
