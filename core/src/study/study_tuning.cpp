// SPDX-License-Identifier: GPL-3.0-or-later
/// @file study_tuning.cpp
/// The first step of the pipeline: every controller tuned by its rule (DESIGN §3.5) and analysed
/// in the frequency domain (metrics §3.6, stability §3.7).
#include <algorithm>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/stability/stage_stability.hpp"
#include "resetlab/structures/structure_tuning.hpp"
#include "resetlab/structures/tuning.hpp"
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
  const std::optional<TransferFunction>& shaping = spec.shapingFilter;
  switch (spec.kind) {
    case ControllerKind::Pid: {
      const PidTuning t = tunePid(plant, r.crossover, spec.phaseMarginDeg, spec.ratios);
      r.pid = t.parameters;
      r.kp = t.parameters.kp;
      r.controller = makePid(t.parameters);
      break;
    }
    case ControllerKind::ResetPid: {
      ResetPidParameters p = tuneResetPid(plant, r.crossover, spec.phaseMarginDeg, spec.gamma, spec.alpha, spec.ratios,
                                          spec.placement, shaping)
                                 .parameters;
      if (spec.gainRule == GainRule::MatchHighFrequencyGain) {
        const ControllerResult* ref = study.find(spec.reference);
        if (!ref || !ref->ok())
          throw DesignError(spec.name + ": its reference controller '" + spec.reference + "' could not be computed");
        const double probe = hzToRadPerSec(design.probes.highHz);
        if (shaping) p.kp *= highFrequencyGainFactor(makeResetPid(p, shaping), ref->controller, probe);
        else p = matchHighFrequencyGain(p, ref->controller, probe);
      }
      r.resetPid = p;
      r.kp = p.kp;
      r.gamma = p.gamma;
      r.controller = makeResetPid(p, shaping);
      break;
    }
    case ControllerKind::Cglp: {
      const CglpRule rule{spec.cglpPhaseDeg, spec.gamma, spec.alpha, spec.resetRatio, spec.tamingRatio};
      const CglpPidParameters p = tuneCglpPid(plant, r.crossover, spec.phaseMarginDeg, spec.ratios, rule, shaping).parameters;
      r.pid = p.pid;
      r.cglp = p.cglp;
      r.kp = p.pid.kp;
      r.gamma = p.cglp.gamma;
      r.controller = makeCglpPid(p);
      break;
    }
    case ControllerKind::Clegg: {
      const CleggPidParameters p = tuneCleggPid(plant, r.crossover, spec.phaseMarginDeg, spec.ratios, spec.gamma.value_or(0.0), shaping);
      r.pid = p.pid;
      r.kp = p.pid.kp;
      r.gamma = p.gamma;
      r.controller = makeCleggPid(p);
      break;
    }
    case ControllerKind::Pci: {
      const PciPidParameters p = tunePciPid(plant, r.crossover, spec.phaseMarginDeg, spec.ratios, spec.pciWeight, shaping);
      r.pid = p.pid;
      r.pciWeight = p.p;
      r.kp = p.pid.kp;
      r.controller = makePciPid(p);
      break;
    }
    case ControllerKind::Reset: {
      Controller blocks = controllerOf(*spec.structure, 1.0);
      blocks.shapingFilter = shaping;
      const bool gammaForAll = !spec.structure->aRho;
      const ResetChainTuning t =
          tuneResetChain(blocks, plant, r.crossover, spec.phaseMarginDeg, gammaForAll, spec.gamma, spec.kp);
      r.kp = t.kp;
      r.gamma = t.gamma;
      r.controller = t.controller;
      break;
    }
  }
  if (shaping) r.controller.shapingFilter = shaping;
  const Controller& c = r.controller;
  r.metrics = loopMetrics([&](double w) { return controllerResponse(c, w) * plant.at(w); },
                          [&](double w) { return controllerResponse(c, w); }, probesOf(design, plant));
  r.stability = analyseStability(c, plant);
  return r;
}

// What tuneController reads besides the spec: the stage, f_s and the probes.
bool sameTuningSetup(const Design& a, const Design& b) {
  return a.plant == b.plant && a.samplingHz == b.samplingHz && a.probes == b.probes;
}

bool refersToAnother(const ControllerSpec& s) {
  return s.kind == ControllerKind::ResetPid && s.gainRule == GainRule::MatchHighFrequencyGain;
}

// The tuning and analysis of `old`, without the later steps' parts.
ControllerResult tuningOf(const ControllerResult& old) {
  ControllerResult r;
  r.spec = old.spec;
  r.error = old.error;
  r.controller = old.controller;
  r.crossover = old.crossover;
  r.kp = old.kp;
  r.gamma = old.gamma;
  r.pid = old.pid;
  r.resetPid = old.resetPid;
  r.cglp = old.cglp;
  r.pciWeight = old.pciWeight;
  r.metrics = old.metrics;
  r.stability = old.stability;
  return r;
}

}  // namespace

void tuneControllers(StudyResult& study, const StudyRequest& request) {
  const Design& design = study.design;
  const StudyResult* previous = request.previous;
  if (previous && !sameTuningSetup(previous->design, design)) previous = nullptr;
  // Controllers that refer to another (match the PID's HF gain) are tuned after the rest.
  std::vector<const ControllerSpec*> order;
  for (const ControllerSpec& s : design.controllers)
    if (!refersToAnother(s)) order.push_back(&s);
  for (const ControllerSpec& s : design.controllers)
    if (refersToAnother(s)) order.push_back(&s);
  std::vector<std::string> reused;
  const auto wasReused = [&reused](const std::string& name) {
    return std::find(reused.begin(), reused.end(), name) != reused.end();
  };
  for (const ControllerSpec* s : order) {
    // The same spec in the same setup tunes to the same result, and so does one that refers to
    // another controller if that one was reused too.
    const ControllerResult* old = previous ? previous->find(s->name) : nullptr;
    if (old && old->spec == *s && (!refersToAnother(*s) || wasReused(s->reference))) {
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
