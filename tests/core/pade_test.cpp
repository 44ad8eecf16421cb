// SPDX-License-Identifier: GPL-3.0-or-later
// The Padé approximant of a delay against its closed forms: the coefficients of orders 1 and 2,
// the all-pass property, and the leading error term of the [m/m] approximant of e^{−x},
// e^{−x} − P(x) ≈ (−1)^{m+1} (m!)² / ((2m)! (2m + 1)!) x^{2m+1}.
#include "resetlab/lti/pade.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "resetlab/base/errors.hpp"

namespace resetlab {
namespace {

TEST(Pade, FirstAndSecondOrderCoefficients) {
  const double tau = 2e-4;
  const TransferFunction p1 = padeDelay(tau, 1);  // (1 − sτ/2)/(1 + sτ/2)
  ASSERT_EQ(p1.num.size(), 2u);
  EXPECT_DOUBLE_EQ(p1.num[0] / p1.den[1], -tau / 2.0);
  EXPECT_DOUBLE_EQ(p1.den[0] / p1.den[1], tau / 2.0);
  EXPECT_DOUBLE_EQ(p1.num[1] / p1.den[1], 1.0);
  const TransferFunction p2 = padeDelay(tau, 2);  // (1 − sτ/2 + s²τ²/12)/(1 + sτ/2 + s²τ²/12)
  ASSERT_EQ(p2.den.size(), 3u);
  EXPECT_DOUBLE_EQ(p2.den[0] / p2.den[2], tau * tau / 12.0);
  EXPECT_DOUBLE_EQ(p2.num[0] / p2.den[2], tau * tau / 12.0);
  EXPECT_DOUBLE_EQ(p2.num[1] / p2.den[2], -tau / 2.0);
}

TEST(Pade, IsAllPassAndFollowsTheDelayToItsLeadingErrorTerm) {
  const double tau = 1e-4;
  for (int m = 1; m <= 6; ++m) {
    const TransferFunction p = padeDelay(tau, m);
    for (double x : {0.01, 0.3, 1.0, 5.0, 40.0}) EXPECT_NEAR(std::abs(p.at(x / tau)), 1.0, 1e-12) << m << " " << x;
  }
  // On the real axis, where the error term is real, at x small enough for the leading term to
  // dominate (the next one is O(x) smaller) and large enough for it to stand above rounding.
  for (int m = 1; m <= 3; ++m) {
    const TransferFunction p = padeDelay(tau, m);
    const double x = 0.05;
    double lead = std::pow(x, 2 * m + 1);
    for (int k = 1; k <= m; ++k) lead *= static_cast<double>(k) * k;
    for (int k = 1; k <= 2 * m; ++k) lead /= k;
    for (int k = 1; k <= 2 * m + 1; ++k) lead /= k;
    const double error = std::exp(-x) - p(Complex(x / tau, 0.0)).real();
    EXPECT_NEAR(error / ((m % 2 ? 1.0 : -1.0) * lead), 1.0, 0.1) << m;
  }
}

TEST(Pade, NoDelayIsOneAndBadArgumentsAreNamed) {
  EXPECT_EQ(padeDelay(0.0, 3).at(123.0), Complex(1.0));
  EXPECT_THROW(padeDelay(-1e-3, 2), InputError);
  EXPECT_THROW(padeDelay(std::nan(""), 2), InputError);
  EXPECT_THROW(padeDelay(1e-3, 0), InputError);
  EXPECT_THROW(padeDelay(1e-3, 11), InputError);
}

}  // namespace
}  // namespace resetlab
