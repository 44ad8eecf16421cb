// SPDX-License-Identifier: GPL-3.0-or-later
// The two-objective non-dominated set against a brute-force definition.
#include "resetlab/tuning/pareto.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "resetlab/base/errors.hpp"

namespace resetlab {
namespace {

bool dominated(std::size_t i, const std::vector<double>& x, const std::vector<double>& y) {
  for (std::size_t j = 0; j < x.size(); ++j)
    if (j != i && x[j] <= x[i] && y[j] <= y[i] && (x[j] < x[i] || y[j] < y[i])) return true;
  return false;
}

TEST(Pareto, SmallSetByHand) {
  // (1, 5) (2, 3) (3, 4) (4, 1) (2, 3) again (5, 1): the front is 0, 1, 3.
  const std::vector<double> x{1, 2, 3, 4, 2, 5}, y{5, 3, 4, 1, 3, 1};
  EXPECT_EQ(paretoFront(x, y), (std::vector<std::size_t>{0, 1, 3}));
}

TEST(Pareto, AgreesWithTheDefinitionOnRandomPoints) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(300), y(300);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = std::round(u(rng) * 40.0);  // ties on both axes
    y[i] = std::round(40.0 / (1.0 + x[i]) + u(rng) * 20.0);
  }
  const std::vector<std::size_t> front = paretoFront(x, y);
  std::vector<bool> onFront(x.size(), false);
  for (std::size_t k = 0; k < front.size(); ++k) {
    onFront[front[k]] = true;
    if (k > 0) {
      EXPECT_LT(x[front[k - 1]], x[front[k]]);
      EXPECT_GT(y[front[k - 1]], y[front[k]]);
    }
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (onFront[i]) {
      EXPECT_FALSE(dominated(i, x, y)) << i;
      continue;
    }
    // Off the front: dominated, or a repeat of a point on it.
    bool repeat = false;
    for (std::size_t j : front) repeat = repeat || (x[j] == x[i] && y[j] == y[i]);
    EXPECT_TRUE(dominated(i, x, y) || repeat) << i;
  }
}

TEST(Pareto, SkipsNonFiniteAndRejectsMismatchedLengths) {
  const std::vector<double> x{1, std::numeric_limits<double>::quiet_NaN(), 0.5}, y{1, 0, std::numeric_limits<double>::infinity()};
  EXPECT_EQ(paretoFront(x, y), (std::vector<std::size_t>{0}));
  const std::vector<double> shorter{1};
  EXPECT_THROW(paretoFront(x, shorter), InputError);
}

}  // namespace
}  // namespace resetlab
