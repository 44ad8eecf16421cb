// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file figure_data.hpp
/// What the figure builders draw from: a study of the pipeline (runStudy) and what its front end
/// adds to it: the identified points so far (streamed in the window), the curve points computed
/// ahead, and which controllers are shown. The window and the report fill one of these and call
/// the same builders (figures.hpp).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "resetlab/study/study.hpp"
#include "resetlab/tour/tour.hpp"

namespace resetlab::ui {

struct CandidateOverlay;
struct ControllerCurves;

/// Closed-loop identification results of one controller (sine injected at the sensor).
struct IdentifiedPoints {
  std::vector<double> hz;                   ///< frequencies of the points, Hz
  std::vector<Complex> sensitivity;         ///< identified S(jf)
  std::vector<Complex> complementary;       ///< identified T(jf)
  std::vector<double> peak;                 ///< max |y + n|/a over the measured periods
  std::vector<int> resetsPerPeriod;         ///< max resets counted in one measured period

  /// Adds one finished point of a sweep, keeping the frequencies increasing.
  void insert(const IdentificationPoint& point);
  /// The bands where the loop reset more than twice per period (dfUnreliableBands).
  std::vector<DfUnreliableBand> unreliableBands() const;
};

struct FigureData {
  const StudyResult* study = nullptr;                   ///< the study drawn (required)
  std::map<std::string, IdentifiedPoints> identified;   ///< by controller name; may be partial (streaming)
  /// By controller name: the points of its curves, computed ahead (figure_curves.hpp); a
  /// controller without an entry has them computed when a figure draws it.
  std::map<std::string, std::shared_ptr<const ControllerCurves>> curves;
  std::vector<std::string> shown;                       ///< controller names to draw; empty = all
  /// Window-sized figures: legends name the curves only, since the numbers they would quote are in
  /// the metrics table beside the plots; legends below a plot use its own width.
  bool compact = false;
  /// A candidate drawn dashed over the figures (the tuner's best so far, candidate_overlay.hpp);
  /// null: none.
  std::shared_ptr<const CandidateOverlay> candidate;
  /// Regions a tour step talks about (tour.hpp), drawn on the figure whose file stem they name.
  std::vector<TourHighlight> highlights;

  bool isShown(const std::string& name) const;
};

/// A copy of `data` that shows only the named controllers (with their identified points and
/// curves).
FigureData onlyControllers(const FigureData& data, std::vector<std::string> names);

/// The identified points of every controller of `study` that was identified, without the points
/// whose run diverged.
std::map<std::string, IdentifiedPoints> identifiedPoints(const StudyResult& study);

/// The recorded run of a controller (tracking or noise), null if there is none or it holds no
/// samples.
const SimulationResult* runOf(const ControllerResult& controller, SimulationCase which);

}  // namespace resetlab::ui
