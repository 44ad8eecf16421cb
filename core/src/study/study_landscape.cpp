// SPDX-License-Identifier: GPL-3.0-or-later
/// @file study_landscape.cpp
/// The pipeline's last step: the design landscape of one Reset PID, from the caller's cache when
/// it holds it.
#include "resetlab/study/design_landscape.hpp"
#include "resetlab/study/landscape_cache.hpp"
#include "study_steps.hpp"

namespace resetlab::steps {

namespace {

// The request's controller, or the first Reset PID that could be tuned; empty if none.
std::string landscapeController(const StudyResult& study, const LandscapeRequest& request) {
  if (!request.controller.empty()) return request.controller;
  for (const ControllerResult& c : study.controllers)
    if (c.ok() && hasLandscape(c.spec)) return c.spec.name;
  return {};
}

}  // namespace

void addLandscape(StudyResult& study, const StudyRequest& request) {
  const LandscapeRequest& asked = *request.landscape;
  const std::string name = landscapeController(study, asked);
  if (name.empty()) {
    // A design of linear controllers only has no (γ, α) to sweep: nothing to say.
    for (const ControllerSpec& s : study.design.controllers)
      if (hasLandscape(s)) {
        study.landscapeError = "no Reset PID of the design could be tuned, so there is no landscape to draw";
        break;
      }
    return;
  }
  if (asked.tracking) addTimeDomainInputs(study, request);
  const std::string key = landscapeCacheKey(study.design, name, asked.grid, asked.tracking);
  if (request.landscapeCache) {
    if (auto cached = request.landscapeCache->find(key)) {
      study.landscape = std::move(cached);
      return;
    }
  }
  LandscapeOptions options;
  options.tracking = asked.tracking;
  options.cancel = request.cancel;
  options.progress = request.landscapeProgress;
  try {
    auto landscape = std::make_shared<const DesignLandscape>(computeDesignLandscape(study, name, asked.grid, options));
    if (landscape->cancelled) return;
    if (request.landscapeCache) request.landscapeCache->insert(key, landscape);
    study.landscape = std::move(landscape);
  } catch (const std::exception& e) {
    study.landscapeError = e.what();
  }
}

}  // namespace resetlab::steps
