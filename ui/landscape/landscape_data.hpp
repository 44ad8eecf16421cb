// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file landscape_data.hpp
/// The value the design-landscape view draws: one figure of merit (phase margin, RMS tracking
/// error, …) sampled on a rectangular (γ, α) grid at the current crossover ω_c. Plain data, no Qt,
/// so the core's grid sweep can fill it directly.
#include <string>
#include <vector>

namespace resetlab::ui {

/// A scalar field z(x, y) on a rectangular grid, plus the current design point.
///
/// Layout: `z[iy * xs.size() + ix]` is the value at (xs[ix], ys[iy]) (row-major, one row per y).
/// A NaN value marks an infeasible point (e.g. the tuning rule has no solution there); triangles
/// that touch it are left out of the surface and drawn as a grey patch on the floor.
///
/// Preconditions checked by the renderer (it reports a message, it does not crash):
/// xs.size() ≥ 2, ys.size() ≥ 2, both finite and strictly increasing, z.size() = xs.size()·ys.size().
struct LandscapeGrid {
  std::vector<double> xs;  ///< γ values (reset factor), strictly increasing.
  std::vector<double> ys;  ///< α values (corner-frequency correction), strictly increasing.
  std::vector<double> z;   ///< Row-major values, NaN = infeasible.
  std::string xLabel;      ///< Axis title, UTF-8 (e.g. "γ").
  std::string yLabel;      ///< Axis title, UTF-8 (e.g. "α").
  std::string zLabel;      ///< Axis title with unit, UTF-8 (e.g. "phase margin [°]").
  double markerX = 0.0;    ///< Current design: γ.
  double markerY = 0.0;    ///< Current design: α.
  double markerZ = 0.0;    ///< Current design: value; NaN puts the marker on the floor.
  bool hasMarker = false;  ///< Draw the current-design marker.
};

}  // namespace resetlab::ui
