// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/recompute_engine.hpp"

#include <utility>

#include "window/study_job.hpp"

namespace resetlab::ui {

RecomputeEngine::RecomputeEngine(JobRunner* runner, QObject* parent)
    : QObject(parent),
      runner_(runner),
      memory_(std::make_shared<StudyMemory>()),
      landscapeCancel_(std::make_shared<CancelFlag>(false)) {
  timer_.setSingleShot(true);
  timer_.setInterval(0);
  connect(&timer_, &QTimer::timeout, this, &RecomputeEngine::start);
  // What the jobs post arrives here, on the UI thread; the runner has already dropped the posts
  // of superseded requests. Only the latest landscape request gets through.
  auto sink = std::make_shared<StudyJobSink>();
  sink->fastReady = [this](const std::shared_ptr<const LiveResult>& result) {
    if (result->generation == generation_) Q_EMIT fastReady(result);
  };
  sink->identificationPoint = [this](quint64 g, const QString& controller, const IdentificationPoint& p) {
    if (g == generation_) Q_EMIT identificationPoint(g, controller, p);
  };
  sink->identificationProgress = [this](quint64 g, int done, int total) {
    if (g == generation_) Q_EMIT identificationProgress(g, done, total);
  };
  sink->identificationFailed = [this](quint64 g, const QString& message) {
    if (g == generation_) Q_EMIT identificationFailed(g, message);
  };
  sink->landscapeProgress = [this](quint64 serial, int done, int total) {
    if (serial == landscapeSerial_) Q_EMIT landscapeProgress(generation_, done, total);
  };
  sink->landscapeReady = [this](quint64 serial, quint64 g, const std::shared_ptr<const DesignLandscape>& l,
                                const QString& error) {
    if (serial == landscapeSerial_) Q_EMIT landscapeReady(g, l, error);
  };
  sink_ = std::move(sink);
}

RecomputeEngine::~RecomputeEngine() {
  landscapeCancel_->store(true);
  runner_->discard(JobLane::Study);
}

const std::shared_ptr<LandscapeCache>& RecomputeEngine::landscapes() const { return memory_->landscapes; }

void RecomputeEngine::setStreaming(bool identification, bool landscape) {
  identification_ = identification;
  landscape_ = landscape;
}

std::shared_ptr<StudyJob> RecomputeEngine::makeJob() {
  landscapeCancel_->store(true);
  landscapeCancel_ = std::make_shared<CancelFlag>(false);
  auto job = std::make_shared<StudyJob>();
  job->generation = generation_;
  job->landscapeSerial = ++landscapeSerial_;
  job->landscapeController = landscapeController_;
  job->landscapeCancel = landscapeCancel_;
  return job;
}

void RecomputeEngine::markPainted(quint64 generation) {
  memory_->painted.store(generation);
  runner_->wake();
}

quint64 RecomputeEngine::schedule(const Design& design, quint64 editSerial) {
  runner_->discard(JobLane::Study);  // the request in progress stops now, not when the timer fires
  ++generation_;
  std::shared_ptr<StudyJob> job = makeJob();
  job->editSerial = editSerial;
  job->design = design;
  job->identification = identification_;
  job->landscape = landscape_;
  pending_ = std::move(job);
  // Coalesce from the first edit of a burst: a continuous drag still gets a result per interval.
  if (!timer_.isActive()) timer_.start();
  return generation_;
}

void RecomputeEngine::scheduleLandscape(const std::shared_ptr<const LiveResult>& base) {
  if (!base || base->generation != generation_) return;
  std::shared_ptr<StudyJob> job = makeJob();
  job->fast = false;
  job->identification = false;
  job->landscape = true;
  job->design = base->study->design;
  job->base = base;
  landscapeBusy_ = true;
  landscapeJob_.discard();
  landscapeJob_ = send(job, JobRunner::Start::Queue);  // after the request it belongs to
}

void RecomputeEngine::flush() {
  if (!pending_) return;
  timer_.stop();
  start();
}

void RecomputeEngine::start() {
  if (!pending_) return;
  std::shared_ptr<StudyJob> job = std::move(pending_);
  pending_.reset();
  landscapeBusy_ = job->landscape && !job->landscapeController.empty();
  landscapeJob_ = {};
  send(job, JobRunner::Start::Supersede);
}

JobHandle RecomputeEngine::send(const std::shared_ptr<StudyJob>& job, JobRunner::Start how) {
  const quint64 serial = ++jobSerial_;
  std::shared_ptr<const StudyJob> sent = job;
  std::shared_ptr<StudyMemory> memory = memory_;
  std::shared_ptr<const StudyJobSink> sink = sink_;
  return runner_->start(
      JobLane::Study, this,
      [sent, memory, sink](JobContext& context) { return runStudyJob(*sent, *memory, sink, context); },
      [this, serial, g = job->generation](const std::shared_ptr<const StudyOutcome>& outcome) {
        if (outcome && outcome->study && g == generation_) Q_EMIT studyComplete(g, outcome->study);
        if (serial != jobSerial_) return;
        finishedGeneration_ = g;
        landscapeBusy_ = false;
        Q_EMIT finished(g);
      },
      {}, how);
}

}  // namespace resetlab::ui
