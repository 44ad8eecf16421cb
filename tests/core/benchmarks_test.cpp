// SPDX-License-Identifier: GPL-3.0-or-later
// The statistics `resetlab bench` reports (the measurements themselves are not tested: they time).
#include "resetlab/bench/benchmarks.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "resetlab/base/errors.hpp"

namespace resetlab {
namespace {

TEST(Benchmarks, MedianIsTheMiddleValueOrTheMeanOfTheTwoMiddleOnes) {
  EXPECT_DOUBLE_EQ(median({7.0}), 7.0);
  EXPECT_DOUBLE_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_DOUBLE_EQ(median({9.0, 9.0, 1.0, 100.0, 5.0}), 9.0);
}

TEST(Benchmarks, PseudoSensitivityTimeIsAPositiveFiniteNumberOfMilliseconds) {
  const double ms = measurePseudoSensitivityMs(1);
  EXPECT_TRUE(std::isfinite(ms));
  EXPECT_GT(ms, 0.0);
}

TEST(Benchmarks, VectorFitTimeIsAPositiveFiniteNumberOfMilliseconds) {
  // measureVectorFitMs throws if the order-10 fit does not give back its own 10-state stage.
  const double ms = measureVectorFitMs(1);
  EXPECT_TRUE(std::isfinite(ms));
  EXPECT_GT(ms, 0.0);
}

TEST(Benchmarks, LmiCertificateTimeIsAPositiveFiniteNumberOfMilliseconds) {
  const double ms = measureLmiCertificateMs(1);
  EXPECT_TRUE(std::isfinite(ms));
  EXPECT_GT(ms, 0.0);
  EXPECT_THROW(measureLmiCertificateMs(0), InputError);
}

}  // namespace
}  // namespace resetlab
