// SPDX-License-Identifier: GPL-3.0-or-later
/// @file time_domain.cpp
/// The paper's tracking and precision experiments (DESIGN §3.8–3.10, §4) and their summaries.
#include "resetlab/simulation/time_domain.hpp"

#include <algorithm>
#include <cmath>

#include "resetlab/base/errors.hpp"
#include "resetlab/simulation/feedforward.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/simulation/measurement_noise.hpp"
#include "resetlab/simulation/trajectory.hpp"

namespace resetlab {

namespace {

SimulationInput noiseInput(const Design& design) {
  const NoiseSpec& spec = design.scenario.noise;
  if (!std::isfinite(spec.duration) || spec.duration <= 0.0)
    throw InputError("scenario.noise.duration_s must be > 0, got " + formatNumber(spec.duration));
  const double samples = std::round(spec.duration * design.samplingHz) + 1.0;
  if (!(samples <= 5.0e7)) {
    throw InputError("the noise run would need " + formatNumber(samples) +
                     " samples; at most 50000000 are supported: shorten scenario.noise.duration_s");
  }
  const auto n = static_cast<std::size_t>(samples);
  SimulationInput in;
  in.reference.assign(n, 0.0);
  in.noise = uniformWhiteNoise(n, spec.amplitude, spec.seed);
  return in;
}

// RMS and max of |e_k| for first ≤ k ≤ last (last < e.size()).
ErrorSummary summarise(const std::vector<double>& e, std::size_t first, std::size_t last) {
  ErrorSummary s;
  double sum = 0.0;
  for (std::size_t k = first; k <= last; ++k) {
    sum += e[k] * e[k];
    s.max = std::max(s.max, std::abs(e[k]));
  }
  s.rms = std::sqrt(sum / static_cast<double>(last - first + 1));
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

bool TimeDomainInputs::builtFor(const Design& design, const SimulatedStage& simulated) const {
  const ScenarioSpec& a = source.scenario;
  const ScenarioSpec& b = design.scenario;
  return stage == simulated && source.samplingHz == design.samplingHz && a.trajectory == b.trajectory &&
         a.feedforward == b.feedforward && a.noise.amplitude == b.noise.amplitude && a.noise.seed == b.noise.seed &&
         a.noise.duration == b.noise.duration && a.rig == b.rig;
}

TimeDomainInputs timeDomainInputs(const Design& design, const SimulatedStage& stage) {
  TimeDomainInputs in;
  in.stage = stage;
  const SampledTrajectory ref = triangleWave(design.scenario.trajectory, design.samplingHz);
  in.tracking.feedforward = feedforwardForce(ref, stage.model, design.scenario.feedforward);
  in.tracking.reference = ref.position;
  in.firstMoveEnd = ref.firstMoveEnd;
  in.lastMoveEnd = ref.lastMoveEnd;
  in.moveStarts = ref.moveStarts;
  in.moveEnds = ref.moveEnds;
  in.noise = noiseInput(design);
  in.source = design;
  in.source.controllers.clear();
  return in;
}

SimulationResult simulate(const Controller& controller, const Design& design, SimulationCase which,
                          const TimeDomainInputs& inputs) {
  if (!inputs.builtFor(design, inputs.stage))
    throw InputError("the simulation inputs were built for another sampling rate or scenario");
  SimulationOptions options;
  options.plantDelay = inputs.stage.delay;
  options.rig = design.scenario.rig;
  return simulateClosedLoop(controller, inputs.stage.dynamics(), design.samplingHz,
                            which == SimulationCase::Tracking ? inputs.tracking : inputs.noise, options);
}

RunOutcome trySimulate(const Controller& controller, const Design& design, SimulationCase which,
                       const TimeDomainInputs& inputs) {
  RunOutcome out;
  try {
    out.result = simulate(controller, design, which, inputs);
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

ErrorSummary trackingError(const SimulationResult& result, std::size_t first, std::size_t last) {
  if (result.diverged) throw InputError("tracking error: the simulation diverged");
  if (last < first)
    throw InputError("tracking error: the window ends at sample " + std::to_string(last) + " before it starts at " +
                     std::to_string(first));
  if (last >= result.e.size()) {
    throw InputError("tracking error: the window ends at sample " + std::to_string(last) + " but the run has only " +
                     std::to_string(result.e.size()) + " samples");
  }
  return summarise(result.e, first, last);
}

ErrorSummary trackingError(const SimulationResult& result, const TimeDomainInputs& inputs) {
  return trackingError(result, inputs.firstMoveEnd, inputs.lastMoveEnd);
}

ErrorSummary settledError(const SimulationResult& result, double window) {
  if (!std::isfinite(window) || window <= 0.0)
    throw InputError("settled error window must be > 0 s, got " + formatNumber(window));
  if (result.diverged) throw InputError("settled error: the simulation diverged");
  if (result.e.empty() || result.t.size() != result.e.size())
    throw InputError("settled error: the run holds no recorded samples");
  const double from = result.t.back() - window;
  // The first sample at or after t_last − window (to within rounding of k/f_s).
  const double tolerance = 1e-9 * std::max(1.0, std::abs(result.t.back()));
  const auto it = std::lower_bound(result.t.begin(), result.t.end(), from - tolerance);
  return summarise(result.e, static_cast<std::size_t>(it - result.t.begin()), result.e.size() - 1);
}

std::string divergedMessage(const std::string& controller, SimulationCase which, const SimulationResult& run) {
  return controller + ": the " + toString(which) + " simulation diverged at t = " +
         formatFixed(run.divergenceTime.value_or(0.0), 4) + " s";
}

RunSummaries summariseRuns(const std::string& name, const RunOutcome& tracking, const RunOutcome& noise,
                           const TimeDomainInputs& inputs, double window) {
  RunSummaries s;
  s.error = failure(name, SimulationCase::Tracking, tracking);
  if (!s.error) s.error = failure(name, SimulationCase::Noise, noise);
  if (s.error) return s;
  try {
    s.tracking = trackingError(*tracking.result, inputs);
    s.noise = settledError(*noise.result, window);
  } catch (const std::exception& e) {
    s.tracking.reset();
    s.noise.reset();
    s.error = name + ": " + e.what();
  }
  return s;
}

}  // namespace resetlab
