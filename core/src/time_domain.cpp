// SPDX-License-Identifier: GPL-3.0-or-later
/// @file time_domain.cpp
/// The paper's tracking and precision experiments on a tuned study (DESIGN §3.8–3.10, §4).
#include "resetlab/time_domain.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <iomanip>
#include <sstream>
#include <thread>

#include "resetlab/errors.hpp"
#include "resetlab/feedforward.hpp"
#include "resetlab/measurement_noise.hpp"

namespace resetlab {

namespace {

void requireOk(const ControllerResult& c) {
  if (!c.ok()) throw DesignError(*c.error);
}

SimulationInput trackingInput(const Design& design) {
  const SampledTrajectory ref = trackingReference(design);
  SimulationInput in;
  in.feedforward = feedforwardForce(ref, design.plant, design.scenario.feedforward);
  in.reference = ref.position;
  return in;
}

SimulationInput noiseInput(const Design& design) {
  const NoiseSpec& spec = design.scenario.noise;
  if (!std::isfinite(spec.duration) || spec.duration <= 0.0) {
    std::ostringstream msg;
    msg << "scenario.noise.duration_s must be > 0, got " << spec.duration;
    throw InputError(msg.str());
  }
  const double samples = std::round(spec.duration * design.samplingHz) + 1.0;
  if (!(samples <= 5.0e7)) {
    std::ostringstream msg;
    msg << "the noise run would need " << samples << " samples; at most 50000000 are supported: shorten "
        << "scenario.noise.duration_s";
    throw InputError(msg.str());
  }
  const auto n = static_cast<std::size_t>(samples);
  SimulationInput in;
  in.reference.assign(n, 0.0);
  in.noise = uniformWhiteNoise(n, spec.amplitude, spec.seed);
  return in;
}

SimulationResult run(const StudyResult& study, const ControllerResult& c, const SimulationInput& in) {
  requireOk(c);
  return simulateClosedLoop(c.controller, study.design.plant, study.design.samplingHz, in);
}

// RMS and max of |e_k| for k ≥ first (first < e.size()).
ErrorSummary summarise(const std::vector<double>& e, std::size_t first) {
  ErrorSummary s;
  double sum = 0.0;
  for (std::size_t k = first; k < e.size(); ++k) {
    sum += e[k] * e[k];
    s.max = std::max(s.max, std::abs(e[k]));
  }
  s.rms = std::sqrt(sum / static_cast<double>(e.size() - first));
  return s;
}

// The message of an outcome that gives no summary, if it is one.
std::optional<std::string> failure(const std::string& name, SimulationCase which, const RunOutcome& run) {
  if (run.result) {
    if (run.result->diverged) return divergedMessage(name, which, *run.result);
    return std::nullopt;
  }
  return name + ": " + (run.error.empty() ? std::string("the ") + toString(which) + " simulation did not run" : run.error);
}

}  // namespace

const char* toString(SimulationCase c) {
  switch (c) {
    case SimulationCase::Tracking:
      return "tracking";
    case SimulationCase::Noise:
      return "noise";
  }
  return "?";
}

SimulationCase parseSimulationCase(const std::string& name) {
  for (SimulationCase c : {SimulationCase::Tracking, SimulationCase::Noise})
    if (name == toString(c)) return c;
  throw InputError("case must be one of tracking, noise; got '" + name + "'");
}

SampledTrajectory trackingReference(const Design& design) {
  return triangleWave(design.scenario.trajectory, design.samplingHz, kTrackingSettle);
}

SimulationResult simulateTracking(const StudyResult& study, const ControllerResult& controller) {
  requireOk(controller);
  return run(study, controller, trackingInput(study.design));
}

SimulationResult simulateNoise(const StudyResult& study, const ControllerResult& controller) {
  requireOk(controller);
  return run(study, controller, noiseInput(study.design));
}

SimulationResult simulate(const StudyResult& study, const ControllerResult& controller, SimulationCase which) {
  return which == SimulationCase::Tracking ? simulateTracking(study, controller) : simulateNoise(study, controller);
}

ErrorSummary trackingError(const SimulationResult& result, std::size_t firstMoveEnd) {
  if (result.diverged) throw InputError("tracking error: the simulation diverged");
  if (firstMoveEnd >= result.e.size()) {
    throw InputError("tracking error: the first move ends at sample " + std::to_string(firstMoveEnd) +
                     " but the run has only " + std::to_string(result.e.size()) + " samples");
  }
  return summarise(result.e, firstMoveEnd);
}

ErrorSummary settledError(const SimulationResult& result, double window) {
  if (!std::isfinite(window) || window <= 0.0) {
    std::ostringstream msg;
    msg << "settled error window must be > 0 s, got " << window;
    throw InputError(msg.str());
  }
  if (result.diverged) throw InputError("settled error: the simulation diverged");
  if (result.e.empty() || result.t.size() != result.e.size())
    throw InputError("settled error: the run holds no recorded samples");
  const double from = result.t.back() - window;
  // The first sample at or after t_last − window (to within rounding of k/f_s).
  const double tolerance = 1e-9 * std::max(1.0, std::abs(result.t.back()));
  const auto it = std::lower_bound(result.t.begin(), result.t.end(), from - tolerance);
  return summarise(result.e, static_cast<std::size_t>(it - result.t.begin()));
}

bool TimeDomainInputs::builtFor(const Design& design) const {
  const ScenarioSpec& a = source.scenario;
  const ScenarioSpec& b = design.scenario;
  return source.plant == design.plant && source.samplingHz == design.samplingHz && a.trajectory == b.trajectory &&
         a.feedforward == b.feedforward && a.noise.amplitude == b.noise.amplitude && a.noise.seed == b.noise.seed &&
         a.noise.duration == b.noise.duration;
}

TimeDomainInputs timeDomainInputs(const Design& design) {
  TimeDomainInputs in;
  const SampledTrajectory ref = trackingReference(design);
  in.tracking.feedforward = feedforwardForce(ref, design.plant, design.scenario.feedforward);
  in.tracking.reference = ref.position;
  in.firstMoveEnd = ref.firstMoveEnd;
  in.noise = noiseInput(design);
  in.source = design;
  in.source.controllers.clear();
  return in;
}

SimulationResult simulate(const StudyResult& study, const ControllerResult& controller, SimulationCase which,
                          const TimeDomainInputs& inputs) {
  requireOk(controller);
  if (!inputs.builtFor(study.design))
    throw InputError("the simulation inputs were built for another stage, sampling rate or scenario");
  return run(study, controller, which == SimulationCase::Tracking ? inputs.tracking : inputs.noise);
}

RunOutcome trySimulate(const StudyResult& study, const ControllerResult& controller, SimulationCase which,
                       const TimeDomainInputs& inputs) {
  RunOutcome out;
  try {
    out.result = simulate(study, controller, which, inputs);
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

std::string divergedMessage(const std::string& controller, SimulationCase which, const SimulationResult& run) {
  std::ostringstream msg;
  msg << controller << ": the " << toString(which) << " simulation diverged at t = " << std::fixed
      << std::setprecision(4) << run.divergenceTime.value_or(0.0) << " s";
  return msg.str();
}

void summariseRuns(ControllerResult& c, const RunOutcome& tracking, const RunOutcome& noise, std::size_t firstMoveEnd,
                   double window) {
  c.tracking.reset();
  c.noise.reset();
  c.timeDomainError = failure(c.spec.name, SimulationCase::Tracking, tracking);
  if (!c.timeDomainError) c.timeDomainError = failure(c.spec.name, SimulationCase::Noise, noise);
  if (c.timeDomainError) return;
  try {
    c.tracking = trackingError(*tracking.result, firstMoveEnd);
    c.noise = settledError(*noise.result, window);
  } catch (const std::exception& e) {
    c.tracking.reset();
    c.noise.reset();
    c.timeDomainError = c.spec.name + ": " + e.what();
  }
}

void addTimeDomain(StudyResult& study) {
  const TimeDomainInputs inputs = timeDomainInputs(study.design);
  std::vector<ControllerResult*> todo;
  for (ControllerResult& c : study.controllers) {
    c.tracking.reset();
    c.noise.reset();
    c.timeDomainError.reset();
    if (c.ok()) todo.push_back(&c);
  }
  const auto fill = [&](ControllerResult& c) {
    const RunOutcome tracking = trySimulate(study, c, SimulationCase::Tracking, inputs);
    const bool tracked = tracking.result && !tracking.result->diverged;
    const RunOutcome noise = tracked ? trySimulate(study, c, SimulationCase::Noise, inputs) : RunOutcome{};
    summariseRuns(c, tracking, noise, inputs.firstMoveEnd, study.design.scenario.noise.window);
  };
  const auto work = [&](std::atomic<std::size_t>& next) {
    for (std::size_t i = next.fetch_add(1); i < todo.size(); i = next.fetch_add(1)) fill(*todo[i]);
  };
  std::atomic<std::size_t> next{0};
  const unsigned threads =
      static_cast<unsigned>(std::min<std::size_t>(std::max(1u, std::thread::hardware_concurrency()), todo.size()));
  if (threads <= 1) {
    work(next);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, std::ref(next));
  work(next);
  for (std::thread& t : pool) t.join();
}

IdentificationResult identify(const StudyResult& study, const ControllerResult& controller,
                              const IdentificationOptions& options) {
  requireOk(controller);
  return identifyClosedLoop(controller.controller, study.design.plant, study.design.samplingHz,
                            study.design.scenario.identification, options);
}

}  // namespace resetlab
