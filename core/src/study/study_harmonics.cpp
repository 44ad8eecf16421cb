// SPDX-License-Identifier: GPL-3.0-or-later
/// @file study_harmonics.cpp
/// The pipeline step that computes the closed-loop harmonics of every reset controller (DESIGN
/// §3.11): HOSISFs, pseudo-sensitivity |S_∞|, σ₂ and the predicted resets per period, on the
/// figures' range (or the frequencies asked for, or a band around each crossover). Fast enough
/// to follow the sliders.
#include "resetlab/harmonics/closed_loop_harmonics.hpp"
#include "resetlab/study/controller_responses.hpp"
#include "resetlab/base/errors.hpp"
#include "study_steps.hpp"

namespace resetlab::steps {

namespace {

// The default grid: the figures' range, and for a measured stage only where the data hold every
// harmonic nω up to N (DESIGN §3.12: never extrapolated). Or the band around c's crossover, or
// the frequencies asked for.
std::vector<double> frequencies(const StudyResult& study, const StudyRequest& request, const ControllerResult& c) {
  if (const auto& band = request.harmonicsBand) {
    const double wc = c.metrics.crossover.value_or(c.crossover);
    return logspace(band->fromRatio * wc, band->toRatio * wc, band->points);
  }
  if (!request.harmonicsHz) {
    auto [w0, w1] = responseRange(study.design, study.plant);
    if (study.plant.isMeasured()) w1 = std::min(w1, study.plant.highestOmega() / request.harmonicOrder);
    return logspace(w0, w1, kHarmonicPoints);
  }
  std::vector<double> omega;
  for (double hz : *request.harmonicsHz) omega.push_back(hzToRadPerSec(hz));
  return omega;
}

}  // namespace

void addHarmonics(StudyResult& study, const StudyRequest& request) {
  const StudyResult* previous = request.previous;
  const bool sameSetup = previous && previous->design.plant == study.design.plant;
  if (study.plant.isMeasured() && !request.harmonicsHz && !request.harmonicsBand &&
      !(study.plant.highestOmega() / request.harmonicOrder > responseRange(study.design, study.plant).first)) {
    for (ControllerResult& c : study.controllers)
      if (c.ok() && hasElement(c.controller) && isRequested(request, c.spec.name))
        c.harmonicsError = c.spec.name + ": the measured FRF ends too low for " + std::to_string(request.harmonicOrder) +
                           " harmonics of any frequency of the figures";
    return;
  }
  std::vector<std::size_t> todo;
  std::vector<std::vector<double>> omegas(study.controllers.size());
  for (std::size_t i = 0; i < study.controllers.size(); ++i) {
    ControllerResult& c = study.controllers[i];
    if (!c.ok() || !hasElement(c.controller) || !isRequested(request, c.spec.name)) continue;
    omegas[i] = frequencies(study, request, c);
    const ControllerResult* old = sameSetup ? previous->find(c.spec.name) : nullptr;
    if (old && old->harmonics && old->sameTuning(c) && old->harmonics->omega == omegas[i] &&
        old->harmonics->maxOrder == request.harmonicOrder)
      c.harmonics = old->harmonics;
    else
      todo.push_back(i);
  }
  const PlantResponse& plant = study.plant;
  parallelFor(
      todo.size(),
      [&](std::size_t k) {
        ControllerResult& c = study.controllers[todo[k]];
        try {
          c.harmonics = std::make_shared<const ClosedLoopHarmonics>(closedLoopHarmonics(
              lureForm(c.controller, plant), omegas[todo[k]], request.harmonicOrder));
        } catch (const DesignError& e) {  // a harmonic beyond the measured data
          c.harmonicsError = c.spec.name + ": " + e.what();
        }
      },
      request.cancel);
}

}  // namespace resetlab::steps
