// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/study.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "resetlab/errors.hpp"

namespace resetlab {

const ControllerResult* StudyResult::find(const std::string& name) const {
  for (const ControllerResult& c : controllers)
    if (c.spec.name == name) return &c;
  return nullptr;
}

MetricProbes probesOf(const Design& design) {
  MetricProbes p;
  p.lowFrequency = hzToRadPerSec(design.probes.lowHz);
  p.highFrequency = hzToRadPerSec(design.probes.highHz);
  return p;
}

ControllerResult tuneController(const Design& design, const ControllerSpec& spec, const StudyResult& study) {
  ControllerResult r;
  r.spec = spec;
  r.crossover = hzToRadPerSec(spec.crossoverHz);
  if (spec.crossoverHz > design.samplingHz / 10.0) {
    std::ostringstream msg;
    msg << spec.name << ": crossover " << spec.crossoverHz << " Hz is above f_s/10 = " << design.samplingHz / 10.0
        << " Hz; a " << design.samplingHz << " Hz loop cannot realise it";
    throw DesignError(msg.str());
  }
  const TransferFunction& plant = study.plant;
  if (spec.kind == ControllerKind::Pid) {
    const PidTuning t = tunePid(plant, r.crossover, spec.phaseMarginDeg, spec.ratios);
    r.pid = t.parameters;
    r.kp = t.parameters.kp;
    r.controller = makePid(t.parameters);
  } else {
    ResetPidParameters p =
        tuneResetPid(plant, r.crossover, spec.phaseMarginDeg, spec.gamma, spec.alpha, spec.ratios).parameters;
    if (spec.gainRule == GainRule::MatchHighFrequencyGain) {
      const ControllerResult* ref = study.find(spec.reference);
      if (!ref || !ref->ok())
        throw DesignError(spec.name + ": its reference controller '" + spec.reference + "' could not be computed");
      p = matchHighFrequencyGain(p, ref->controller, hzToRadPerSec(design.probes.highHz));
    }
    r.resetPid = p;
    r.kp = p.kp;
    r.gamma = p.gamma;
    r.controller = makeResetPid(p);
  }
  const Controller& c = r.controller;
  r.metrics = loopMetrics([&](double w) { return controllerResponse(c, w) * plant.at(w); },
                          [&](double w) { return controllerResponse(c, w); }, probesOf(design));
  r.stability = analyseStability(c, plant);
  return r;
}

namespace {

// What tuneController reads besides the spec: the stage, f_s and the probes.
bool sameTuningSetup(const Design& a, const Design& b) {
  return a.plant == b.plant && a.samplingHz == b.samplingHz && a.probes == b.probes;
}

StudyResult tuneAll(const Design& design, const StudyResult* previous) {
  validate(design);
  StudyResult study;
  study.design = design;
  study.plant = design.plant.transferFunction();
  if (previous && !sameTuningSetup(previous->design, design)) previous = nullptr;
  // Controllers that refer to another (match the PID's HF gain) are tuned after the rest.
  std::vector<const ControllerSpec*> order;
  for (const ControllerSpec& s : design.controllers)
    if (s.gainRule == GainRule::Crossover || s.kind == ControllerKind::Pid) order.push_back(&s);
  for (const ControllerSpec& s : design.controllers)
    if (!(s.gainRule == GainRule::Crossover || s.kind == ControllerKind::Pid)) order.push_back(&s);
  std::vector<std::string> reused;
  const auto wasReused = [&reused](const std::string& name) {
    return std::find(reused.begin(), reused.end(), name) != reused.end();
  };
  for (const ControllerSpec* s : order) {
    // The same spec in the same setup tunes to the same result, and so does one that refers to
    // another controller if that one was reused too.
    const ControllerResult* old = previous ? previous->find(s->name) : nullptr;
    const bool refers = s->kind == ControllerKind::ResetPid && s->gainRule == GainRule::MatchHighFrequencyGain;
    if (old && old->spec == *s && (!refers || wasReused(s->reference))) {
      ControllerResult copy = *old;
      copy.tracking.reset();
      copy.noise.reset();
      copy.timeDomainError.reset();
      study.controllers.push_back(std::move(copy));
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
  // Report in the design's order.
  std::vector<ControllerResult> ordered;
  for (const ControllerSpec& s : design.controllers) ordered.push_back(*study.find(s.name));
  study.controllers = std::move(ordered);
  return study;
}

}  // namespace

StudyResult tuneAndAnalyse(const Design& design) { return tuneAll(design, nullptr); }

StudyResult tuneAndAnalyse(const Design& design, const StudyResult& previous) { return tuneAll(design, &previous); }

}  // namespace resetlab
