// SPDX-License-Identifier: GPL-3.0-or-later
/// @file study_identification.cpp
/// The pipeline step that identifies S and T of every controller by sine injection (DESIGN
/// §3.10), one controller after the other, its points in parallel and streamed as they finish.
#include "study_steps.hpp"

namespace resetlab::steps {

namespace {

std::vector<double> frequencies(const StudyResult& study, const StudyRequest& request) {
  if (!request.identificationHz) return identificationGrid(study.design.scenario.identification);
  std::vector<double> omega;
  for (double hz : *request.identificationHz) omega.push_back(hzToRadPerSec(hz));
  return omega;
}

bool sameSetup(const StudyResult& a, const StudyResult& b) {
  const IdentificationSpec& x = a.design.scenario.identification;
  const IdentificationSpec& y = b.design.scenario.identification;
  return a.simulated == b.simulated && a.design.samplingHz == b.design.samplingHz && x.amplitude == y.amplitude &&
         x.settleTime == y.settleTime && x.settlePeriods == y.settlePeriods && x.measurePeriods == y.measurePeriods &&
         a.design.scenario.rig == b.design.scenario.rig;
}

// Hands the points of an identification taken from an earlier result to the listener, as if
// they had just finished.
void stream(const StudyRequest& request, const std::string& name, const IdentificationResult& id) {
  if (!request.identificationPoint) return;
  for (std::size_t i = 0; i < id.omega.size(); ++i) {
    IdentificationPoint p;
    p.index = i;
    p.omega = id.omega[i];
    p.sensitivity = id.sensitivity[i];
    p.complementary = id.complementary[i];
    p.peak = id.peak[i];
    p.resetsPerPeriod = id.resetsPerPeriod[i];
    p.diverged = id.diverged[i] != 0;
    p.finished = i + 1;
    p.total = id.omega.size();
    request.identificationPoint(name, p);
  }
}

}  // namespace

void addIdentification(StudyResult& study, const StudyRequest& request) {
  std::vector<double> omega;
  try {
    omega = frequencies(study, request);
  } catch (const std::exception& e) {
    for (ControllerResult& c : study.controllers)
      if (c.ok() && isRequested(request, c.spec.name)) c.identificationError = c.spec.name + ": " + e.what();
    return;
  }
  const StudyResult* previous = request.previous;
  if (!study.simulated) {
    for (ControllerResult& c : study.controllers)
      if (c.ok() && isRequested(request, c.spec.name))
        c.identificationError = c.spec.name + ": " + study.stageError.value_or("there is no stage model to simulate");
    return;
  }
  const bool setupKept = previous && sameSetup(*previous, study);
  const Design& d = study.design;
  for (ControllerResult& c : study.controllers) {
    if (!c.ok() || !isRequested(request, c.spec.name)) continue;
    if (isCancelled(request.cancel)) return;
    const ControllerResult* old = setupKept ? previous->find(c.spec.name) : nullptr;
    if (old && old->identification && old->sameTuning(c) && old->identification->omega == omega) {
      c.identification = old->identification;
      stream(request, c.spec.name, *c.identification);
      continue;
    }
    IdentificationOptions options;
    options.cancel = request.cancel;
    options.plantDelay = study.simulated->delay;
    options.rig = d.scenario.rig;
    if (request.identificationPoint)
      options.progress = [&request, &c](const IdentificationPoint& p) { request.identificationPoint(c.spec.name, p); };
    try {
      auto id = std::make_shared<IdentificationResult>(
          identifyClosedLoop(c.controller, study.simulated->dynamics(), d.samplingHz, omega, d.scenario.identification, options));
      if (id->cancelled) return;
      c.identification = std::move(id);
    } catch (const std::exception& e) {
      c.identificationError = c.spec.name + ": " + e.what();
    }
  }
}

}  // namespace resetlab::steps
