// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file recompute_engine.hpp
/// Live recompute off the UI thread. schedule() takes a snapshot (copy) of the design; a
/// single-shot timer coalesces a burst of edits into one request; the request runs as a study job
/// (study_job.hpp) on the Study lane of the window's job runner: the fast part first (tuning, DF,
/// metrics, tracking and noise runs), then the identification sweep streamed point by point, then
/// the design landscape of one Reset PID. Every request has a generation number; a newer request
/// supersedes the older one at once (the runner sets its token, which the core checks, and drops
/// what it still posts), so the latest request wins and the UI thread never waits. A landscape
/// asked for on its own (another controller chosen) queues behind the request it belongs to and
/// replaces the landscape asked for before. The engine lives on the UI thread: its signals
/// arrive there.
#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>
#include <string>

#include "resetlab/simulation/identification.hpp"
#include "resetlab/study/design_landscape.hpp"
#include "window/job_runner.hpp"
#include "window/live_result.hpp"

namespace resetlab {
class LandscapeCache;
}

namespace resetlab::ui {

struct StudyJob;
struct StudyJobSink;
struct StudyMemory;

class RecomputeEngine : public QObject {
  Q_OBJECT

public:
  /// Runs its jobs on `runner` (which must outlive the engine's jobs: the session owns both).
  explicit RecomputeEngine(JobRunner* runner, QObject* parent = nullptr);
  /// Discards the jobs in progress (without waiting for them).
  ~RecomputeEngine() override;

  /// Debounce interval of the coalescing timer, ms (0: coalesce the edits of one event-loop pass).
  void setDelay(int ms) { timer_.setInterval(ms); }
  int delay() const { return timer_.interval(); }
  /// Whether requests include the identification sweep and the landscape (both on by default).
  void setStreaming(bool identification, bool landscape);
  /// The Reset PID whose landscape is computed (empty: none).
  void setLandscapeController(const std::string& name) { landscapeController_ = name; }
  const std::string& landscapeController() const { return landscapeController_; }
  /// The landscapes computed so far (thread-safe): the report export takes them from here.
  const std::shared_ptr<LandscapeCache>& landscapes() const;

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
  void identificationPoint(quint64 generation, const QString& controller, const resetlab::IdentificationPoint& point);
  /// finished / total points of the whole sweep (all controllers).
  void identificationProgress(quint64 generation, int finished, int total);
  /// The sweep of a controller could not run (its message).
  void identificationFailed(quint64 generation, const QString& message);
  /// The latest request's study with every part its job computed, the identification included.
  void studyComplete(quint64 generation, const std::shared_ptr<const resetlab::StudyResult>& study);
  void landscapeProgress(quint64 generation, int finished, int total);
  void landscapeReady(quint64 generation, const std::shared_ptr<const resetlab::DesignLandscape>& landscape,
                      const QString& error);
  /// Every part of the latest request is done (or failed).
  void finished(quint64 generation);

private:
  /// A job for the current generation that asks for a new landscape (the one in progress is
  /// cancelled).
  std::shared_ptr<StudyJob> makeJob();
  void start();
  JobHandle send(const std::shared_ptr<StudyJob>& job, JobRunner::Start how);

  JobRunner* runner_;
  std::shared_ptr<StudyMemory> memory_;
  std::shared_ptr<const StudyJobSink> sink_;
  QTimer timer_;
  std::shared_ptr<StudyJob> pending_;
  std::shared_ptr<CancelFlag> landscapeCancel_;
  JobHandle landscapeJob_;  // the landscape asked for on its own, if any
  quint64 generation_ = 0;
  quint64 finishedGeneration_ = 0;
  quint64 jobSerial_ = 0;        // every job sent: `finished` comes from the latest
  quint64 landscapeSerial_ = 0;  // every landscape asked for: only the latest is shown
  bool landscapeBusy_ = false;
  bool identification_ = true;
  bool landscape_ = true;
  std::string landscapeController_;
};

}  // namespace resetlab::ui
