// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/study_worker.hpp"

#include <chrono>
#include <exception>

namespace resetlab::ui {

void StudyWorker::markPainted(quint64 generation) {
  painted_.store(generation);
  wake();
}

void StudyWorker::wake() {
  { const std::lock_guard<std::mutex> lock(wakeMutex_); }  // a waiting worker has checked or is waiting
  wake_.notify_all();
}

bool StudyWorker::waitBeforeStreaming(const StudyJob& job) {
  // The UI thread builds and paints the fast result first; the sweeps would take both cores from
  // it. Then a short quiet time: during a drag the next edit comes and cancels them. A newer edit
  // ends both waits at once (wake()), so the worker is free for it.
  const auto stale = [&job] { return isCancelled(job.cancel.get()); };
  std::unique_lock<std::mutex> lock(wakeMutex_);
  wake_.wait_for(lock, std::chrono::milliseconds(kPaintWaitMs),
                 [&] { return stale() || painted_.load() >= job.generation; });
  wake_.wait_for(lock, std::chrono::milliseconds(kStreamQuietMs), stale);
  return !stale();
}

void StudyWorker::run(const std::shared_ptr<const StudyJob>& job) {
  if (isCancelled(job->cancel.get())) return;
  std::shared_ptr<const StudyResult> base = job->base ? job->base->study : nullptr;
  if (job->fast) {
    base = runFast(*job);
    if (!base) return;
  }
  if (job->landscape && !job->landscapeController.empty() && !base->controllers.empty() &&
      !isCancelled(job->landscapeCancel.get()))
    runLandscape(*job, base);
  if (isCancelled(job->cancel.get())) return;
  Q_EMIT jobFinished(job->id, job->generation);
}

std::shared_ptr<const StudyResult> StudyWorker::runFast(const StudyJob& job) {
  const auto start = std::chrono::steady_clock::now();
  const quint64 g = job.generation;
  StudyRequest request;
  request.responses = true;
  request.harmonics = true;
  request.timeDomain = true;
  request.identification = job.identification;
  request.previous = lastStudy_.get();
  request.cancel = job.cancel.get();
  std::size_t total = 0;  // identification points of the controllers that could be tuned
  std::mutex progressMutex;
  std::size_t finished = 0;
  // The fast part, as soon as the runs are done: curves made here, then posted.
  request.partDone = [&](StudyPart part, const std::shared_ptr<const StudyResult>& partial) {
    if (part != StudyPart::TimeDomain) return;
    for (const ControllerResult& c : partial->controllers)
      if (c.ok()) total += static_cast<std::size_t>(job.design.scenario.identification.points);
    auto live = std::make_shared<LiveResult>();
    live->generation = g;
    live->editSerial = job.editSerial;
    live->study = partial;
    live->curves = liveCurves(*partial, lastShown_.get());
    live->computeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    lastShown_ = live;
    Q_EMIT fastReady(live);
    if (job.identification) waitBeforeStreaming(job);
  };
  request.identificationPoint = [&](const std::string& name, const IdentificationPoint& p) {
    const std::lock_guard<std::mutex> lock(progressMutex);
    ++finished;
    Q_EMIT identificationPoint(g, QString::fromStdString(name), p);
    Q_EMIT identificationProgress(g, static_cast<int>(finished), static_cast<int>(total));
  };
  std::shared_ptr<const StudyResult> study;
  try {
    study = runStudy(job.design, request);
  } catch (const std::exception& e) {
    auto failed = std::make_shared<LiveResult>();
    failed->generation = g;
    failed->editSerial = job.editSerial;
    failed->error = e.what();
    auto empty = std::make_shared<StudyResult>();
    empty->design = job.design;
    failed->study = empty;
    Q_EMIT fastReady(failed);
    return empty;  // nothing more to compute
  }
  lastStudy_ = study;  // reused by the next edit, cancelled or not
  if (study->cancelled) return nullptr;
  for (const ControllerResult& c : study->controllers)
    if (c.identificationError) Q_EMIT identificationFailed(g, QString::fromStdString(*c.identificationError));
  return study;
}

void StudyWorker::runLandscape(const StudyJob& job, const std::shared_ptr<const StudyResult>& base) {
  const ControllerSpec* spec = base->design.find(job.landscapeController);
  if (!spec || !hasLandscape(*spec)) return;
  StudyRequest request;
  request.landscape = LandscapeRequest{job.landscapeController, LandscapeGridSpec{}, true};
  request.landscapeCache = &landscapes_;
  request.previous = base.get();
  request.cancel = job.landscapeCancel.get();
  request.landscapeProgress = [&](std::size_t done, std::size_t total) {
    Q_EMIT landscapeProgress(job.id, job.generation, static_cast<int>(done), static_cast<int>(total));
  };
  std::shared_ptr<const StudyResult> study;
  QString error;
  try {
    study = runStudy(base->design, request);
  } catch (const std::exception& e) {
    error = QString::fromStdString(e.what());
  }
  if (study && study->cancelled) return;
  if (study && study->landscapeError) error = QString::fromStdString(*study->landscapeError);
  Q_EMIT landscapeReady(job.id, job.generation, study ? study->landscape : nullptr, error);
}

}  // namespace resetlab::ui
