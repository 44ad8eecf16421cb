// SPDX-License-Identifier: GPL-3.0-or-later
/// @file study_responses.cpp
/// The pipeline step that computes the figures' frequency responses of every controller.
#include "resetlab/study/controller_responses.hpp"
#include "study_steps.hpp"

namespace resetlab::steps {

void addResponses(StudyResult& study, const StudyRequest& request) {
  const StudyResult* previous = request.previous;
  const bool sameSetup = previous && previous->design.plant == study.design.plant &&
                         previous->design.samplingHz == study.design.samplingHz;
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < study.controllers.size(); ++i) {
    ControllerResult& c = study.controllers[i];
    if (!c.ok() || !isRequested(request, c.spec.name)) continue;
    const ControllerResult* old = sameSetup ? previous->find(c.spec.name) : nullptr;
    if (old && old->responses && old->sameTuning(c)) c.responses = old->responses;
    else todo.push_back(i);
  }
  parallelFor(
      todo.size(),
      [&](std::size_t k) {
        ControllerResult& c = study.controllers[todo[k]];
        c.responses = std::make_shared<const ControllerResponses>(controllerResponses(c, study.design, study.plant));
      },
      request.cancel);
}

}  // namespace resetlab::steps
