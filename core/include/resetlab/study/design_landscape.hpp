// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file design_landscape.hpp
/// The design landscape of a Reset PID: its phase margin and RMS tracking error over a (γ, α)
/// grid, every point tuned at the controller's own crossover ω_c with the controller's gain rule
/// (|L_DF(jω_c)| = 1, or the reference PID's high-frequency gain). The points are computed in
/// parallel (parallelFor); the tracking error follows the study's rule (trackingError over the end
/// of the first to the end of the last move). runStudy computes it as its last step and keeps it
/// in a LandscapeCache when the caller passes one.
///
/// Grid layout (as the landscape view expects): value(iγ, iα) = values[iα · gamma.size() + iγ],
/// one row per α. A point is NaN where it cannot be computed: no gain crossover, a tuning that
/// fails, or a tracking simulation that diverges.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "resetlab/study/landscape_grid.hpp"
#include "resetlab/base/parallel.hpp"
#include "resetlab/study/study.hpp"

namespace resetlab {

struct LandscapeOptions {
  bool tracking = true;               ///< also simulate the tracking run at every point
  const CancelFlag* cancel = nullptr;  ///< checked between points
  /// Called after each finished point (from the loop's threads, one call at a time).
  std::function<void(std::size_t finished, std::size_t total)> progress;
};

struct DesignLandscape {
  std::string controller;              ///< controller name
  double crossover = 0.0;              ///< ω_c the points are tuned at, rad/s
  std::vector<double> gamma;           ///< γ values, increasing
  std::vector<double> alpha;           ///< α values, increasing
  std::vector<double> phaseMarginDeg;  ///< PM (°) of the DF loop at its first crossover; NaN: none
  std::vector<double> trackingRms;     ///< RMS tracking error (m); empty if not asked
  double designGamma = 0.0;            ///< the controller's own γ and α (the marker)
  double designAlpha = 0.0;
  bool cancelled = false;              ///< stopped early: unfinished points are NaN

  /// Value of `values` at grid indices (iγ, iα).
  double at(const std::vector<double>& values, std::size_t ig, std::size_t ia) const {
    return values[ia * gamma.size() + ig];
  }
};

/// Whether the (γ, α) landscape applies to a controller: its structure says so
/// (StructureInfo::hasLandscape; a Reset PID).
bool hasLandscape(const ControllerSpec& spec);

/// Computes the landscape of the Reset PID `controllerName` of `study` (tuned by runStudy; with
/// `options.tracking` the study must hold its time-domain inputs). Throws InputError if the
/// controller does not exist, is not a Reset PID, or the grid is invalid; DesignError if the
/// controller (or the PID its gain rule refers to) could not be tuned, or the tracking inputs are
/// missing.
DesignLandscape computeDesignLandscape(const StudyResult& study, const std::string& controllerName,
                                       const LandscapeGridSpec& grid = {}, const LandscapeOptions& options = {});

/// What a landscape depends on, as a key: the stage, f_s, probes and scenario, the swept
/// controller's spec and that of the PID its gain rule refers to, the grid and whether tracking
/// is included. Edits of other controllers leave it unchanged.
std::string landscapeCacheKey(const Design& design, const std::string& controllerName,
                              const LandscapeGridSpec& grid, bool tracking);

}  // namespace resetlab
