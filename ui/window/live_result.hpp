// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file live_result.hpp
/// What one recompute of the window produces from a snapshot of the design: the tuned and
/// analysed study, the tracking and noise runs (the fast part, a few ms), and later the streamed
/// identification points. Plain values, no Qt; computed on the worker thread.
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "figures/figure_data.hpp"
#include "resetlab/study.hpp"
#include "resetlab/time_domain.hpp"

namespace resetlab::ui {

struct LiveResult {
  LiveResult() {
    figures.study = &study;
    figures.compact = true;
  }
  LiveResult(const LiveResult&) = delete;
  LiveResult& operator=(const LiveResult&) = delete;

  std::uint64_t generation = 0;        ///< the request this answers (latest wins)
  std::uint64_t editSerial = 0;        ///< the document's edit step it was computed for
  std::optional<std::string> error;    ///< the design as a whole cannot be computed (InputError)
  StudyResult study;                   ///< every controller tuned and analysed, with its summaries
  FigureData figures;                  ///< study, runs, curve points and identified points for the figures
  std::shared_ptr<const TimeDomainInputs> inputs;  ///< what the runs were driven with (shared by results)
  double computeMs = 0.0;              ///< wall time of the fast part
};

/// The fast part: tuneAndAnalyse, then the tracking and noise runs and the figure points of every
/// controller that could be tuned (in parallel), the runs summarised by resetlab::summariseRuns as
/// addTimeDomain does. A run that diverges sets the controller's timeDomainError and is not kept.
/// Never throws: an invalid design sets `error`. Returns nullptr if `cancel` became true.
/// From `previous` it reuses what an edit left unchanged,
/// all of it pure functions of their inputs: the tuning of every controller whose spec is the same
/// (tuneAndAnalyse(design, previous)), the run inputs if the stage and scenario are the same, and
/// the runs and the figure points (figures.curves) of a controller whose tuned parameters are the
/// same. An edit of one controller so tunes, simulates and computes the curves of only that one;
/// the others' points are shared with `previous`, never copied.
std::shared_ptr<LiveResult> computeFast(const Design& design, const std::atomic<bool>* cancel = nullptr,
                                        const LiveResult* previous = nullptr);

}  // namespace resetlab::ui
