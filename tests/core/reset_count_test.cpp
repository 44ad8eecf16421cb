// SPDX-License-Identifier: GPL-3.0-or-later
// Counting resets and peaks per period of a sampled run, and the bands where the DF does not
// hold, against hand-made sequences.
#include "resetlab/harmonics/reset_count.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/units.hpp"

namespace resetlab {
namespace {

std::vector<std::uint8_t> flagsAt(std::size_t size, const std::vector<std::size_t>& resets) {
  std::vector<std::uint8_t> flags(size, 0);
  for (std::size_t k : resets) flags[k] = 1;
  return flags;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

// 7.5 samples per period. Phases (k mod 7.5) of the resets: 1, 4, 1.5, 4.5, 1, 2, 4, 1.5, 4.5, 3;
// the widest reset-free stretch runs from 4.5 to 1 + 7.5, so the periods start at 6.5 + 7.5p:
// samples [7, 14), [14, 22), [22, 29); the samples from 29 on are not a whole period.
TEST(ResetCount, CountsEachWholePeriodFromTheResetFreePhase) {
  const auto flags = flagsAt(36, {1, 4, 9, 12, 16, 17, 19, 24, 27, 33});
  const PeriodResetCounts c = resetsPerPeriod(flags, 7.5);
  EXPECT_DOUBLE_EQ(c.boundaryOffset, 6.5);
  EXPECT_EQ(c.perPeriod, (std::vector<int>{2, 3, 2}));
  EXPECT_EQ(c.max, 3);
  EXPECT_DOUBLE_EQ(c.mean, 7.0 / 3.0);
}

TEST(ResetCount, IntegerPeriodWithoutResetsStartsAtTheWindow) {
  const PeriodResetCounts c = resetsPerPeriod(std::vector<std::uint8_t>(45, 0), 10.0);
  EXPECT_EQ(c.boundaryOffset, 0.0);
  EXPECT_EQ(c.perPeriod, (std::vector<int>(4, 0)));
  EXPECT_EQ(c.max, 0);
  EXPECT_EQ(c.mean, 0.0);
}

// The reset rule of the sampled loop (a sign change between k − 1 and k) on a sine with
// f_s/f = 20000/300 samples per period, plus two extra resets in the fourth period.
TEST(ResetCount, SampledSineResetsTwiceInEveryPeriod) {
  const double perPeriod = 20000.0 / 300.0;
  const std::size_t size = static_cast<std::size_t>(12.3 * perPeriod);
  std::vector<std::uint8_t> flags(size, 0);
  for (std::size_t k = 1; k < size; ++k) {
    const double now = std::sin(2.0 * kPi * static_cast<double>(k) / perPeriod + 0.4);
    const double before = std::sin(2.0 * kPi * static_cast<double>(k - 1) / perPeriod + 0.4);
    flags[k] = (now > 0.0) != (before > 0.0);
  }
  const PeriodResetCounts twice = resetsPerPeriod(flags, perPeriod);
  const auto whole =
      static_cast<std::size_t>(std::floor((static_cast<double>(size) - twice.boundaryOffset) / perPeriod));
  ASSERT_GE(whole, 11u);  // 12.3 periods, less the offset of under one period
  EXPECT_EQ(twice.perPeriod, std::vector<int>(whole, 2));
  EXPECT_EQ(twice.max, 2);
  EXPECT_DOUBLE_EQ(twice.mean, 2.0);

  // Two more resets inside the fourth counted period, away from its boundaries.
  const std::size_t middle = static_cast<std::size_t>(std::ceil(twice.boundaryOffset + 3.5 * perPeriod));
  flags[middle - 5] = 1;
  flags[middle + 5] = 1;
  const PeriodResetCounts extra = resetsPerPeriod(flags, perPeriod);
  ASSERT_EQ(extra.boundaryOffset, twice.boundaryOffset);
  ASSERT_EQ(extra.perPeriod.size(), whole);
  EXPECT_EQ(extra.perPeriod[3], 4);
  EXPECT_EQ(extra.max, 4);
  EXPECT_DOUBLE_EQ(extra.mean, (2.0 * static_cast<double>(whole) + 2.0) / static_cast<double>(whole));
}

// Crossings half a sample before every half period: the sample after each one is ⌈j·P/2 − 0.5⌉,
// which falls on either side of the boundaries ⌈p·P⌉ of periods started at the window. Counted
// from there, the periods read 2, 3, 1, …; counted from the reset-free phase, 2 every period.
TEST(ResetCount, ResetsThatJitterAcrossAPeriodStartAreNotMiscounted) {
  const double perPeriod = 20000.0 / 300.0;
  const std::size_t size = static_cast<std::size_t>(std::ceil(10.0 * perPeriod));
  std::vector<std::size_t> resets;
  for (int j = 0; j / 2.0 * perPeriod - 0.5 < static_cast<double>(size) - 1.0; ++j)
    resets.push_back(static_cast<std::size_t>(std::ceil(j / 2.0 * perPeriod - 0.5)));
  const auto flags = flagsAt(size, resets);

  std::vector<int> fromTheWindowStart(2, 0);
  for (std::size_t k : resets)
    for (std::size_t p = 0; p < 2; ++p)
      if (k >= std::ceil(p * perPeriod) && k < std::ceil((p + 1) * perPeriod)) ++fromTheWindowStart[p];
  ASSERT_EQ(fromTheWindowStart, (std::vector<int>{2, 3}));  // the naive count this test guards against

  const PeriodResetCounts c = resetsPerPeriod(flags, perPeriod);
  EXPECT_EQ(c.perPeriod, std::vector<int>(9, 2));
  EXPECT_EQ(c.max, 2);
}

// 7.5 samples per period: periods [0, 8), [8, 15), [15, 23); sample 23 on is a partial period.
TEST(ResetCount, PeakPerPeriodTakesTheLargestMagnitude) {
  std::vector<double> x(25, 0.0);
  x[3] = -2.0;
  x[7] = 1.5;
  x[8] = 0.5;
  x[14] = -0.7;
  x[15] = 3.0;
  x[22] = -1.0;
  x[23] = 9.0;
  const PeriodPeaks p = peakPerPeriod(x, 7.5);
  EXPECT_EQ(p.perPeriod, (std::vector<double>{2.0, 0.7, 3.0}));
  EXPECT_EQ(p.max, 3.0);
}

TEST(ResetCount, BandsAtTheEdgeOfTheSweepAndApart) {
  const std::vector<double> hz = {10, 20, 30, 40, 50, 60, 70, 80};
  const std::vector<int> counts = {4, 6, 2, 2, 3, 5, 2, 2};
  const std::vector<DfUnreliableBand> bands = dfUnreliableBands(hz, counts);
  ASSERT_EQ(bands.size(), 2u);
  EXPECT_EQ(bands[0].lowHz, 10.0);
  EXPECT_EQ(bands[0].highHz, 20.0);
  EXPECT_EQ(bands[0].maxResetsPerPeriod, 6);
  EXPECT_EQ(bands[1].lowHz, 50.0);
  EXPECT_EQ(bands[1].highHz, 60.0);
  EXPECT_EQ(bands[1].maxResetsPerPeriod, 5);
}

TEST(ResetCount, LonePointsAndTheTopEdgeMakeBandsOfTheirOwn) {
  const std::vector<double> hz = {1.5, 2.5, 3.5, 4.5, 5.5};
  const std::vector<int> counts = {2, 10, 2, 0, 3};
  const std::vector<DfUnreliableBand> bands = dfUnreliableBands(hz, counts);
  ASSERT_EQ(bands.size(), 2u);
  EXPECT_EQ(bands[0].lowHz, 2.5);
  EXPECT_EQ(bands[0].highHz, 2.5);
  EXPECT_EQ(bands[0].maxResetsPerPeriod, 10);
  EXPECT_EQ(bands[1].lowHz, 5.5);
  EXPECT_EQ(bands[1].highHz, 5.5);
  EXPECT_EQ(bands[1].maxResetsPerPeriod, 3);
  EXPECT_TRUE(dfUnreliableBands(hz, std::vector<int>{2, 2, 1, 0, 2}).empty());
  EXPECT_TRUE(dfUnreliableBands({}, {}).empty());
}

TEST(ResetCount, BadInputIsRejectedWithAMessageNamingIt) {
  const std::vector<std::uint8_t> flags(100, 0);
  const std::vector<double> x(100, 0.0);
  for (double bad : {1.5, 0.0, -3.0, std::nan(""), HUGE_VAL}) {
    EXPECT_NE(messageOf([&] { resetsPerPeriod(flags, bad); }).find("samplesPerPeriod (f_s/f) must be finite and >= 2"),
              std::string::npos)
        << bad;
    EXPECT_NE(messageOf([&] { peakPerPeriod(x, bad); }).find("samplesPerPeriod"), std::string::npos) << bad;
  }
  EXPECT_NE(messageOf([&] { resetsPerPeriod(flags, 120.0); }).find("holds no whole period"), std::string::npos);
  EXPECT_NE(messageOf([&] { peakPerPeriod(x, 100.5); }).find("holds no whole period"), std::string::npos);
  std::vector<double> withNan(x);
  withNan[42] = std::nan("");
  EXPECT_NE(messageOf([&] { peakPerPeriod(withNan, 10.0); }).find("sample 42 is not finite"), std::string::npos);

  const std::vector<double> hz = {10, 20, 30};
  EXPECT_NE(messageOf([&] {
              dfUnreliableBands(hz, std::vector<int>{3, 3});
            }).find("3 frequencies but 2 reset counts"),
            std::string::npos);
  EXPECT_NE(messageOf([&] {
              dfUnreliableBands(std::vector<double>{10, 10, 30}, std::vector<int>{3, 3, 3});
            }).find("must increase strictly"),
            std::string::npos);
  EXPECT_NE(messageOf([&] {
              dfUnreliableBands(std::vector<double>{0, 10, 30}, std::vector<int>{3, 3, 3});
            }).find("hz[0] must be finite and > 0"),
            std::string::npos);
  EXPECT_NE(messageOf([&] {
              dfUnreliableBands(hz, std::vector<int>{3, -1, 3});
            }).find("must be >= 0, got -1"),
            std::string::npos);
}

}  // namespace
}  // namespace resetlab
