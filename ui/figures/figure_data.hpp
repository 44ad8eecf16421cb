// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file figure_data.hpp
/// What the figure builders draw from: the results of a study, as plain values. The window and
/// the report fill one of these and call the same builders (figures.hpp).
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "resetlab/simulation.hpp"
#include "resetlab/study.hpp"

namespace resetlab::ui {

struct ControllerCurves;

/// Closed-loop identification results of one controller (sine injected at the sensor).
struct IdentifiedPoints {
  std::vector<double> hz;                   ///< frequencies of the points, Hz
  std::vector<Complex> sensitivity;         ///< identified S(jf)
  std::vector<Complex> complementary;       ///< identified T(jf)
};

/// Recorded runs by controller name. Shared: a result the next recompute leaves unchanged, and a
/// figure that shows a subset, refer to the same run instead of copying its samples.
using RunsByController = std::map<std::string, std::shared_ptr<const SimulationResult>>;

struct FigureData {
  const StudyResult* study = nullptr;                   ///< tuned and analysed design (required)
  RunsByController tracking;                            ///< never null
  RunsByController noise;                               ///< never null
  std::map<std::string, IdentifiedPoints> identified;   ///< by controller name; may be partial (streaming)
  /// By controller name: the points of its curves, computed ahead (figure_curves.hpp); a
  /// controller without an entry has them computed when a figure draws it.
  std::map<std::string, std::shared_ptr<const ControllerCurves>> curves;
  std::vector<std::string> shown;                       ///< controller names to draw; empty = all
  /// First sample of the tracking metrics (TimeDomainInputs::firstMoveEnd); empty: computed from
  /// the design's reference.
  std::optional<std::size_t> firstMoveEnd;
  /// Window-sized figures: legends name the curves only, since the numbers they would quote are in
  /// the metrics table beside the plots; legends below a plot use its own width.
  bool compact = false;

  bool isShown(const std::string& name) const;
};

}  // namespace resetlab::ui
