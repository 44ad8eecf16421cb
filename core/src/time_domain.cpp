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

SimulationResult run(const StudyResult& study, const ControllerResult& c, const SimulationInput& in,
                     const SimulationOptions& options = {}) {
  requireOk(c);
  return simulateClosedLoop(c.controller, study.design.plant, study.design.samplingHz, in, options);
}

// RMS and max of |r_k − y_k| for k ≥ first (first < y.size()); r empty means r = 0.
ErrorSummary summarise(const std::vector<double>& r, const std::vector<double>& y, std::size_t first) {
  ErrorSummary s;
  double sum = 0.0;
  for (std::size_t k = first; k < y.size(); ++k) {
    const double e = (r.empty() ? 0.0 : r[k]) - y[k];
    sum += e * e;
    s.max = std::max(s.max, std::abs(e));
  }
  s.rms = std::sqrt(sum / static_cast<double>(y.size() - first));
  return s;
}

// The first sample of the last `window` seconds of n samples at f_s: t_k ≥ t_{n−1} − window.
std::size_t windowStart(std::size_t n, double samplingHz, double window) {
  const double last = static_cast<double>(n - 1);
  const double first = std::ceil(last - window * samplingHz - 1e-9 * std::max(1.0, last));
  return first <= 0.0 ? 0 : static_cast<std::size_t>(first);
}

std::string divergedMessage(const std::string& name, const char* which, const SimulationResult& r) {
  std::ostringstream msg;
  msg << name << ": the " << which << " simulation diverged at t = " << std::fixed << std::setprecision(4)
      << r.divergenceTime.value_or(0.0) << " s";
  return msg.str();
}

// Only y is recorded: the metrics need r − y, and the reference is at hand.
void fill(const StudyResult& study, ControllerResult& c, const SimulationInput& tracking, const SimulationInput& noise,
          std::size_t firstMoveEnd) {
  SimulationOptions yOnly;
  yOnly.record = false;
  try {
    const SimulationResult t = run(study, c, tracking, yOnly);
    if (t.diverged) {
      c.timeDomainError = divergedMessage(c.spec.name, "tracking", t);
      return;
    }
    const SimulationResult n = run(study, c, noise, yOnly);
    if (n.diverged) {
      c.timeDomainError = divergedMessage(c.spec.name, "noise", n);
      return;
    }
    if (firstMoveEnd >= t.y.size()) throw InputError("the tracking reference ends with its first move");
    c.tracking = summarise(tracking.reference, t.y, firstMoveEnd);
    c.noise = summarise(noise.reference, n.y,
                        windowStart(n.y.size(), study.design.samplingHz, study.design.scenario.noise.window));
  } catch (const std::exception& e) {
    c.tracking.reset();
    c.noise.reset();
    c.timeDomainError = c.spec.name + ": " + e.what();
  }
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
  return summarise({}, result.e, firstMoveEnd);  // |0 − e| = |e|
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
  return summarise({}, result.e, static_cast<std::size_t>(it - result.t.begin()));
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

void addTimeDomain(StudyResult& study) {
  const TimeDomainInputs inputs = timeDomainInputs(study.design);
  const SimulationInput& tracking = inputs.tracking;
  const SimulationInput& noise = inputs.noise;

  std::vector<ControllerResult*> todo;
  for (ControllerResult& c : study.controllers) {
    c.tracking.reset();
    c.noise.reset();
    c.timeDomainError.reset();
    if (c.ok()) todo.push_back(&c);
  }
  const auto work = [&](std::atomic<std::size_t>& next) {
    for (std::size_t i = next.fetch_add(1); i < todo.size(); i = next.fetch_add(1))
      fill(study, *todo[i], tracking, noise, inputs.firstMoveEnd);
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
