// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file live_result.hpp
/// What the window shows of one recompute: the study the pipeline returned for a snapshot of the
/// design (runStudy, up to its time-domain runs), and the curve points made from it on the worker
/// thread. Immutable once made: the worker posts it as std::shared_ptr<const LiveResult> and the
/// UI thread only reads it. What arrives later (the streamed identification points, the
/// landscape) and what the user chose to show live in the window's state, not here.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "figures/figure_curves.hpp"
#include "resetlab/study/study.hpp"

namespace resetlab::ui {

struct LiveResult {
  std::uint64_t generation = 0;      ///< the request this answers (latest wins)
  std::uint64_t editSerial = 0;      ///< the document's edit step it was computed for
  std::optional<std::string> error;  ///< the design as a whole cannot be computed (InputError)
  std::shared_ptr<const StudyResult> study;  ///< never null; without controllers when `error` is set
  /// By controller name: the curve points of every controller that could be tuned.
  std::map<std::string, std::shared_ptr<const ControllerCurves>> curves;
  double computeMs = 0.0;            ///< wall time from the request to this result
};

/// The curve points of every tuned controller of `study`: those of `previous` where they were made
/// from the same responses and runs (an edit of one controller leaves the others'), the rest made
/// now, in parallel.
std::map<std::string, std::shared_ptr<const ControllerCurves>> liveCurves(const StudyResult& study,
                                                                          const LiveResult* previous);

}  // namespace resetlab::ui
