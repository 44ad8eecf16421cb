// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/live_result.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <iomanip>
#include <sstream>
#include <thread>
#include <vector>

#include "resetlab/time_domain.hpp"

namespace resetlab::ui {

namespace {

std::string divergedMessage(const std::string& name, const char* which, const SimulationResult& r) {
  std::ostringstream msg;
  msg << name << ": the " << which << " simulation diverged at t = " << std::fixed << std::setprecision(4)
      << r.divergenceTime.value_or(0.0) << " s";
  return msg.str();
}

// One run of one controller; the runs are independent, so they are spread over the threads.
struct Run {
  std::size_t controller = 0;
  bool tracking = true;
  std::optional<SimulationResult> result;
  std::optional<std::string> error;
};

void simulate(const StudyResult& study, const TimeDomainInputs& inputs, Run& run) {
  const ControllerResult& c = study.controllers[run.controller];
  try {
    run.result = resetlab::simulate(study, c, run.tracking ? SimulationCase::Tracking : SimulationCase::Noise, inputs);
  } catch (const std::exception& e) {
    run.error = c.spec.name + ": " + e.what();
  }
}

// resetlab::addTimeDomain's rules: a diverged tracking run is reported first, then a diverged
// noise run; only when both ran to the end are the summaries filled.
void summarise(ControllerResult& c, const Run& tracking, const Run& noise, std::size_t firstMoveEnd, double window) {
  c.tracking.reset();
  c.noise.reset();
  for (const Run* run : {&tracking, &noise}) {
    if (run->error) {
      c.timeDomainError = run->error;
      return;
    }
    if (run->result->diverged) {
      c.timeDomainError = divergedMessage(c.spec.name, run->tracking ? "tracking" : "noise", *run->result);
      return;
    }
  }
  try {
    c.tracking = trackingError(*tracking.result, firstMoveEnd);
    c.noise = settledError(*noise.result, window);
  } catch (const std::exception& e) {
    c.tracking.reset();
    c.noise.reset();
    c.timeDomainError = c.spec.name + ": " + e.what();
  }
}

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

// Copies the runs and summaries of the same controller in `previous`; false if it has none.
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
    runs.push_back(Run{i, true, std::nullopt, std::nullopt});
    runs.push_back(Run{i, false, std::nullopt, std::nullopt});
  }
  // The noise runs are the longest: start them first so the threads finish together.
  std::stable_partition(runs.begin(), runs.end(), [](const Run& r) { return !r.tracking; });
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t k = next.fetch_add(1); k < runs.size() && !cancelled(); k = next.fetch_add(1))
      simulate(study, inputs, runs[k]);
  };
  const unsigned threads = static_cast<unsigned>(
      std::min<std::size_t>(std::max(1u, std::thread::hardware_concurrency()), runs.size()));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (cancelled()) return nullptr;

  const double window = design.scenario.noise.window;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Run& run = runs[k];
    if (!run.tracking) continue;
    const Run* noise = nullptr;
    for (const Run& other : runs)
      if (!other.tracking && other.controller == run.controller) noise = &other;
    ControllerResult& c = study.controllers[run.controller];
    summarise(c, run, *noise, inputs.firstMoveEnd, window);
    if (c.timeDomainError) continue;
    result->figures.tracking[c.spec.name] = std::move(*runs[k].result);
    for (Run& other : runs)
      if (!other.tracking && other.controller == run.controller) result->figures.noise[c.spec.name] = std::move(*other.result);
  }
  result->computeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace resetlab::ui
