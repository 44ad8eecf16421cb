// SPDX-License-Identifier: GPL-3.0-or-later
// Bracketing, bisection and golden-section search in log ω against closed-form roots and maxima.
#include "resetlab/base/scalar_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace resetlab {
namespace {

std::vector<double> logGrid(double start, double stop, int count) {
  std::vector<double> g;
  for (int i = 0; i < count; ++i) g.push_back(start * std::pow(stop / start, i / (count - 1.0)));
  return g;
}

TEST(BisectLog, FindsTheRootOfAnIncreasingFunction) {
  // ω² − 2 = 0 at √2.
  int calls = 0;
  const double root = bisectLog([&](double w) { ++calls; return w * w - 2.0; }, 1.0, 10.0);
  EXPECT_NEAR(root, std::sqrt(2.0), 1e-12);
  EXPECT_LE(calls, 81);
}

TEST(BisectLog, FindsTheRootOfADecreasingFunction) {
  // The first-order lag's magnitude 1/√(1 + ω²) = 1/√2 at ω = 1, the corner.
  const double corner = bisectLog([](double w) { return 1.0 / std::sqrt(1.0 + w * w) - 1.0 / std::sqrt(2.0); }, 1e-3, 1e3);
  EXPECT_NEAR(corner, 1.0, 1e-12);
}

TEST(BisectLog, ARootAtAnEndIsReturned) {
  // f(b) = 0: every midpoint keeps the sign of f(a), so the bracket closes on b.
  EXPECT_NEAR(bisectLog([](double w) { return w - 4.0; }, 1.0, 4.0), 4.0, 1e-11);
}

TEST(FirstSignChange, GivesTheFirstBracketOnTheGrid) {
  // cos(ω) changes sign at π/2, 3π/2, …: the first bracket holds π/2.
  const std::vector<double> grid = logGrid(0.1, 100.0, 200);
  const auto bracket = firstSignChange([](double w) { return std::cos(w); }, grid);
  ASSERT_TRUE(bracket);
  EXPECT_LT(bracket->first, std::acos(0.0));
  EXPECT_GE(bracket->second, std::acos(0.0));
  // Neighbours on the grid.
  EXPECT_DOUBLE_EQ(bracket->second / bracket->first, grid[1] / grid[0]);
  EXPECT_NEAR(bisectLog([](double w) { return std::cos(w); }, bracket->first, bracket->second), std::acos(0.0), 1e-12);
}

TEST(FirstSignChange, NoSignChangeNoBracket) {
  const std::vector<double> grid = logGrid(1.0, 10.0, 50);
  EXPECT_FALSE(firstSignChange([](double w) { return w; }, grid));
  EXPECT_FALSE(firstSignChange([](double w) { return w; }, std::vector<double>{}));
  EXPECT_FALSE(firstSignChange([](double w) { return w; }, std::vector<double>{2.0}));
}

TEST(FirstSignChange, APairWithANanIsNoBracket) {
  // +1 at 1, NaN at 2, −1 at 3, −1 at 4: no pair of numbers differs in sign.
  const std::vector<double> grid{1.0, 2.0, 3.0, 4.0};
  const auto f = [](double w) { return w == 2.0 ? std::numeric_limits<double>::quiet_NaN() : (w < 2.0 ? 1.0 : -1.0); };
  EXPECT_FALSE(firstSignChange(f, grid));
  // A zero counts as the non-positive side.
  const auto bracket = firstSignChange([](double w) { return w < 2.5 ? 1.0 : 0.0; }, grid);
  ASSERT_TRUE(bracket);
  EXPECT_EQ(bracket->first, 2.0);
  EXPECT_EQ(bracket->second, 3.0);
}

TEST(MaximiseLog, FindsThePeakOfALeadPhase) {
  // The lead (s/ω_d + 1)/(s/ω_t + 1) has its most phase at √(ω_d ω_t), asin((ω_t − ω_d)/(ω_t + ω_d)).
  const double wd = 30.0, wt = 1200.0;
  const auto phase = [&](double w) { return std::atan(w / wd) - std::atan(w / wt); };
  const double peak = maximiseLog(phase, wd, wt);
  EXPECT_NEAR(peak / std::sqrt(wd * wt), 1.0, 1e-6);  // the phase is flat at its peak: √ε in ω
  EXPECT_NEAR(phase(peak), std::asin((wt - wd) / (wt + wd)), 1e-12);
}

TEST(MaximiseLog, FindsAPeakSymmetricInLogOmega) {
  // −(ln ω − ln 3)² peaks at ω = 3.
  const double peak = maximiseLog([](double w) { return -std::pow(std::log(w) - std::log(3.0), 2.0); }, 0.01, 100.0);
  EXPECT_NEAR(peak, 3.0, 3e-6);
}

TEST(MaximiseLog, AMonotonicFunctionPeaksAtTheEnd) {
  EXPECT_NEAR(maximiseLog([](double w) { return w; }, 1.0, 8.0), 8.0, 1e-9);
  EXPECT_NEAR(maximiseLog([](double w) { return -w; }, 1.0, 8.0), 1.0, 1e-9);
}

}  // namespace
}  // namespace resetlab
