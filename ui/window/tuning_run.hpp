// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file tuning_run.hpp
/// One run of the automatic tuner off the UI thread: resetlab::autotune, the same search
/// `resetlab tune` runs, on a snapshot of the design, in a thread of its own. It reports the best
/// candidate so far at most every kProgressIntervalMs (with its curve points, made on the
/// tuner's thread), stops when cancelled, and hands over the result once. Signals come from the
/// tuner's thread; Qt queues them to the receiver's.
#include <QObject>
#include <QString>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <thread>

#include "figures/candidate_overlay.hpp"
#include "resetlab/tuning/autotune.hpp"

namespace resetlab::ui {

/// What a running tuner has done so far.
struct TuningProgress {
  std::size_t evaluations = 0;
  std::size_t budget = 0;
  std::optional<TuningEvaluation> best;  ///< the best scored candidate so far
  /// The best candidate's curves, when it changed since the last report (null otherwise).
  std::shared_ptr<const CandidateOverlay> overlay;
};

class TuningRun : public QObject {
  Q_OBJECT

public:
  static constexpr int kProgressIntervalMs = 100;

  /// `overlayLabel` names the candidate's curves in the legends.
  TuningRun(Design design, TuningSettings settings, std::string overlayLabel, QObject* parent = nullptr);
  /// Cancels the run and waits for it.
  ~TuningRun() override;

  /// Starts the run (once).
  void start();
  /// Asks the run to stop: `finished` follows within one candidate evaluation per thread.
  void cancel();
  bool isRunning() const { return running_.load(); }
  bool isCancelling() const { return cancel_.load(); }

Q_SIGNALS:
  void progress(const resetlab::ui::TuningProgress& progress);
  /// The run ended: `result` is null if it could not start (`error` says why: bad settings, a
  /// design whose runs cannot be built); result->cancelled if it was cancelled.
  void finished(const std::shared_ptr<const resetlab::AutotuneResult>& result, const QString& error);

private:
  void run();
  void report(const AutotuneProgress& p);
  void reportResult(const AutotuneResult& r);

  Design design_;
  TuningSettings settings_;
  std::string overlayLabel_;
  CancelFlag cancel_{false};
  std::atomic<bool> running_{false};
  std::thread thread_;
  // Touched by the tuner's progress callback only (one call at a time).
  std::chrono::steady_clock::time_point lastReport_{};
  std::shared_ptr<const StudyResult> reportedStudy_;
};

}  // namespace resetlab::ui

Q_DECLARE_METATYPE(resetlab::ui::TuningProgress)
