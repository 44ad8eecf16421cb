// SPDX-License-Identifier: GPL-3.0-or-later
/// @file study_time_domain.cpp
/// The pipeline step that runs the tracking and noise experiments of every controller and
/// summarises them by the one rule of time_domain.hpp (summariseRuns).
#include "study_steps.hpp"

namespace resetlab::steps {

namespace {

// The runs of a controller depend on its tuning and the inputs; its summaries also on the noise
// window.
bool keepsRuns(const StudyResult& study, const StudyResult* previous, const ControllerResult& c,
               const ControllerResult*& old) {
  old = previous ? previous->find(c.spec.name) : nullptr;
  if (!old || !old->sameTuning(c) || previous->inputs != study.inputs) return false;
  if (previous->design.scenario.noise.window != study.design.scenario.noise.window) return false;
  return old->timeDomainError || (old->trackingRun && old->noiseRun);
}

}  // namespace

void addTimeDomainInputs(StudyResult& study, const StudyRequest& request) {
  if (study.inputs || study.inputsError) return;
  if (!study.simulated) {
    study.inputsError = study.stageError.value_or("there is no stage model to simulate");
    return;
  }
  const StudyResult* previous = request.previous;
  if (previous && previous->inputs && previous->inputs->builtFor(study.design, *study.simulated)) {
    study.inputs = previous->inputs;
    return;
  }
  try {
    study.inputs = std::make_shared<const TimeDomainInputs>(timeDomainInputs(study.design, *study.simulated));
  } catch (const std::exception& e) {
    study.inputsError = e.what();
  }
}

void addTimeDomain(StudyResult& study, const StudyRequest& request) {
  addTimeDomainInputs(study, request);
  // One job per run, so that the runs of all controllers spread over the threads.
  struct Job {
    std::size_t controller;
    SimulationCase which;
    RunOutcome outcome;
  };
  std::vector<Job> jobs;
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < study.controllers.size(); ++i) {
    ControllerResult& c = study.controllers[i];
    if (!c.ok() || !isRequested(request, c.spec.name)) continue;
    if (!study.inputs) {
      c.timeDomainError = c.spec.name + ": " + *study.inputsError;
      continue;
    }
    const ControllerResult* old = nullptr;
    if (keepsRuns(study, request.previous, c, old)) {
      c.trackingRun = old->trackingRun;
      c.noiseRun = old->noiseRun;
      c.tracking = old->tracking;
      c.noise = old->noise;
      c.timeDomainError = old->timeDomainError;
      continue;
    }
    todo.push_back(i);
    // The noise run is the longer: first, so that the threads finish together.
    jobs.push_back({i, SimulationCase::Noise, {}});
    jobs.push_back({i, SimulationCase::Tracking, {}});
  }
  parallelFor(
      jobs.size(),
      [&](std::size_t k) {
        Job& job = jobs[k];
        job.outcome = trySimulate(study.controllers[job.controller].controller, study.design, job.which, *study.inputs);
      },
      request.cancel);
  if (isCancelled(request.cancel)) return;
  for (std::size_t n = 0; n < todo.size(); ++n) {
    ControllerResult& c = study.controllers[todo[n]];
    RunOutcome& noise = jobs[2 * n].outcome;
    RunOutcome& tracking = jobs[2 * n + 1].outcome;
    const RunSummaries s = summariseRuns(c.spec.name, tracking, noise, *study.inputs, study.design.scenario.noise.window);
    c.tracking = s.tracking;
    c.noise = s.noise;
    c.timeDomainError = s.error;
    // Diverged runs are kept: the figures show them up to the divergence.
    if (tracking.result) c.trackingRun = std::make_shared<const SimulationResult>(std::move(*tracking.result));
    if (noise.result) c.noiseRun = std::make_shared<const SimulationResult>(std::move(*noise.result));
  }
}

}  // namespace resetlab::steps
