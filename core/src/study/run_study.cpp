// SPDX-License-Identifier: GPL-3.0-or-later
/// @file run_study.cpp
/// runStudy: the pipeline of study.hpp, step by step (the steps are in study_*.cpp).
#include <cmath>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/study/design_landscape.hpp"
#include "resetlab/study/study.hpp"
#include "study_steps.hpp"

namespace resetlab {

namespace {

void validateRequest(const Design& design, const StudyRequest& request) {
  for (const std::string& name : request.only) {
    if (design.find(name)) continue;
    std::string names;
    for (const ControllerSpec& c : design.controllers) names += (names.empty() ? "" : ", ") + c.name;
    throw InputError("the design has no controller named '" + name + "' (its controllers: " + names + ")");
  }
  if (request.harmonics && (request.harmonicOrder < 1 || request.harmonicOrder % 2 == 0))
    throw InputError("the highest harmonic order must be odd and >= 1, got " + std::to_string(request.harmonicOrder));
  if (request.harmonicsHz && request.harmonicsBand)
    throw InputError("the harmonics take either frequencies or a band around the crossover, not both");
  if (const auto& band = request.harmonicsBand;
      band && !(band->fromRatio > 0.0 && band->toRatio > band->fromRatio && std::isfinite(band->toRatio) && band->points >= 2))
    throw InputError("the harmonics' band around the crossover must run from a ratio > 0 to a larger one over at least 2 "
                     "points, got " + formatNumber(band->fromRatio) + " to " + formatNumber(band->toRatio) + " over " +
                     std::to_string(band->points));
  for (const auto* hz : {&request.harmonicsHz, &request.identificationHz}) {
    if (!*hz) continue;
    for (double f : **hz)
      if (!std::isfinite(f) || f <= 0.0) throw InputError("frequencies must be > 0 Hz, got " + formatNumber(f));
  }
  if (request.landscape && !request.landscape->controller.empty()) {
    const ControllerSpec* spec = design.find(request.landscape->controller);
    if (!spec) throw InputError("landscape: the design has no controller named '" + request.landscape->controller + "'");
    if (!hasLandscape(*spec))
      throw InputError("landscape: controller '" + spec->name + "' has no (γ, α) landscape (a Reset PID has one)");
  }
}

}  // namespace

std::shared_ptr<const StudyResult> runStudy(const Design& design, const StudyRequest& request) {
  validate(design);
  validateRequest(design, request);
  auto study = std::make_shared<StudyResult>();
  study->design = design;

  // After each step: stop if cancelled, else show the result so far to whoever listens.
  const auto finished = [&](StudyPart part) {
    if (isCancelled(request.cancel)) {
      study->cancelled = true;
      return false;
    }
    if (request.partDone) request.partDone(part, std::make_shared<const StudyResult>(*study));
    return true;
  };

  steps::prepareStage(*study, request);
  steps::tuneControllers(*study, request);
  if (!finished(StudyPart::Tuning)) return study;
  if (request.responses) {
    steps::addResponses(*study, request);
    if (!finished(StudyPart::Responses)) return study;
  }
  if (request.harmonics) {
    steps::addHarmonics(*study, request);
    if (!finished(StudyPart::Harmonics)) return study;
  }
  if (request.timeDomain) {
    steps::addTimeDomain(*study, request);
    if (!finished(StudyPart::TimeDomain)) return study;
  }
  if (request.identification) {
    steps::addIdentification(*study, request);
    if (!finished(StudyPart::Identification)) return study;
  }
  if (request.landscape) {
    steps::addLandscape(*study, request);
    if (!finished(StudyPart::Landscape)) return study;
  }
  return study;
}

namespace steps {

bool isRequested(const StudyRequest& request, const std::string& name) {
  if (request.only.empty()) return true;
  for (const std::string& n : request.only)
    if (n == name) return true;
  return false;
}

}  // namespace steps

}  // namespace resetlab
