// SPDX-License-Identifier: GPL-3.0-or-later
// The portable noise generator: published test values, determinism and the moments of U[−a, a].
#include "resetlab/simulation/measurement_noise.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "resetlab/base/errors.hpp"

namespace resetlab {
namespace {

// SplitMix64 from state 0: the reference outputs of Steele, Lea & Flood's generator (also those
// of Java's SplittableRandom with seed 0).
TEST(MeasurementNoise, SplitMix64ReferenceValues) {
  std::uint64_t s = 0;
  EXPECT_EQ(splitmix64(s), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(splitmix64(s), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(splitmix64(s), 0x06C45D188009454FULL);
}

// xoshiro256** from s = {1, 2, 3, 4}, by hand:
//  1st: rotl(2·5, 7)·9 = 1280·9 = 11520; then t = 2<<17, s2 = 3^1 = 2, s3 = 4^2 = 6, s1 = 2^2 = 0,
//       s0 = 1^6 = 7, s2 = 2^262144 = 262146, s3 = rotl(6, 45).
//  2nd: rotl(0·5, 7)·9 = 0; then t = 0, s2 = 262146^7 = 262149, s1 = 0^262149 = 262149.
//  3rd: rotl(262149·5, 7)·9 = 1310745·128·9 = 1509978240.
TEST(MeasurementNoise, Xoshiro256StarStarByHand) {
  Xoshiro256StarStar g({1, 2, 3, 4});
  EXPECT_EQ(g.next(), 11520u);
  EXPECT_EQ(g.next(), 0u);
  EXPECT_EQ(g.next(), 1509978240u);
  EXPECT_THROW(Xoshiro256StarStar({0, 0, 0, 0}), InputError);
}

TEST(MeasurementNoise, SeedingUsesSplitMix64) {
  std::uint64_t s = 42;
  const std::uint64_t w0 = splitmix64(s), w1 = splitmix64(s), w2 = splitmix64(s), w3 = splitmix64(s);
  const Xoshiro256StarStar g(42);
  EXPECT_EQ(g.state()[0], w0);
  EXPECT_EQ(g.state()[1], w1);
  EXPECT_EQ(g.state()[2], w2);
  EXPECT_EQ(g.state()[3], w3);
}

TEST(MeasurementNoise, DoubleIsTheTop53BitsInUnitInterval) {
  Xoshiro256StarStar a({1, 2, 3, 4}), b({1, 2, 3, 4});
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t raw = a.next();
    const double d = b.nextDouble();
    EXPECT_EQ(d, static_cast<double>(raw >> 11) / 9007199254740992.0);  // 2⁵³
    EXPECT_GE(d, 0.0);
    EXPECT_LT(d, 1.0);
  }
}

TEST(MeasurementNoise, SameSeedSameSequenceOtherSeedOther) {
  const std::vector<double> a = uniformWhiteNoise(1000, 50e-9, 1);
  const std::vector<double> b = uniformWhiteNoise(1000, 50e-9, 1);
  const std::vector<double> c = uniformWhiteNoise(1000, 50e-9, 2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // The k-th sample is a(2u_k − 1) with u_k the generator's k-th double.
  Xoshiro256StarStar g(1);
  for (double v : a) EXPECT_DOUBLE_EQ(v, 50e-9 * (2.0 * g.nextDouble() - 1.0));
}

// For U[−a, a]: mean 0, variance a²/3. With N = 10⁶ samples the mean has standard deviation
// a/√(3N) = 5.8e-4 a, and the sample variance a²·√((1/5 − 1/9)/N) = 2.98e-4 a² (E x⁴ = a⁴/5);
// the tolerances are 5 standard deviations.
TEST(MeasurementNoise, BoundsMeanAndVariance) {
  const double a = 50e-9;
  const std::size_t n = 1'000'000;
  const std::vector<double> x = uniformWhiteNoise(n, a, 1);
  double sum = 0.0, sum2 = 0.0;
  for (double v : x) {
    ASSERT_GE(v, -a);
    ASSERT_LE(v, a);
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / static_cast<double>(n);
  const double var = sum2 / static_cast<double>(n) - mean * mean;
  EXPECT_NEAR(mean / a, 0.0, 5.0 * 5.8e-4);
  EXPECT_NEAR(var / (a * a), 1.0 / 3.0, 5.0 * 2.98e-4);
  EXPECT_GT(*std::max_element(x.begin(), x.end()), 0.999 * a);
  EXPECT_LT(*std::min_element(x.begin(), x.end()), -0.999 * a);
}

TEST(MeasurementNoise, BadAmplitudeIsRejected) {
  EXPECT_THROW(uniformWhiteNoise(10, -1e-9, 1), InputError);
  EXPECT_THROW(uniformWhiteNoise(10, std::nan(""), 1), InputError);
  EXPECT_EQ(uniformWhiteNoise(3, 0.0, 1), std::vector<double>(3, 0.0));
}

}  // namespace
}  // namespace resetlab
