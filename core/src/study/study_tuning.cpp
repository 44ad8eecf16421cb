// SPDX-License-Identifier: GPL-3.0-or-later
/// @file study_tuning.cpp
/// The first step of the pipeline: every controller tuned by its structure's rule (DESIGN §3.5,
/// structure.hpp) and analysed in the frequency domain (metrics §3.6, stability §3.7).
#include <algorithm>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/stability/stage_stability.hpp"
#include "resetlab/structures/structure_registry.hpp"
#include "study_steps.hpp"

namespace resetlab::steps {

namespace {

// Tunes one controller (throws DesignError if infeasible); `study` holds the controllers tuned so
// far, for one that refers to another.
ControllerResult tuneController(const Design& design, const ControllerSpec& spec, const StudyResult& study) {
  ControllerResult r;
  r.spec = spec;
  r.crossover = hzToRadPerSec(spec.crossoverHz);
  if (spec.crossoverHz > design.samplingHz / 10.0) {
    throw DesignError(spec.name + ": crossover " + formatNumber(spec.crossoverHz) + " Hz is above f_s/10 = " +
                      formatNumber(design.samplingHz / 10.0) + " Hz; a " + formatNumber(design.samplingHz) +
                      " Hz loop cannot realise it");
  }
  const PlantResponse& plant = study.plant;
  const Structure& structure = structureOf(spec);
  const TuningContext context{plant, hzToRadPerSec(design.probes.highHz), [&study](const std::string& name) {
                                const ControllerResult* other = study.find(name);
                                return other && other->ok() ? &other->controller : nullptr;
                              }};
  TunedController t = structure.tune(spec, context);
  r.controller = std::move(t.controller);
  r.kp = t.kp;
  r.gamma = t.gamma;
  r.tunedValues = std::move(t.values);
  r.chainLabels = std::move(t.labels);
  r.lead = std::move(t.lead);
  r.gainRule = std::move(t.gainRule);
  r.solved = std::move(t.solved);
  const Controller& c = r.controller;
  r.metrics = loopMetrics([&](double w) { return controllerResponse(c, w) * plant.at(w); },
                          [&](double w) { return controllerResponse(c, w); }, probesOf(design, plant));
  r.stability = analyseStability(c, plant, study.simulated ? &*study.simulated : nullptr);
  return r;
}

// What tuneController reads besides the spec: the stage, f_s and the probes.
bool sameTuningSetup(const Design& a, const Design& b) {
  return a.plant == b.plant && a.samplingHz == b.samplingHz && a.probes == b.probes;
}

// The controller `s`'s rule refers to (tuned first), or empty.
std::string referenceOf(const ControllerSpec& s) { return structureOf(s).reference(s); }

// The tuning and analysis of `old`, without the later steps' parts.
ControllerResult tuningOf(const ControllerResult& old) {
  ControllerResult r;
  r.spec = old.spec;
  r.error = old.error;
  r.controller = old.controller;
  r.crossover = old.crossover;
  r.kp = old.kp;
  r.gamma = old.gamma;
  r.tunedValues = old.tunedValues;
  r.chainLabels = old.chainLabels;
  r.lead = old.lead;
  r.gainRule = old.gainRule;
  r.solved = old.solved;
  r.metrics = old.metrics;
  r.stability = old.stability;
  return r;
}

}  // namespace

void tuneControllers(StudyResult& study, const StudyRequest& request) {
  const Design& design = study.design;
  const StudyResult* previous = request.previous;
  if (previous && !sameTuningSetup(previous->design, design)) previous = nullptr;
  // Controllers whose rule refers to another (B matching the PID's HF gain) are tuned after the rest.
  std::vector<const ControllerSpec*> order;
  for (const ControllerSpec& s : design.controllers)
    if (referenceOf(s).empty()) order.push_back(&s);
  for (const ControllerSpec& s : design.controllers)
    if (!referenceOf(s).empty()) order.push_back(&s);
  std::vector<std::string> reused;
  const auto wasReused = [&reused](const std::string& name) {
    return std::find(reused.begin(), reused.end(), name) != reused.end();
  };
  for (const ControllerSpec* s : order) {
    // The same spec in the same setup tunes to the same result, and so does one that refers to
    // another controller if that one was reused too.
    const ControllerResult* old = previous ? previous->find(s->name) : nullptr;
    if (old && old->spec == *s && (referenceOf(*s).empty() || wasReused(referenceOf(*s)))) {
      study.controllers.push_back(tuningOf(*old));
      reused.push_back(s->name);
      continue;
    }
    try {
      study.controllers.push_back(tuneController(design, *s, study));
    } catch (const DesignError& e) {
      ControllerResult failed;
      failed.spec = *s;
      failed.crossover = hzToRadPerSec(s->crossoverHz);
      failed.error = e.what();
      study.controllers.push_back(failed);
    }
  }
  // In the design's order.
  std::vector<ControllerResult> ordered;
  for (const ControllerSpec& s : design.controllers) ordered.push_back(std::move(*std::find_if(
      study.controllers.begin(), study.controllers.end(), [&](const ControllerResult& c) { return c.spec.name == s.name; })));
  study.controllers = std::move(ordered);
}

}  // namespace resetlab::steps
