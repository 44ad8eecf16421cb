// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file design_landscape.hpp
/// The design landscape of a Reset PID: its phase margin and RMS tracking error over a (γ, α)
/// grid, every point tuned at the controller's own crossover ω_c with the controller's gain rule
/// (|L_DF(jω_c)| = 1, or the reference PID's high-frequency gain). The points are computed in
/// parallel threads; results are cached per design, controller and grid (a few entries), so the
/// window and the report do not sweep the same grid twice.
///
/// Grid layout (as the landscape view expects): value(iγ, iα) = values[iα · gamma.size() + iγ],
/// one row per α. A point is NaN where it cannot be computed: no gain crossover, a tuning that
/// fails, or a tracking simulation that diverges.
#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "resetlab/study.hpp"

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
};

struct LandscapeOptions {
  bool tracking = true;                      ///< also simulate the tracking run at every point
  unsigned threads = 0;                      ///< 0 = hardware concurrency (at least 1)
  const std::atomic<bool>* cancel = nullptr; ///< checked between points
  /// Called after each finished point (from worker threads, serialised by a mutex).
  std::function<void(std::size_t finished, std::size_t total)> progress;
};

struct DesignLandscape {
  std::string controller;              ///< controller name
  double crossover = 0.0;              ///< ω_c the points are tuned at, rad/s
  std::vector<double> gamma;           ///< γ values, increasing
  std::vector<double> alpha;           ///< α values, increasing
  std::vector<double> phaseMarginDeg;  ///< PM (°) of the DF loop at its first crossover; NaN: none
  std::vector<double> trackingRms;     ///< RMS of r − y after the first move (m); empty if not asked
  double designGamma = 0.0;            ///< the controller's own γ and α (the marker)
  double designAlpha = 0.0;
  bool cancelled = false;              ///< stopped early: unfinished points are NaN

  /// Value of `values` at grid indices (iγ, iα).
  double at(const std::vector<double>& values, std::size_t ig, std::size_t ia) const {
    return values[ia * gamma.size() + ig];
  }
};

/// The evenly spaced values of one grid axis (both ends included).
std::vector<double> landscapeAxis(double min, double max, int points);

/// Computes the landscape of the Reset PID `controllerName` of `study` (tuned by tuneAndAnalyse).
/// Throws InputError if the controller does not exist, is not a Reset PID, or the grid is invalid;
/// DesignError if the controller (or the PID its gain rule refers to) could not be tuned.
DesignLandscape computeDesignLandscape(const StudyResult& study, const std::string& controllerName,
                                       const LandscapeGridSpec& grid = {}, const LandscapeOptions& options = {});

/// The same, from a cache of the last few landscapes keyed by landscapeCacheKey; a cancelled sweep
/// is returned but not cached. Thread-safe.
std::shared_ptr<const DesignLandscape> cachedDesignLandscape(const StudyResult& study,
                                                             const std::string& controllerName,
                                                             const LandscapeGridSpec& grid = {},
                                                             const LandscapeOptions& options = {});

/// The cache key: the serialized design, the controller name, the grid and whether tracking is
/// included.
std::string landscapeCacheKey(const Design& design, const std::string& controllerName,
                              const LandscapeGridSpec& grid, bool tracking);

/// Drops every cached landscape.
void clearDesignLandscapeCache();
/// Number of cached landscapes (at most kLandscapeCacheCapacity).
std::size_t designLandscapeCacheSize();
inline constexpr std::size_t kLandscapeCacheCapacity = 8;

}  // namespace resetlab
