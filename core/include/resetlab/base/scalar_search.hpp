// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file scalar_search.hpp
/// The one home of ResetLab's searches along a frequency axis: finding where a function changes
/// sign (a scan for a bracket, then bisection) and where it peaks (golden-section search). Every
/// search runs in log ω, the variable a Bode plot is drawn in, so a bracket [a, b] must have
/// 0 < a < b; the functions take any callable f(double) → double and evaluate nothing but f.
#include <cmath>
#include <optional>
#include <span>
#include <utility>

namespace resetlab {

/// The point of a sign change of f in [a, b] (0 < a < b, f(a) and f(b) of opposite signs, or one
/// of them zero), by bisection on log ω: each step keeps the half whose ends differ in sign (a
/// midpoint with f = 0 counts as the side of b). Stops when b/a − 1 < 1e-13 or after 80 halvings
/// and returns the geometric mean of the last bracket.
template <typename F>
double bisectLog(F&& f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < 80; ++i) {
    const double m = std::sqrt(a * b);
    const double fm = f(m);
    if ((fm > 0.0) == (fa > 0.0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
    if (b / a - 1.0 < 1e-13) break;
  }
  return std::sqrt(a * b);
}

/// The first neighbours (ω_k, ω_{k+1}) of an increasing grid where f changes sign: f(ω_k) > 0
/// and f(ω_{k+1}) ≤ 0, or f(ω_k) ≤ 0 and f(ω_{k+1}) > 0; a pair with a NaN is never one. Empty
/// if there is none; f is evaluated once per grid point up to the bracket.
template <typename F>
std::optional<std::pair<double, double>> firstSignChange(F&& f, std::span<const double> grid) {
  if (grid.empty()) return std::nullopt;
  double previous = f(grid[0]);
  for (std::size_t i = 1; i < grid.size(); ++i) {
    const double next = f(grid[i]);
    if (!std::isnan(previous) && !std::isnan(next) && (previous > 0.0) != (next > 0.0))
      return std::pair{grid[i - 1], grid[i]};
    previous = next;
  }
  return std::nullopt;
}

/// The point of the maximum of f on [a, b] (0 < a < b) by golden-section search in log ω, for an f
/// with one maximum on the bracket (any f gives a local maximum or an end). Two evaluations start
/// it and each step reuses one; stops when the bracket is narrower than 1e-12 in log ω or after
/// 100 steps and returns its geometric mean. Ties move the upper end down.
template <typename F>
double maximiseLog(F&& f, double a, double b) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double la = std::log(a), lb = std::log(b);
  double l1 = lb - g * (lb - la), l2 = la + g * (lb - la);
  double f1 = f(std::exp(l1)), f2 = f(std::exp(l2));
  for (int i = 0; i < 100 && lb - la > 1e-12; ++i) {
    if (f1 < f2) {
      la = l1;
      l1 = l2;
      f1 = f2;
      l2 = la + g * (lb - la);
      f2 = f(std::exp(l2));
    } else {
      lb = l2;
      l2 = l1;
      f2 = f1;
      l1 = lb - g * (lb - la);
      f1 = f(std::exp(l1));
    }
  }
  return std::exp(0.5 * (la + lb));
}

}  // namespace resetlab
