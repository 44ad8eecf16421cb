// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file candidate_overlay.hpp
/// A candidate design drawn over the window's figures as dashed curves: the automatic tuner's best
/// candidate so far, next to the controller it would replace. It travels in the FigureData
/// (FigureData::candidate), so every figure builder draws it the same way through buildFigure.
#include <memory>
#include <string>

#include "figures/figure_data.hpp"
#include "figures/figure_kind.hpp"

class QCustomPlot;

namespace resetlab::ui {

struct ControllerCurves;

struct CandidateOverlay {
  std::string controller;  ///< the name of the controller it is a candidate for
  std::string label;       ///< its legend entry, e.g. "Reset PID B: best so far"
  std::shared_ptr<const StudyResult> study;       ///< the candidate's study (keeps `curves`' sources alive)
  std::shared_ptr<const ControllerCurves> curves;  ///< what is drawn
};

/// The overlay of `controller` in `study` (which must hold it, computed), with its curve points.
/// Null if the study has no such controller or it could not be computed.
std::shared_ptr<const CandidateOverlay> makeCandidateOverlay(std::shared_ptr<const StudyResult> study,
                                                             const std::string& controller, const std::string& label);

/// Adds data.candidate's dashed curves to a figure built by buildFigure: L_DF on the open-loop
/// Bode, |S| and |T| on the sensitivity panels, the tracking error, the noise error on the panel
/// of its controller, and the reset lead. Nothing without a candidate, and nothing on the stage.
void drawCandidateOverlay(FigureKind kind, QCustomPlot& plot, const FigureData& data);

}  // namespace resetlab::ui
