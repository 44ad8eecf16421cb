// SPDX-License-Identifier: GPL-3.0-or-later
/// @file design_landscape.cpp
/// Phase margin and RMS tracking error of a Reset PID over a (γ, α) grid, swept in parallel.
#include "resetlab/design_landscape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <list>
#include <mutex>
#include <sstream>
#include <thread>
#include <utility>

#include "resetlab/design_io.hpp"
#include "resetlab/errors.hpp"
#include "resetlab/feedforward.hpp"
#include "resetlab/simulation.hpp"
#include "resetlab/time_domain.hpp"
#include "resetlab/tuning.hpp"

namespace resetlab {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The landscape needs the crossover and its phase, not a fine plot: a coarser grid than the
// study's (crossings are refined by bisection either way).
constexpr int kLandscapeGridPoints = 1500;

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

void validateGrid(const LandscapeGridSpec& g) {
  auto fail = [](const std::string& what) { throw InputError("landscape grid: " + what); };
  if (g.gammaPoints < 2) fail("gamma points must be ≥ 2, got " + std::to_string(g.gammaPoints));
  if (g.alphaPoints < 2) fail("alpha points must be ≥ 2, got " + std::to_string(g.alphaPoints));
  if (g.gammaPoints > 1000 || g.alphaPoints > 1000) fail("at most 1000 points per axis");
  if (!(g.gammaMin > -1.0 && g.gammaMax <= 1.0 && g.gammaMin < g.gammaMax))
    fail("gamma range must satisfy −1 < min < max ≤ 1, got [" + number(g.gammaMin) + ", " + number(g.gammaMax) + "]");
  if (!(g.alphaMin > 0.0 && g.alphaMin < g.alphaMax && std::isfinite(g.alphaMax)))
    fail("alpha range must satisfy 0 < min < max, got [" + number(g.alphaMin) + ", " + number(g.alphaMax) + "]");
}

// What every point shares: the plant, the tuning rule and the tracking input.
struct SweepContext {
  const StudyResult* study = nullptr;
  const ControllerSpec* spec = nullptr;
  const Controller* reference = nullptr;  // for GainRule::MatchHighFrequencyGain
  double crossover = 0.0;
  MetricProbes probes;
  bool tracking = false;
  SimulationInput input;
  std::size_t firstMoveEnd = 0;
};

struct PointResult {
  double phaseMarginDeg = kNaN;
  double trackingRms = kNaN;
};

PointResult computePoint(const SweepContext& ctx, double gamma, double alpha) {
  PointResult out;
  const Design& design = ctx.study->design;
  const TransferFunction& plant = ctx.study->plant;
  ResetPidParameters p;
  try {
    p = tuneResetPid(plant, ctx.crossover, ctx.spec->phaseMarginDeg, gamma, alpha, ctx.spec->ratios).parameters;
    if (ctx.reference) p = matchHighFrequencyGain(p, *ctx.reference, ctx.probes.highFrequency);
  } catch (const std::exception&) {
    return out;
  }
  if (!std::isfinite(p.kp) || p.kp <= 0.0) return out;
  const Controller c = makeResetPid(p);
  const LoopMetrics m = loopMetrics([&](double w) { return controllerResponse(c, w) * plant.at(w); },
                                    [&](double w) { return controllerResponse(c, w); }, ctx.probes);
  if (m.phaseMarginDeg && std::isfinite(*m.phaseMarginDeg)) out.phaseMarginDeg = *m.phaseMarginDeg;
  if (!ctx.tracking) return out;
  try {
    SimulationOptions opts;
    opts.record = false;
    const SimulationResult r = simulateClosedLoop(c, design.plant, design.samplingHz, ctx.input, opts);
    const std::vector<double>& ref = ctx.input.reference;
    if (r.diverged || r.y.size() != ref.size() || ctx.firstMoveEnd >= ref.size()) return out;
    double sum = 0.0;
    for (std::size_t k = ctx.firstMoveEnd; k < ref.size(); ++k) {
      const double e = ref[k] - r.y[k];
      sum += e * e;
    }
    const double rms = std::sqrt(sum / static_cast<double>(ref.size() - ctx.firstMoveEnd));
    if (std::isfinite(rms)) out.trackingRms = rms;
  } catch (const std::exception&) {
  }
  return out;
}

}  // namespace

std::vector<double> landscapeAxis(double min, double max, int points) {
  std::vector<double> v(static_cast<std::size_t>(std::max(points, 0)));
  for (int i = 0; i < points; ++i) {
    const double t = points > 1 ? static_cast<double>(i) / (points - 1) : 0.0;
    v[static_cast<std::size_t>(i)] = i == points - 1 ? max : min + t * (max - min);
  }
  return v;
}

DesignLandscape computeDesignLandscape(const StudyResult& study, const std::string& controllerName,
                                       const LandscapeGridSpec& grid, const LandscapeOptions& options) {
  validateGrid(grid);
  const ControllerResult* target = study.find(controllerName);
  if (!target) throw InputError("landscape: the design has no controller named '" + controllerName + "'");
  if (target->spec.kind != ControllerKind::ResetPid)
    throw InputError("landscape: controller '" + controllerName + "' is not a Reset PID (it has no γ or α)");
  if (!target->ok()) throw DesignError(*target->error);

  SweepContext ctx;
  ctx.study = &study;
  ctx.spec = &target->spec;
  ctx.crossover = target->crossover;
  ctx.probes = probesOf(study.design);
  ctx.probes.gridPoints = kLandscapeGridPoints;
  if (target->spec.gainRule == GainRule::MatchHighFrequencyGain) {
    const ControllerResult* ref = study.find(target->spec.reference);
    if (!ref || !ref->ok())
      throw DesignError(controllerName + ": its reference controller '" + target->spec.reference +
                        "' could not be computed");
    ctx.reference = &ref->controller;
  }
  ctx.tracking = options.tracking;
  if (ctx.tracking) {
    const SampledTrajectory ref = trackingReference(study.design);
    ctx.input.feedforward = feedforwardForce(ref, study.design.plant, study.design.scenario.feedforward);
    ctx.input.reference = ref.position;
    ctx.firstMoveEnd = ref.firstMoveEnd;
  }

  DesignLandscape out;
  out.controller = controllerName;
  out.crossover = target->crossover;
  out.gamma = landscapeAxis(grid.gammaMin, grid.gammaMax, grid.gammaPoints);
  out.alpha = landscapeAxis(grid.alphaMin, grid.alphaMax, grid.alphaPoints);
  out.designGamma = target->resetPid ? target->resetPid->gamma : 0.0;
  out.designAlpha = target->resetPid ? target->resetPid->alpha : target->spec.alpha;
  const std::size_t total = out.gamma.size() * out.alpha.size();
  out.phaseMarginDeg.assign(total, kNaN);
  if (ctx.tracking) out.trackingRms.assign(total, kNaN);

  std::atomic<std::size_t> next{0};
  std::atomic<bool> stopped{false};
  std::size_t finished = 0;
  std::mutex progressMutex;
  auto worker = [&] {
    for (;;) {
      if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
        stopped = true;
        return;
      }
      const std::size_t i = next.fetch_add(1);
      if (i >= total) return;
      const std::size_t ig = i % out.gamma.size();
      const std::size_t ia = i / out.gamma.size();
      const PointResult r = computePoint(ctx, out.gamma[ig], out.alpha[ia]);
      out.phaseMarginDeg[i] = r.phaseMarginDeg;
      if (ctx.tracking) out.trackingRms[i] = r.trackingRms;
      std::lock_guard<std::mutex> lock(progressMutex);
      ++finished;
      if (options.progress) options.progress(finished, total);
    }
  };
  unsigned threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, total));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  out.cancelled = stopped.load();
  return out;
}

std::string landscapeCacheKey(const Design& design, const std::string& controllerName,
                              const LandscapeGridSpec& grid, bool tracking) {
  std::ostringstream key;
  key << serializeDesign(design) << '\n'
      << controllerName << '\n'
      << number(grid.gammaMin) << ' ' << number(grid.gammaMax) << ' ' << grid.gammaPoints << ' '
      << number(grid.alphaMin) << ' ' << number(grid.alphaMax) << ' ' << grid.alphaPoints << ' '
      << (tracking ? "tracking" : "pm");
  return key.str();
}

namespace {

struct LandscapeCache {
  std::mutex mutex;
  std::list<std::pair<std::string, std::shared_ptr<const DesignLandscape>>> entries;  // most recent first
};

LandscapeCache& cache() {
  static LandscapeCache instance;
  return instance;
}

}  // namespace

std::shared_ptr<const DesignLandscape> cachedDesignLandscape(const StudyResult& study,
                                                             const std::string& controllerName,
                                                             const LandscapeGridSpec& grid,
                                                             const LandscapeOptions& options) {
  const std::string key = landscapeCacheKey(study.design, controllerName, grid, options.tracking);
  LandscapeCache& c = cache();
  {
    std::lock_guard<std::mutex> lock(c.mutex);
    for (auto it = c.entries.begin(); it != c.entries.end(); ++it) {
      if (it->first == key) {
        c.entries.splice(c.entries.begin(), c.entries, it);
        return c.entries.front().second;
      }
    }
  }
  auto result = std::make_shared<const DesignLandscape>(computeDesignLandscape(study, controllerName, grid, options));
  if (result->cancelled) return result;
  std::lock_guard<std::mutex> lock(c.mutex);
  c.entries.remove_if([&](const auto& e) { return e.first == key; });
  c.entries.emplace_front(key, result);
  while (c.entries.size() > kLandscapeCacheCapacity) c.entries.pop_back();
  return result;
}

void clearDesignLandscapeCache() {
  LandscapeCache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  c.entries.clear();
}

std::size_t designLandscapeCacheSize() {
  LandscapeCache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  return c.entries.size();
}

}  // namespace resetlab
