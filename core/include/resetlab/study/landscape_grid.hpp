// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file landscape_grid.hpp
/// The (γ, α) grid of a design landscape (design_landscape.hpp).
#include <vector>

namespace resetlab {

/// The (γ, α) grid: `gammaPoints` values evenly spaced over [gammaMin, gammaMax] and `alphaPoints`
/// over [alphaMin, alphaMax]. γ ∈ (−1, 1], α > 0, at least 2 points each, min < max.
struct LandscapeGridSpec {
  double gammaMin = -0.9;
  double gammaMax = 0.9;
  int gammaPoints = 19;
  double alphaMin = 0.3;
  double alphaMax = 1.5;
  int alphaPoints = 13;

  bool operator==(const LandscapeGridSpec&) const = default;
};

/// The evenly spaced values of one grid axis (both ends included).
std::vector<double> landscapeAxis(double min, double max, int points);

}  // namespace resetlab
