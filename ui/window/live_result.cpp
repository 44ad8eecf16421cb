// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/live_result.hpp"

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

#include "figures/figure_curves.hpp"
#include "resetlab/time_domain.hpp"

namespace resetlab::ui {

namespace {

// One job for one controller: a run and the points of its curves, or the points of its frequency
// responses. The jobs are independent, so they are spread over the threads.
struct Job {
  enum class What { NoiseRun, FrequencyCurves, TrackingRun };
  std::size_t controller = 0;
  What what = What::TrackingRun;
  RunOutcome outcome;
  ControllerCurves points;

  void run(const StudyResult& study, const TimeDomainInputs& inputs) {
    const ControllerResult& c = study.controllers[controller];
    if (what == What::FrequencyCurves) {
      points = frequencyCurves(study, c);
      return;
    }
    const bool tracking = what == What::TrackingRun;
    outcome = trySimulate(study, c, tracking ? SimulationCase::Tracking : SimulationCase::Noise, inputs);
    if (!outcome.result || outcome.result->diverged) return;
    if (tracking) addTrackingCurves(points, *outcome.result);
    else addNoiseCurves(points, *outcome.result);
  }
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

// Shares the runs and figure points and copies the summaries of the same controller in `previous`;
// false if it has none.
bool reuse(const LiveResult& previous, ControllerResult& c, LiveResult& into) {
  const ControllerResult* old = previous.study.find(c.spec.name);
  if (!old || !sameTunedController(*old, c)) return false;
  const auto tracking = previous.figures.tracking.find(c.spec.name);
  const auto noise = previous.figures.noise.find(c.spec.name);
  if (old->timeDomainError) {
    c.timeDomainError = old->timeDomainError;
  } else {
    if (tracking == previous.figures.tracking.end() || noise == previous.figures.noise.end()) return false;
    c.tracking = old->tracking;
    c.noise = old->noise;
    into.figures.tracking[c.spec.name] = tracking->second;
    into.figures.noise[c.spec.name] = noise->second;
  }
  if (const auto curves = previous.figures.curves.find(c.spec.name); curves != previous.figures.curves.end())
    into.figures.curves[c.spec.name] = curves->second;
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
  // The jobs of the controllers an edit changed; the others keep their runs and points.
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < study.controllers.size(); ++i) {
    if (!study.controllers[i].ok()) continue;
    if (previous && reuse(*previous, study.controllers[i], *result)) continue;
    for (Job::What what : {Job::What::NoiseRun, Job::What::FrequencyCurves, Job::What::TrackingRun})
      jobs.push_back(Job{i, what, {}, {}});
  }
  // The longest first (noise runs, then the curves), so that the threads finish together.
  std::stable_sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) { return a.what < b.what; });
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t k = next.fetch_add(1); k < jobs.size() && !cancelled(); k = next.fetch_add(1))
      jobs[k].run(study, inputs);
  };
  const auto threads = static_cast<unsigned>(std::min<std::size_t>(hardwareThreads(), jobs.size()));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (cancelled()) return nullptr;

  const double window = design.scenario.noise.window;
  for (Job& curves : jobs) {
    if (curves.what != Job::What::FrequencyCurves) continue;
    const auto jobOf = [&](Job::What what) -> Job& {
      return *std::find_if(jobs.begin(), jobs.end(), [&](const Job& j) { return j.what == what && j.controller == curves.controller; });
    };
    Job& tracking = jobOf(Job::What::TrackingRun);
    Job& noise = jobOf(Job::What::NoiseRun);
    ControllerResult& c = study.controllers[curves.controller];
    summariseRuns(c, tracking.outcome, noise.outcome, inputs.firstMoveEnd, window);
    // The figures draw the runs of a controller whose runs both finished, else only its responses.
    auto points = std::make_shared<ControllerCurves>(std::move(curves.points));
    if (!c.timeDomainError) {
      result->figures.tracking[c.spec.name] = std::make_shared<const SimulationResult>(std::move(*tracking.outcome.result));
      result->figures.noise[c.spec.name] = std::make_shared<const SimulationResult>(std::move(*noise.outcome.result));
      points->referenceNm = std::move(tracking.points.referenceNm);
      points->trackingErrorNm = std::move(tracking.points.trackingErrorNm);
      points->noiseErrorNm = std::move(noise.points.noiseErrorNm);
      points->noisePeakNm = noise.points.noisePeakNm;
    }
    result->figures.curves[c.spec.name] = std::move(points);
  }
  result->computeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace resetlab::ui
