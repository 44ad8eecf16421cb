// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file tuning_run.hpp
/// One run of the automatic tuner as a job of the window's runner (the Tuning lane):
/// resetlab::autotune, the same search `resetlab tune` runs, on a snapshot of the design. It
/// reports the best candidate so far at most every kProgressIntervalMs (with its curve points,
/// made on the job's thread), stops when cancelled, and hands over the result once.
#include <QString>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "figures/candidate_overlay.hpp"
#include "resetlab/tuning/autotune.hpp"
#include "window/job_runner.hpp"

namespace resetlab::ui {

/// What a running tuner has done so far.
struct TuningProgress {
  std::size_t evaluations = 0;
  std::size_t budget = 0;
  std::optional<TuningEvaluation> best;  ///< the best scored candidate so far
  /// The best candidate's curves, when it changed since the last report (null otherwise).
  std::shared_ptr<const CandidateOverlay> overlay;
};

/// How a run ended: `result` is null if it could not start (`error` says why: bad settings, a
/// design whose runs cannot be built); result->cancelled if it was cancelled.
struct TuningOutcome {
  std::shared_ptr<const AutotuneResult> result;
  QString error;
};

inline constexpr int kTuningProgressIntervalMs = 100;

/// Starts the tuner on `runner`'s Tuning lane, superseding a run in progress there. `progress`
/// and `finished` are called on the UI thread while `context` lives; `overlayLabel` names the
/// candidate's curves in the legends.
JobHandle startTuningRun(JobRunner& runner, QObject* context, Design design, TuningSettings settings,
                         std::string overlayLabel, std::function<void(const TuningProgress&)> progress,
                         std::function<void(const TuningOutcome&)> finished);

}  // namespace resetlab::ui
