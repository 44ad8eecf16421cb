// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file study_job.hpp
/// The live study as a job of the window's runner (job_runner.hpp, the Study lane): the study
/// pipeline (runStudy) for one snapshot of the design, in the order the window shows it. The fast
/// part first (tuning, DF, metrics, tracking and noise runs, their curve points), posted at once;
/// then, once the UI has painted it, the identification sweep streamed point by point; then the
/// design landscape of one Reset PID. What the jobs keep from one to the next (StudyMemory: the
/// last study, to reuse what an edit left unchanged, and the last curve points) is touched by one
/// job at a time, since the lane runs them in order. What they post is immutable
/// (std::shared_ptr<const …>) or a plain value.
#include <QString>
#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "resetlab/study/design_landscape.hpp"
#include "resetlab/study/landscape_cache.hpp"
#include "window/live_result.hpp"

namespace resetlab::ui {

class JobContext;

/// One request of the window: a snapshot of the design and the parts it wants.
struct StudyJob {
  quint64 generation = 0;  ///< the design snapshot it answers
  quint64 editSerial = 0;
  quint64 landscapeSerial = 0;  ///< the landscape request it answers
  Design design;
  bool fast = true;  ///< tune, analyse, simulate (and stream the identification); false: landscape only
  bool identification = true;
  bool landscape = true;
  std::string landscapeController;         ///< the Reset PID whose landscape is computed (empty: none)
  std::shared_ptr<const LiveResult> base;  ///< landscape only: the result it belongs to
  /// Stops the landscape: set by a newer edit or landscape request. (The job's own token, set by a
  /// newer edit, stops the rest.)
  std::shared_ptr<CancelFlag> landscapeCancel;
};

/// What the study jobs keep between them.
struct StudyMemory {
  /// How long the streamed parts wait, after the fast result was painted, for a newer edit that
  /// would cancel them anyway (a slider being dragged), ms.
  static constexpr int kStreamQuietMs = 40;
  /// The longest they wait for the paint, ms.
  static constexpr int kPaintWaitMs = 250;

  std::shared_ptr<const StudyResult> lastStudy;                                     // the Study lane's thread only
  std::shared_ptr<const LiveResult> lastShown;                                      // the Study lane's thread only
  std::shared_ptr<LandscapeCache> landscapes = std::make_shared<LandscapeCache>();  // thread-safe
  std::atomic<quint64> painted{0};  ///< the generation the UI painted last (set from the UI thread)
};

/// Where a job's parts go on the UI thread (each call is posted through the JobContext, so a
/// superseded job's parts never arrive).
struct StudyJobSink {
  std::function<void(const std::shared_ptr<const LiveResult>&)> fastReady;
  std::function<void(quint64 generation, const QString& controller, const IdentificationPoint& point)>
      identificationPoint;
  /// finished / total points of the whole sweep (all controllers).
  std::function<void(quint64 generation, int finished, int total)> identificationProgress;
  std::function<void(quint64 generation, const QString& message)> identificationFailed;
  std::function<void(quint64 landscapeSerial, int finished, int total)> landscapeProgress;
  std::function<void(quint64 landscapeSerial, quint64 generation,
                     const std::shared_ptr<const DesignLandscape>& landscape, const QString& error)>
      landscapeReady;
};

/// What a job returns when it is done.
struct StudyOutcome {
  quint64 generation = 0;
  /// Every part the fast job computed (the identification included); null for a landscape-only
  /// job, a cancelled one, or a design that cannot be computed.
  std::shared_ptr<const StudyResult> study;
};

/// Runs `job` on the Study lane's thread.
std::shared_ptr<const StudyOutcome> runStudyJob(const StudyJob& job, StudyMemory& memory,
                                                const std::shared_ptr<const StudyJobSink>& sink, JobContext& context);

}  // namespace resetlab::ui
