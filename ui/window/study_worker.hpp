// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file study_worker.hpp
/// The window's worker: a QObject that lives on the recompute thread and runs the study pipeline
/// (runStudy) there. What it keeps (the last study, to reuse what an edit left unchanged; the last
/// curve points; the landscape cache) belongs to that thread alone. What it hands over is
/// immutable (std::shared_ptr<const …>) or a plain value, sent by signals that Qt queues to the
/// receiver's thread. The RecomputeEngine, on the UI thread, gives it jobs (run, queued) and tells
/// it when a result was painted (markPainted, thread-safe).
#include <QObject>
#include <QString>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>

#include "resetlab/study/design_landscape.hpp"
#include "resetlab/study/landscape_cache.hpp"
#include "window/live_result.hpp"

namespace resetlab::ui {

/// One request of the window: a snapshot of the design and the parts it wants.
struct StudyJob {
  quint64 id = 0;          ///< every job, full or landscape only
  quint64 generation = 0;  ///< the design snapshot it answers
  quint64 editSerial = 0;
  Design design;
  bool fast = true;  ///< tune, analyse, simulate (and stream the identification); false: landscape only
  bool identification = true;
  bool landscape = true;
  std::string landscapeController;         ///< the Reset PID whose landscape is computed (empty: none)
  std::shared_ptr<const LiveResult> base;  ///< landscape only: the result it belongs to
  std::shared_ptr<CancelFlag> cancel;           ///< set by a newer edit
  std::shared_ptr<CancelFlag> landscapeCancel;  ///< set by a newer edit or landscape request
};

class StudyWorker : public QObject {
  Q_OBJECT

public:
  /// How long the streamed parts wait, after the fast result was painted, for a newer edit that
  /// would cancel them anyway (a slider being dragged), ms.
  static constexpr int kStreamQuietMs = 40;
  /// The longest they wait for the paint, ms.
  static constexpr int kPaintWaitMs = 250;

  /// Runs a job; call it on the worker's thread (queued).
  void run(const std::shared_ptr<const StudyJob>& job);

  /// Thread-safe: the UI has painted the fast result of `generation`, so the streamed parts may
  /// take the cores.
  void markPainted(quint64 generation);
  /// Thread-safe: wakes the worker from its waits (a flag it checks changed).
  void wake();

Q_SIGNALS:
  void fastReady(const std::shared_ptr<const resetlab::ui::LiveResult>& result);
  void identificationPoint(quint64 generation, const QString& controller, const resetlab::IdentificationPoint& point);
  void identificationProgress(quint64 generation, int finished, int total);
  /// The sweep of a controller could not run (its message).
  void identificationFailed(quint64 generation, const QString& message);
  void landscapeProgress(quint64 job, quint64 generation, int finished, int total);
  void landscapeReady(quint64 job, quint64 generation, const std::shared_ptr<const resetlab::DesignLandscape>& landscape,
                      const QString& error);
  /// Every part of the job is done (not sent for a job a newer edit cancelled).
  void jobFinished(quint64 job, quint64 generation);

private:
  /// Tune, analyse, simulate; post the fast result; then the identification. Null if cancelled;
  /// a study without controllers if the design cannot be computed.
  std::shared_ptr<const StudyResult> runFast(const StudyJob& job);
  void runLandscape(const StudyJob& job, const std::shared_ptr<const StudyResult>& base);
  /// Waits for the paint of `job`'s fast result, then a short quiet time; false if cancelled.
  bool waitBeforeStreaming(const StudyJob& job);

  std::shared_ptr<const StudyResult> lastStudy_;
  std::shared_ptr<const LiveResult> lastShown_;
  LandscapeCache landscapes_;
  std::atomic<quint64> painted_{0};
  std::mutex wakeMutex_;
  std::condition_variable wake_;
};

}  // namespace resetlab::ui
