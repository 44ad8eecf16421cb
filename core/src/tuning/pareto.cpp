// SPDX-License-Identifier: GPL-3.0-or-later
/// @file pareto.cpp
/// The two-objective non-dominated set by one sort and one sweep.
#include "resetlab/tuning/pareto.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "resetlab/base/errors.hpp"

namespace resetlab {

std::vector<std::size_t> paretoFront(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size())
    throw InputError("Pareto front: " + std::to_string(x.size()) + " x values but " + std::to_string(y.size()) +
                     " y values");
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) order.push_back(i);
  // By x, then y, then index: a point is on the front iff its y is below every y before it.
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (x[a] != x[b]) return x[a] < x[b];
    if (y[a] != y[b]) return y[a] < y[b];
    return a < b;
  });
  std::vector<std::size_t> front;
  double lowestY = std::numeric_limits<double>::infinity();
  for (std::size_t i : order) {
    if (y[i] < lowestY) {
      front.push_back(i);
      lowestY = y[i];
    }
  }
  return front;
}

}  // namespace resetlab
