// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/job_runner.hpp"

#include <QMetaObject>
#include <QPointer>
#include <QThread>
#include <algorithm>
#include <array>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <vector>

namespace resetlab::ui {

namespace detail {

// What the runner's jobs share with it: where their posts go and how waiting jobs are woken.
struct RunnerShared {
  QObject* receiver = nullptr;  // the runner, on the UI thread; it stops every job before it dies
  std::mutex wakeMutex;
  std::condition_variable wake;

  void wakeAll() {
    { const std::lock_guard<std::mutex> lock(wakeMutex); }  // a waiting job has checked or is waiting
    wake.notify_all();
  }
};

struct JobState {
  quint64 generation = 0;
  CancelFlag cancel{false};
  std::atomic<bool> dropped{false};  // for the lane's thread: a discarded job that has not started is skipped
  std::shared_ptr<RunnerShared> shared;
  std::function<void(JobContext&)> run;  // until the lane's thread takes it

  // UI thread only.
  QPointer<QObject> context;
  JobRunner::ProgressHandler onProgress;
  bool discarded = false;
  bool finished = false;

  // The latest progress report, and whether one is on its way to the UI thread.
  std::mutex progressMutex;
  JobProgress latest;
  bool progressPosted = false;

  bool deliverable() const { return !discarded && context; }

  void discard() {
    discarded = true;
    dropped.store(true);
    cancel.store(true);
    shared->wakeAll();
  }

  // Queues `f` to the UI thread. The runner receives it: the context object may be destroyed in
  // the meantime, which `f` checks there.
  static void queue(const std::shared_ptr<JobState>& state, std::function<void()> f) {
    QMetaObject::invokeMethod(state->shared->receiver, std::move(f), Qt::QueuedConnection);
  }
};

}  // namespace detail

using detail::JobState;

namespace {

// One lane's thread: takes the lane's jobs in order and runs them.
class LaneThread : public QThread {
public:
  using Execute = void (*)(const std::shared_ptr<JobState>&);
  explicit LaneThread(Execute execute) : execute_(execute) {}

  void push(std::shared_ptr<JobState> job) {
    const std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(job));
    ready_.notify_one();
  }

  void stop() {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    ready_.notify_one();
  }

protected:
  void run() override {
    for (;;) {
      std::shared_ptr<JobState> job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        ready_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
        if (queue_.empty()) return;
        job = std::move(queue_.front());
        queue_.pop_front();
      }
      execute_(job);
    }
  }

private:
  Execute execute_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::shared_ptr<JobState>> queue_;
  bool stopping_ = false;
};

const char* laneName(JobLane lane) {
  switch (lane) {
    case JobLane::Study:
      return "resetlab-study";
    case JobLane::Tuning:
      return "resetlab-tuning";
    case JobLane::TourQuestion:
      return "resetlab-tour";
    case JobLane::Report:
      return "resetlab-report";
  }
  return "resetlab-job";
}

}  // namespace

struct JobRunner::Lanes {
  std::array<LaneThread*, kJobLaneCount> threads{};
  std::array<quint64, kJobLaneCount> generation{};
  std::array<std::vector<std::shared_ptr<JobState>>, kJobLaneCount> live;  // not yet finished or discarded
};

// JobHandle

quint64 JobHandle::generation() const { return state_ ? state_->generation : 0; }

void JobHandle::cancel() const {
  if (!state_) return;
  state_->cancel.store(true);
  state_->shared->wakeAll();
}

void JobHandle::discard() const {
  if (state_) state_->discard();
}

bool JobHandle::isRunning() const { return state_ && !state_->discarded && !state_->finished; }

bool JobHandle::isCancelled() const { return state_ && state_->cancel.load(); }

// JobContext

quint64 JobContext::generation() const { return state_->generation; }

const CancelFlag* JobContext::cancelFlag() const { return &state_->cancel; }

bool JobContext::isCancelled() const { return state_->cancel.load(); }

void JobContext::progress(int done, int total, const QString& text) {
  {
    const std::lock_guard<std::mutex> lock(state_->progressMutex);
    state_->latest = JobProgress{done, total, text};
    if (state_->progressPosted) return;  // the report on its way will carry this one
    state_->progressPosted = true;
  }
  JobState::queue(state_, [state = state_] {
    JobProgress latest;
    {
      const std::lock_guard<std::mutex> lock(state->progressMutex);
      latest = state->latest;
      state->progressPosted = false;
    }
    if (state->deliverable() && state->onProgress) state->onProgress(latest);
  });
}

void JobContext::post(std::function<void()> f) {
  JobState::queue(state_, [state = state_, f = std::move(f)] {
    if (state->deliverable()) f();
  });
}

void JobContext::finish(std::function<void()> f) {
  JobState::queue(state_, [state = state_, f = std::move(f)] {
    state->finished = true;
    if (state->deliverable()) f();
  });
}

bool JobContext::waitUntil(const std::function<bool()>& ready, std::chrono::milliseconds timeout) {
  detail::RunnerShared& shared = *state_->shared;
  std::unique_lock<std::mutex> lock(shared.wakeMutex);
  shared.wake.wait_for(lock, timeout, [&] { return isCancelled() || ready(); });
  return !isCancelled();
}

void JobRunner::execute(const std::shared_ptr<JobState>& job) {
  std::function<void(JobContext&)> work = std::move(job->run);
  if (job->dropped.load()) return;  // discarded before it started
  JobContext context(job);
  work(context);
}

// JobRunner

JobRunner::JobRunner(QObject* parent)
    : QObject(parent), lanes_(std::make_unique<Lanes>()), shared_(std::make_shared<detail::RunnerShared>()) {
  shared_->receiver = this;
}

JobRunner::~JobRunner() {
  for (auto& live : lanes_->live)
    for (const std::shared_ptr<JobState>& job : live) job->discard();
  shared_->wakeAll();
  for (LaneThread* thread : lanes_->threads) {
    if (!thread) continue;
    thread->stop();
    thread->wait();
    delete thread;
  }
}

JobHandle JobRunner::enqueue(JobLane lane, QObject* context, std::function<void(JobContext&)> run,
                             ProgressHandler progress, Start how) {
  const auto i = static_cast<std::size_t>(lane);
  std::vector<std::shared_ptr<JobState>>& live = lanes_->live[i];
  if (how == Start::Supersede)
    for (const std::shared_ptr<JobState>& job : live) job->discard();
  live.erase(std::remove_if(live.begin(), live.end(), [](const auto& job) { return job->discarded || job->finished; }),
             live.end());
  auto job = std::make_shared<JobState>();
  job->generation = ++lanes_->generation[i];
  job->shared = shared_;
  job->run = std::move(run);
  job->context = context;
  job->onProgress = std::move(progress);
  live.push_back(job);
  LaneThread*& thread = lanes_->threads[i];
  if (!thread) {
    thread = new LaneThread(&JobRunner::execute);
    thread->setObjectName(QString::fromLatin1(laneName(lane)));
    thread->start();
  }
  thread->push(job);
  return JobHandle(std::move(job));
}

void JobRunner::discard(JobLane lane) {
  std::vector<std::shared_ptr<JobState>>& live = lanes_->live[static_cast<std::size_t>(lane)];
  for (const std::shared_ptr<JobState>& job : live) job->discard();
  live.clear();
}

void JobRunner::wake() { shared_->wakeAll(); }

quint64 JobRunner::latestGeneration(JobLane lane) const { return lanes_->generation[static_cast<std::size_t>(lane)]; }

}  // namespace resetlab::ui
