// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/live_result.hpp"

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

#include "resetlab/time_domain.hpp"

namespace resetlab::ui {

namespace {

// One run of one controller; the runs are independent, so they are spread over the threads.
struct Run {
  std::size_t controller = 0;
  SimulationCase which = SimulationCase::Tracking;
  RunOutcome outcome;
};

bool sameTunedController(const ControllerResult& a, const ControllerResult& b) {
  if (!a.ok() || !b.ok() || a.spec.kind != b.spec.kind) return false;
  if (a.pid && b.pid) {
    const PidParameters& p = *a.pid;
    const PidParameters& q = *b.pid;
    return p.kp == q.kp && p.integratorCorner == q.integratorCorner && p.derivativeCorner == q.derivativeCorner &&
           p.tamingCorner == q.tamingCorner && p.lowPassCorner == q.lowPassCorner;
  }
  if (a.resetPid && b.resetPid) {
    const ResetPidParameters& p = *a.resetPid;
    const ResetPidParameters& q = *b.resetPid;
    return p.kp == q.kp && p.integratorCorner == q.integratorCorner && p.derivativeCorner == q.derivativeCorner &&
           p.lowPassCorner == q.lowPassCorner && p.alpha == q.alpha && p.gamma == q.gamma;
  }
  return false;
}

// Shares the runs and copies the summaries of the same controller in `previous`; false if it has none.
bool reuse(const LiveResult& previous, ControllerResult& c, LiveResult& into) {
  const ControllerResult* old = previous.study.find(c.spec.name);
  if (!old || !sameTunedController(*old, c)) return false;
  const auto tracking = previous.figures.tracking.find(c.spec.name);
  const auto noise = previous.figures.noise.find(c.spec.name);
  if (old->timeDomainError) {
    c.timeDomainError = old->timeDomainError;
    return true;
  }
  if (tracking == previous.figures.tracking.end() || noise == previous.figures.noise.end()) return false;
  c.tracking = old->tracking;
  c.noise = old->noise;
  into.figures.tracking[c.spec.name] = tracking->second;
  into.figures.noise[c.spec.name] = noise->second;
  return true;
}

unsigned hardwareThreads() {
  static const unsigned n = std::max(1u, std::thread::hardware_concurrency());  // reads sysfs: once
  return n;
}

}  // namespace

std::shared_ptr<LiveResult> computeFast(const Design& design, const std::atomic<bool>* cancel,
                                        const LiveResult* previous) {
  const auto start = std::chrono::steady_clock::now();
  auto result = std::make_shared<LiveResult>();
  const auto cancelled = [cancel] { return cancel && cancel->load(std::memory_order_relaxed); };
  if (previous && previous->error) previous = nullptr;
  try {
    result->study = previous ? tuneAndAnalyse(design, previous->study) : tuneAndAnalyse(design);
  } catch (const std::exception& e) {
    result->error = e.what();
    result->study = StudyResult{};
    result->study.design = design;
    return result;
  }
  if (cancelled()) return nullptr;

  if (previous && previous->inputs && previous->inputs->builtFor(design)) {
    result->inputs = previous->inputs;
  } else {
    try {
      result->inputs = std::make_shared<const TimeDomainInputs>(timeDomainInputs(design));
    } catch (const std::exception& e) {
      for (ControllerResult& c : result->study.controllers)
        if (c.ok()) c.timeDomainError = c.spec.name + ": " + e.what();
      return result;
    }
  }
  const TimeDomainInputs& inputs = *result->inputs;
  result->figures.firstMoveEnd = inputs.firstMoveEnd;

  StudyResult& study = result->study;
  // The runs of a controller are a function of its tuning, the inputs, and f_s and the noise
  // window for the summaries.
  if (previous && (previous->inputs != result->inputs || previous->study.design.scenario.noise.window !=
                                                              design.scenario.noise.window))
    previous = nullptr;
  std::vector<Run> runs;
  for (std::size_t i = 0; i < study.controllers.size(); ++i) {
    if (!study.controllers[i].ok()) continue;
    if (previous && reuse(*previous, study.controllers[i], *result)) continue;
    runs.push_back(Run{i, SimulationCase::Tracking, {}});
    runs.push_back(Run{i, SimulationCase::Noise, {}});
  }
  // The noise runs are the longest: start them first so the threads finish together.
  std::stable_partition(runs.begin(), runs.end(), [](const Run& r) { return r.which == SimulationCase::Noise; });
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t k = next.fetch_add(1); k < runs.size() && !cancelled(); k = next.fetch_add(1))
      runs[k].outcome = trySimulate(study, study.controllers[runs[k].controller], runs[k].which, inputs);
  };
  const auto threads = static_cast<unsigned>(std::min<std::size_t>(hardwareThreads(), runs.size()));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (cancelled()) return nullptr;

  const double window = design.scenario.noise.window;
  for (Run& tracking : runs) {
    if (tracking.which != SimulationCase::Tracking) continue;
    Run& noise = *std::find_if(runs.begin(), runs.end(), [&](const Run& r) {
      return r.which == SimulationCase::Noise && r.controller == tracking.controller;
    });
    ControllerResult& c = study.controllers[tracking.controller];
    summariseRuns(c, tracking.outcome, noise.outcome, inputs.firstMoveEnd, window);
    if (c.timeDomainError) continue;
    result->figures.tracking[c.spec.name] = std::make_shared<const SimulationResult>(std::move(*tracking.outcome.result));
    result->figures.noise[c.spec.name] = std::make_shared<const SimulationResult>(std::move(*noise.outcome.result));
  }
  result->computeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace resetlab::ui
