// SPDX-License-Identifier: GPL-3.0-or-later
/// @file design_landscape.cpp
/// Phase margin and RMS tracking error of a Reset PID over a (γ, α) grid, swept in parallel.
#include "resetlab/study/design_landscape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/simulation/time_domain.hpp"
#include "resetlab/structures/structure_registry.hpp"

namespace resetlab {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void validateGrid(const LandscapeGridSpec& g) {
  auto fail = [](const std::string& what) { throw InputError("landscape grid: " + what); };
  if (g.gammaPoints < 2) fail("gamma points must be ≥ 2, got " + std::to_string(g.gammaPoints));
  if (g.alphaPoints < 2) fail("alpha points must be ≥ 2, got " + std::to_string(g.alphaPoints));
  if (g.gammaPoints > 1000 || g.alphaPoints > 1000) fail("at most 1000 points per axis");
  if (!(g.gammaMin > -1.0 && g.gammaMax <= 1.0 && g.gammaMin < g.gammaMax))
    fail("gamma range must satisfy −1 < min < max ≤ 1, got [" + formatNumber(g.gammaMin, 17) + ", " +
         formatNumber(g.gammaMax, 17) + "]");
  if (!(g.alphaMin > 0.0 && g.alphaMin < g.alphaMax && std::isfinite(g.alphaMax)))
    fail("alpha range must satisfy 0 < min < max, got [" + formatNumber(g.alphaMin, 17) + ", " +
         formatNumber(g.alphaMax, 17) + "]");
}

// What every point shares: the plant, the tuning rule and the tracking inputs.
struct SweepContext {
  const StudyResult* study = nullptr;
  const ControllerSpec* spec = nullptr;
  const Controller* reference = nullptr;      // the tuned controller the rule refers to, if any
  const TimeDomainInputs* tracking = nullptr;  // null: phase margin only
  double crossover = 0.0;
  MetricProbes probes;
};

struct PointResult {
  double phaseMarginDeg = kNaN;
  double trackingRms = kNaN;
};

PointResult computePoint(const SweepContext& ctx, double gamma, double alpha) {
  PointResult out;
  const PlantResponse& plant = ctx.study->plant;
  ControllerSpec spec = *ctx.spec;
  spec.parameters.set("gamma", gamma);
  spec.parameters.set("alpha", alpha);
  const TuningContext tuning{plant, ctx.probes.highFrequency, [&ctx](const std::string&) { return ctx.reference; }};
  TunedController t;
  try {
    t = structureOf(spec).tune(spec, tuning);
  } catch (const std::exception&) {
    return out;
  }
  if (!std::isfinite(t.kp) || t.kp <= 0.0) return out;
  const Controller& c = t.controller;
  const LoopMetrics m = loopMetrics([&](double w) { return controllerResponse(c, w) * plant.at(w); },
                                    [&](double w) { return controllerResponse(c, w); }, ctx.probes);
  if (m.phaseMarginDeg && std::isfinite(*m.phaseMarginDeg)) out.phaseMarginDeg = *m.phaseMarginDeg;
  if (!ctx.tracking) return out;
  const RunOutcome run = trySimulate(c, ctx.study->design, SimulationCase::Tracking, *ctx.tracking);
  if (!run.result || run.result->diverged) return out;
  try {
    const double rms = trackingError(*run.result, *ctx.tracking).rms;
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

bool hasLandscape(const ControllerSpec& spec) {
  const Structure* s = findStructure(spec.kind);
  return s && s->info().hasLandscape;
}

DesignLandscape computeDesignLandscape(const StudyResult& study, const std::string& controllerName,
                                       const LandscapeGridSpec& grid, const LandscapeOptions& options) {
  validateGrid(grid);
  const ControllerResult* target = study.find(controllerName);
  if (!target) throw InputError("landscape: the design has no controller named '" + controllerName + "'");
  if (!hasLandscape(target->spec))
    throw InputError("landscape: controller '" + controllerName + "' is a " + structureOf(target->spec).info().name +
                     ", which has no (γ, α) landscape (a Reset PID has one)");
  if (!target->ok()) throw DesignError(*target->error);

  SweepContext ctx;
  ctx.study = &study;
  ctx.spec = &target->spec;
  ctx.crossover = target->crossover;
  ctx.probes = probesOf(study.design, study.plant);
  if (const std::string reference = structureOf(target->spec).reference(target->spec); !reference.empty()) {
    const ControllerResult* ref = study.find(reference);
    if (!ref || !ref->ok())
      throw DesignError(controllerName + ": its reference controller '" + reference + "' could not be computed");
    ctx.reference = &ref->controller;
  }
  if (options.tracking) {
    if (!study.inputs)
      throw DesignError("landscape: the tracking runs need the time-domain inputs" +
                        (study.inputsError ? ", which could not be built: " + *study.inputsError : std::string()));
    ctx.tracking = study.inputs.get();
  }

  DesignLandscape out;
  out.controller = controllerName;
  out.crossover = target->crossover;
  out.gamma = landscapeAxis(grid.gammaMin, grid.gammaMax, grid.gammaPoints);
  out.alpha = landscapeAxis(grid.alphaMin, grid.alphaMax, grid.alphaPoints);
  out.designGamma = target->gamma.value_or(0.0);
  out.designAlpha = target->spec.parameters.number("alpha", 0.0);
  const std::size_t total = out.gamma.size() * out.alpha.size();
  out.phaseMarginDeg.assign(total, kNaN);
  if (ctx.tracking) out.trackingRms.assign(total, kNaN);

  std::size_t finished = 0;
  std::mutex progressMutex;
  parallelFor(
      total,
      [&](std::size_t i) {
        const PointResult r = computePoint(ctx, out.gamma[i % out.gamma.size()], out.alpha[i / out.gamma.size()]);
        out.phaseMarginDeg[i] = r.phaseMarginDeg;
        if (ctx.tracking) out.trackingRms[i] = r.trackingRms;
        const std::lock_guard<std::mutex> lock(progressMutex);
        ++finished;
        if (options.progress) options.progress(finished, total);
      },
      options.cancel);
  out.cancelled = finished < total;
  return out;
}

std::string landscapeCacheKey(const Design& design, const std::string& controllerName,
                              const LandscapeGridSpec& grid, bool tracking) {
  Design relevant = design;
  relevant.name.clear();
  relevant.controllers.clear();
  relevant.tuning.reset();
  if (const ControllerSpec* target = design.find(controllerName)) {
    relevant.controllers.push_back(*target);
    if (const ControllerSpec* ref = design.find(structureOf(*target).reference(*target))) relevant.controllers.push_back(*ref);
  }
  if (!tracking) relevant.scenario = ScenarioSpec{};
  relevant.scenario.noise = NoiseSpec{};
  relevant.scenario.identification = IdentificationSpec{};
  return serializeDesign(relevant) + '\n' + controllerName + '\n' + formatNumber(grid.gammaMin, 17) + ' ' +
         formatNumber(grid.gammaMax, 17) + ' ' + std::to_string(grid.gammaPoints) + ' ' +
         formatNumber(grid.alphaMin, 17) + ' ' + formatNumber(grid.alphaMax, 17) + ' ' +
         std::to_string(grid.alphaPoints) + ' ' + (tracking ? "tracking" : "pm");
}

}  // namespace resetlab
