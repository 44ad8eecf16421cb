// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file recompute_engine.hpp
/// Live recompute off the UI thread. schedule() takes a snapshot (copy) of the design; a
/// single-shot timer coalesces a burst of edits into one request; a StudyWorker on its own
/// QThread runs the study pipeline for it: the fast part first (tuning, DF, metrics, tracking and
/// noise runs), then the identification sweep streamed point by point, then the design landscape
/// of one Reset PID. Every request has a generation number; a newer request cancels the older one
/// (flags checked by the core) and results of a superseded generation are dropped, so the latest
/// request wins and the UI thread never waits. The engine itself lives on the UI thread: its
/// signals arrive there.
#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>
#include <string>

#include "resetlab/study/design_landscape.hpp"
#include "resetlab/simulation/identification.hpp"
#include "window/live_result.hpp"

class QThread;

namespace resetlab::ui {

class StudyWorker;
struct StudyJob;

class RecomputeEngine : public QObject {
  Q_OBJECT

public:
  explicit RecomputeEngine(QObject* parent = nullptr);
  ~RecomputeEngine() override;

  /// Debounce interval of the coalescing timer, ms (0: coalesce the edits of one event-loop pass).
  void setDelay(int ms) { timer_.setInterval(ms); }
  int delay() const { return timer_.interval(); }
  /// Whether requests include the identification sweep and the landscape (both on by default).
  void setStreaming(bool identification, bool landscape);
  /// The Reset PID whose landscape is computed (empty: none).
  void setLandscapeController(const std::string& name) { landscapeController_ = name; }
  const std::string& landscapeController() const { return landscapeController_; }

  /// Schedules a recompute of a copy of `design` and returns its generation. Cancels the request
  /// in progress at once; the new one starts when the timer fires.
  quint64 schedule(const Design& design, quint64 editSerial);
  /// Starts the pending request now instead of waiting for the timer.
  void flush();
  /// Recomputes only the landscape for `base` (e.g. another controller was chosen).
  void scheduleLandscape(const std::shared_ptr<const LiveResult>& base);

  /// The UI has painted the fast result of `generation`: the streamed parts may take the cores.
  void markPainted(quint64 generation);

  quint64 latestGeneration() const { return generation_; }
  /// True while the latest request has not finished all its parts.
  bool busy() const { return finishedGeneration_ != generation_ || pending_ != nullptr || landscapeBusy_; }

Q_SIGNALS:
  /// The fast part of the latest request is ready.
  void fastReady(const std::shared_ptr<const resetlab::ui::LiveResult>& result);
  /// One identified point of `controller` (latest generation only).
  void identificationPoint(quint64 generation, const QString& controller,
                           const resetlab::IdentificationPoint& point);
  /// finished / total points of the whole sweep (all controllers).
  void identificationProgress(quint64 generation, int finished, int total);
  /// The sweep of a controller could not run (its message).
  void identificationFailed(quint64 generation, const QString& message);
  void landscapeProgress(quint64 generation, int finished, int total);
  void landscapeReady(quint64 generation, const std::shared_ptr<const resetlab::DesignLandscape>& landscape,
                      const QString& error);
  /// Every part of the latest request is done (or failed).
  void finished(quint64 generation);

private:
  /// A job for the current generation, cancelling the landscape in progress: it gets a new
  /// landscape flag and the current cancel flag.
  std::shared_ptr<StudyJob> makeJob();
  void start();
  void send(const std::shared_ptr<StudyJob>& job);

  QTimer timer_;
  QThread* thread_;
  StudyWorker* worker_;  // lives in thread_; runs the jobs in order
  std::shared_ptr<StudyJob> pending_;
  std::shared_ptr<CancelFlag> cancel_;
  std::shared_ptr<CancelFlag> landscapeCancel_;
  quint64 generation_ = 0;
  quint64 finishedGeneration_ = 0;
  quint64 jobId_ = 0;
  bool landscapeBusy_ = false;
  bool identification_ = true;
  bool landscape_ = true;
  std::string landscapeController_;
};

}  // namespace resetlab::ui
