// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/study_job.hpp"

#include <chrono>
#include <exception>
#include <mutex>

#include "resetlab/study/design_landscape.hpp"
#include "window/job_runner.hpp"

namespace resetlab::ui {

namespace {

// The UI thread builds and paints the fast result first; the sweeps would take both cores from
// it. Then a short quiet time: during a drag the next edit comes and cancels them. A newer edit
// ends both waits at once (it cancels the job and wakes the runner's waits).
bool waitBeforeStreaming(const StudyJob& job, StudyMemory& memory, JobContext& context) {
  context.waitUntil([&] { return memory.painted.load() >= job.generation; },
                    std::chrono::milliseconds(StudyMemory::kPaintWaitMs));
  return context.waitUntil([] { return false; }, std::chrono::milliseconds(StudyMemory::kStreamQuietMs));
}

// Tune, analyse, simulate; post the fast result; then the identification. Null if cancelled; a
// study without controllers if the design cannot be computed.
std::shared_ptr<const StudyResult> runFast(const StudyJob& job, StudyMemory& memory,
                                           const std::shared_ptr<const StudyJobSink>& sink, JobContext& context) {
  const auto start = std::chrono::steady_clock::now();
  const quint64 g = job.generation;
  StudyRequest request;
  request.responses = true;
  request.harmonics = true;
  request.timeDomain = true;
  request.identification = job.identification;
  request.previous = memory.lastStudy.get();
  request.cancel = context.cancelFlag();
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
    live->curves = liveCurves(*partial, memory.lastShown.get());
    live->computeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::shared_ptr<const LiveResult> shown = live;
    memory.lastShown = shown;
    context.post([sink, shown] { sink->fastReady(shown); });
    if (job.identification) waitBeforeStreaming(job, memory, context);
  };
  request.identificationPoint = [&](const std::string& name, const IdentificationPoint& p) {
    const std::lock_guard<std::mutex> lock(progressMutex);
    ++finished;
    const int done = static_cast<int>(finished);
    const int all = static_cast<int>(total);
    context.post([sink, g, controller = QString::fromStdString(name), p, done, all] {
      sink->identificationPoint(g, controller, p);
      sink->identificationProgress(g, done, all);
    });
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
    std::shared_ptr<const LiveResult> shown = failed;
    context.post([sink, shown] { sink->fastReady(shown); });
    return empty;  // nothing more to compute
  }
  memory.lastStudy = study;  // reused by the next edit, cancelled or not
  if (study->cancelled) return nullptr;
  for (const ControllerResult& c : study->controllers)
    if (c.identificationError)
      context.post([sink, g, message = QString::fromStdString(*c.identificationError)] {
        sink->identificationFailed(g, message);
      });
  return study;
}

void runLandscape(const StudyJob& job, StudyMemory& memory, const std::shared_ptr<const StudyJobSink>& sink,
                  JobContext& context, const std::shared_ptr<const StudyResult>& base) {
  const ControllerSpec* spec = base->design.find(job.landscapeController);
  if (!spec || !hasLandscape(*spec)) return;
  StudyRequest request;
  request.landscape = LandscapeRequest{job.landscapeController, LandscapeGridSpec{}, true};
  request.landscapeCache = memory.landscapes.get();
  request.previous = base.get();
  request.cancel = job.landscapeCancel.get();  // set by a newer edit or landscape request
  const quint64 serial = job.landscapeSerial;
  request.landscapeProgress = [&](std::size_t done, std::size_t total) {
    context.post([sink, serial, done = static_cast<int>(done), total = static_cast<int>(total)] {
      sink->landscapeProgress(serial, done, total);
    });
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
  std::shared_ptr<const DesignLandscape> landscape = study ? study->landscape : nullptr;
  context.post(
      [sink, serial, g = job.generation, landscape, error] { sink->landscapeReady(serial, g, landscape, error); });
}

}  // namespace

std::shared_ptr<const StudyOutcome> runStudyJob(const StudyJob& job, StudyMemory& memory,
                                                const std::shared_ptr<const StudyJobSink>& sink, JobContext& context) {
  auto outcome = std::make_shared<StudyOutcome>();
  outcome->generation = job.generation;
  if (context.isCancelled()) return outcome;
  std::shared_ptr<const StudyResult> base = job.base ? job.base->study : nullptr;
  if (job.fast) {
    base = runFast(job, memory, sink, context);
    if (!base) return outcome;
    if (!base->controllers.empty()) outcome->study = base;
  }
  if (job.landscape && !job.landscapeController.empty() && !base->controllers.empty() &&
      !isCancelled(job.landscapeCancel.get()))
    runLandscape(job, memory, sink, context, base);
  return outcome;
}

}  // namespace resetlab::ui
