// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file job_runner.hpp
/// The window's one way to work off the UI thread. A job is a function that runs on a worker
/// thread with a JobContext: its cancel token (handed to the core: StudyRequest::cancel,
/// AutotuneOptions::cancel), its generation, progress and intermediate values posted to the UI
/// thread, and its result, returned as std::shared_ptr<const R> and delivered on the UI thread
/// as that same immutable object. Every job belongs to a lane, one per kind of background work
/// (the live study, the tuner, the tour's questions, the report export); a lane runs its jobs one
/// at a time, in order, on a thread of its own, and a job started in a lane supersedes the lane's
/// earlier ones: their tokens are set and whatever they still post is dropped, so the latest job
/// of a lane wins and the UI thread never waits for one. Inside a job the core's parallel loop
/// (base/parallel.hpp, oneTBB) does the work.
///
/// Deliveries happen on the UI thread only while the job's context object lives and the job has
/// not been discarded; the posts of one job arrive in the order they were made.
#include <QObject>
#include <QString>
#include <QtGlobal>
#include <chrono>
#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <type_traits>
#include <utility>

#include "resetlab/base/parallel.hpp"

namespace resetlab::ui {

/// The window's kinds of background work: each has a lane (a thread) of its own.
enum class JobLane { Study, Tuning, TourQuestion, Report };
inline constexpr std::size_t kJobLaneCount = 4;

/// How far a job is: `done` of `total` steps, and what it is doing.
struct JobProgress {
  int done = 0;
  int total = 0;
  QString text;
};

namespace detail {
struct JobState;
struct RunnerShared;
template <typename T>
struct IsConstSharedPtr : std::false_type {};
template <typename T>
struct IsConstSharedPtr<std::shared_ptr<const T>> : std::true_type {};
}  // namespace detail

/// The UI thread's hold on one job (copyable; an empty handle refers to no job).
class JobHandle {
public:
  JobHandle() = default;
  explicit operator bool() const { return state_ != nullptr; }
  /// The job's number in its lane: later jobs have larger ones (0 for an empty handle).
  quint64 generation() const;
  /// Asks the job to stop. It still delivers what it returns (a result marked cancelled).
  void cancel() const;
  /// Stops the job and drops whatever it still posts, its result included.
  void discard() const;
  /// True from the start until its result was delivered, or it was discarded.
  bool isRunning() const;
  /// True once cancel() or discard() was called.
  bool isCancelled() const;

private:
  friend class JobRunner;
  explicit JobHandle(std::shared_ptr<detail::JobState> state) : state_(std::move(state)) {}
  std::shared_ptr<detail::JobState> state_;
};

/// What a job sees on its thread. Every member may be called from any thread.
class JobContext {
public:
  quint64 generation() const;
  /// The cancel token, for the core.
  const CancelFlag* cancelFlag() const;
  bool isCancelled() const;
  /// Reports progress to the job's progress handler. Reports that come faster than the UI thread
  /// takes them are coalesced: the handler gets the latest.
  void progress(int done, int total, const QString& text = {});
  /// Runs `f` on the UI thread, after the job's earlier posts, unless by then the job was
  /// discarded or its context object destroyed.
  void post(std::function<void()> f);
  /// Waits until `ready()` holds, the job is cancelled, or `timeout` has passed; returns false if
  /// the job is cancelled. `ready` is checked again whenever JobRunner::wake() is called.
  bool waitUntil(const std::function<bool()>& ready, std::chrono::milliseconds timeout);

private:
  friend class JobRunner;
  explicit JobContext(std::shared_ptr<detail::JobState> state) : state_(std::move(state)) {}
  /// The job's last post: marks it finished on the UI thread, then runs `f` as post() would.
  void finish(std::function<void()> f);
  std::shared_ptr<detail::JobState> state_;
};

class JobRunner : public QObject {
  Q_OBJECT

public:
  /// Supersede: the lane's earlier jobs are discarded. Queue: they go on, and this one runs after
  /// them.
  enum class Start { Supersede, Queue };
  using ProgressHandler = std::function<void(const JobProgress&)>;

  explicit JobRunner(QObject* parent = nullptr);
  /// Discards every job and waits for the lanes' threads, which a job leaves within one check of
  /// its cancel token.
  ~JobRunner() override;

  /// Runs `work(JobContext&)` on `lane`'s thread. It returns std::shared_ptr<const R>; `done` gets
  /// that object on the UI thread (null if `work` threw: a job should return its errors in its
  /// result). `done` and `progress` are called only while `context` lives and the job was not
  /// discarded.
  template <typename Work, typename Done>
  JobHandle start(JobLane lane, QObject* context, Work work, Done done, ProgressHandler progress = {},
                  Start how = Start::Supersede);

  /// Discards every job of `lane`.
  void discard(JobLane lane);
  /// Wakes the jobs waiting in JobContext::waitUntil: what they wait for may hold now.
  void wake();
  /// The generation of the latest job started in `lane` (0 before the first).
  quint64 latestGeneration(JobLane lane) const;

private:
  /// Runs a job on its lane's thread.
  static void execute(const std::shared_ptr<detail::JobState>& job);
  JobHandle enqueue(JobLane lane, QObject* context, std::function<void(JobContext&)> run, ProgressHandler progress,
                    Start how);

  struct Lanes;
  std::unique_ptr<Lanes> lanes_;
  std::shared_ptr<detail::RunnerShared> shared_;
};

template <typename Work, typename Done>
JobHandle JobRunner::start(JobLane lane, QObject* context, Work work, Done done, ProgressHandler progress, Start how) {
  using Result = std::invoke_result_t<Work&, JobContext&>;
  static_assert(detail::IsConstSharedPtr<Result>::value,
                "a job returns its result as std::shared_ptr<const R>: immutable once it is posted");
  auto run = [work = std::move(work), done = std::move(done)](JobContext& job) mutable {
    Result result;
    try {
      result = work(job);
    } catch (const std::exception& e) {
      qWarning("resetlab: a background job failed: %s", e.what());
    }
    job.finish([done, result = std::move(result)]() mutable { done(std::move(result)); });
  };
  return enqueue(lane, context, std::move(run), std::move(progress), how);
}

}  // namespace resetlab::ui
