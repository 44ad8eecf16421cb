// SPDX-License-Identifier: GPL-3.0-or-later
/// @file identification.cpp
/// Closed-loop identification of S and T by sine injection at the sensor (DESIGN §3.10); see
/// identification.hpp for the window and the harmonic fit.
#include "resetlab/simulation/identification.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>

#include <Eigen/Dense>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/reset/loop.hpp"
#include "resetlab/lti/loop_metrics.hpp"
#include "resetlab/simulation/simulation.hpp"

namespace resetlab {

namespace {

constexpr std::size_t kBlock = 4096;           // samples between cancel checks
constexpr double kMaxSamplesPerPoint = 2.0e8;  // about 10⁴ s at 20 kHz

void validateSpec(const IdentificationSpec& spec) {
  if (!std::isfinite(spec.amplitude) || spec.amplitude <= 0.0)
    throw InputError("scenario.identification.amplitude_nm must be > 0, got " + formatNumber(spec.amplitude * 1e9));
  if (!std::isfinite(spec.settleTime) || spec.settleTime < 0.0)
    throw InputError("scenario.identification.settle_s must be >= 0, got " + formatNumber(spec.settleTime));
  if (spec.settlePeriods < 0)
    throw InputError("scenario.identification.settle_periods must be >= 0, got " + std::to_string(spec.settlePeriods));
  if (spec.measurePeriods < 1)
    throw InputError("scenario.identification.measure_periods must be >= 1, got " +
                     std::to_string(spec.measurePeriods));
}

// The measurement plan at one frequency: settle samples, then a window of `window` samples.
struct Plan {
  std::size_t settle = 0;
  std::size_t window = 0;
};

Plan planFor(double omega, double samplingHz, const IdentificationSpec& spec) {
  const double f = radPerSecToHz(omega);
  const double perPeriod = samplingHz / f;
  // P ∈ [M, 2M] with P·f_s/f closest to an integer, relative to the window length.
  const int m = spec.measurePeriods;
  int best = m;
  double bestMismatch = std::numeric_limits<double>::infinity();
  for (int p = m; p <= 2 * m; ++p) {
    const double samples = p * perPeriod;
    const double mismatch = std::abs(samples - std::round(samples)) / samples;
    if (mismatch < bestMismatch - 1e-15) {
      bestMismatch = mismatch;
      best = p;
    }
  }
  const double window = std::max(1.0, std::round(best * perPeriod));
  const double settleSeconds = std::max(spec.settleTime, spec.settlePeriods / f);
  const double settle = std::ceil(settleSeconds * samplingHz - 1e-9);
  if (!(settle + window <= kMaxSamplesPerPoint)) {
    throw InputError("identification at " + formatNumber(f) + " Hz would need " + formatNumber(settle + window) +
                     " samples; raise scenario.identification.start_hz or lower settle_s / settle_periods / "
                     "measure_periods");
  }
  return {static_cast<std::size_t>(settle), static_cast<std::size_t>(window)};
}

struct PointOutcome {
  Complex s, t;
  double peak = 0.0;
  int resetsPerPeriod = -1;
  bool diverged = false;
  bool cancelled = false;
};

PointOutcome identifyPoint(ClosedLoopSimulator& sim, double omega, double samplingHz, const IdentificationSpec& spec,
                           const CancelFlag* cancel) {
  const Plan plan = planFor(omega, samplingHz, spec);
  const std::size_t total = plan.settle + plan.window;
  const double a = spec.amplitude;
  const double step = omega / samplingHz;  // ωh, rad per sample
  sim.restart();
  std::array<double, kBlock> noise{};
  std::array<double, kBlock> y{};
  std::array<std::uint8_t, kBlock> resets{};
  // The window, for the counts per period: |y + n|/a and the reset flags.
  std::vector<double> measured;
  std::vector<std::uint8_t> fired;
  measured.reserve(plan.window);
  fired.reserve(plan.window);
  // Normal equations of the fit y ≈ A cos ωt + B sin ωt + D over the window.
  Eigen::Matrix3d gram = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  PointOutcome out;
  for (std::size_t start = 0; start < total; start += kBlock) {
    if (isCancelled(cancel)) {
      out.cancelled = true;
      return out;
    }
    const std::size_t count = std::min(kBlock, total - start);
    for (std::size_t i = 0; i < count; ++i) noise[i] = a * std::sin(step * static_cast<double>(start + i));
    const std::span<const double> n(noise.data(), count);
    if (sim.advance(count, {}, {}, n, std::span<double>(y.data(), count), std::span<std::uint8_t>(resets.data(), count)) !=
        count) {
      out.diverged = true;
      return out;
    }
    const std::size_t first = start >= plan.settle ? 0 : std::min(count, plan.settle - start);
    for (std::size_t i = first; i < count; ++i) {
      const double phase = step * static_cast<double>(start + i);
      const Eigen::Vector3d phi(std::cos(phase), noise[i] / a, 1.0);
      gram.noalias() += phi * phi.transpose();
      rhs.noalias() += phi * y[i];
      measured.push_back(std::abs(y[i] + noise[i]) / a);
      fired.push_back(resets[i]);
    }
  }
  const double samplesPerPeriod = samplingHz / radPerSecToHz(omega);
  out.peak = peakPerPeriod(measured, samplesPerPeriod).max;
  out.resetsPerPeriod = resetsPerPeriod(fired, samplesPerPeriod).max;
  const Eigen::Vector3d coef = gram.fullPivLu().solve(rhs);
  // A cos ωt + B sin ωt = Re((A − jB) e^{jωt}); n = a sin ωt = Re(−ja e^{jωt}).
  const Complex yHarmonic(coef(0), -coef(1));
  const Complex nHarmonic(0.0, -a);
  out.t = yHarmonic / (-nHarmonic);
  out.s = (yHarmonic + nHarmonic) / nHarmonic;
  return out;
}

void validateFrequencies(std::span<const double> omega, double samplingHz) {
  const double nyquist = kPi * samplingHz;
  for (double w : omega) {
    if (!std::isfinite(w) || w <= 0.0 || w >= nyquist) {
      throw InputError("identification frequency must be > 0 and below the Nyquist frequency " + formatNumber(samplingHz / 2.0) +
                       " Hz, got " + formatNumber(radPerSecToHz(w)) + " Hz");
    }
  }
}

}  // namespace

std::vector<double> identificationGrid(const IdentificationSpec& spec) {
  if (!std::isfinite(spec.startHz) || spec.startHz <= 0.0)
    throw InputError("scenario.identification.start_hz must be > 0, got " + formatNumber(spec.startHz));
  if (spec.points < 1)
    throw InputError("scenario.identification.points must be >= 1, got " + std::to_string(spec.points));
  if (spec.points == 1) return {hzToRadPerSec(spec.startHz)};
  if (!std::isfinite(spec.stopHz) || spec.stopHz <= spec.startHz)
    throw InputError("scenario.identification.stop_hz must be > start_hz = " + formatNumber(spec.startHz) + ", got " +
                     formatNumber(spec.stopHz));
  return logspace(hzToRadPerSec(spec.startHz), hzToRadPerSec(spec.stopHz), spec.points);
}

IdentificationResult identifyClosedLoop(const Controller& controller, const StageDynamics& plant, double samplingHz,
                                        std::span<const double> omega, const IdentificationSpec& spec,
                                        const IdentificationOptions& options) {
  validateSpec(spec);
  SimulationOptions loop;
  loop.divergenceBound = options.divergenceBound;
  loop.plantDelay = options.plantDelay;
  loop.rig = options.rig;
  const ClosedLoopSimulator prototype(controller, plant, samplingHz, loop);
  validateFrequencies(omega, samplingHz);
  for (double w : omega) (void)planFor(w, samplingHz, spec);  // throws before any point runs

  const std::size_t count = omega.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  IdentificationResult result;
  result.omega.assign(omega.begin(), omega.end());
  result.sensitivity.assign(count, Complex(nan, nan));
  result.complementary.assign(count, Complex(nan, nan));
  result.diverged.assign(count, 0);
  result.computed.assign(count, 0);
  result.peak.assign(count, nan);
  result.resetsPerPeriod.assign(count, -1);
  const PlantResponse p(plant.transferFunction(), options.plantDelay);
  result.sensitivityDf.resize(count);
  result.complementaryDf.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    result.sensitivityDf[i] = response(ResponseKind::Sensitivity, controller, p, omega[i]);
    result.complementaryDf[i] = response(ResponseKind::Complementary, controller, p, omega[i]);
  }

  std::mutex mutex;  // guards `finished` and the progress callback
  std::size_t finished = 0;
  parallelFor(
      count,
      [&](std::size_t i) {
        ClosedLoopSimulator sim = prototype;
        const PointOutcome o = identifyPoint(sim, omega[i], samplingHz, spec, options.cancel);
        if (o.cancelled) return;
        // Each index is written by exactly one body; the vectors are not resized meanwhile.
        result.computed[i] = 1;
        result.diverged[i] = o.diverged ? 1 : 0;
        if (!o.diverged) {
          result.sensitivity[i] = o.s;
          result.complementary[i] = o.t;
          result.peak[i] = o.peak;
          result.resetsPerPeriod[i] = o.resetsPerPeriod;
        }
        const std::lock_guard<std::mutex> lock(mutex);
        ++finished;
        if (options.progress) {
          IdentificationPoint point;
          point.index = i;
          point.omega = omega[i];
          point.sensitivity = result.sensitivity[i];
          point.complementary = result.complementary[i];
          point.peak = result.peak[i];
          point.resetsPerPeriod = result.resetsPerPeriod[i];
          point.diverged = o.diverged;
          point.finished = finished;
          point.total = count;
          options.progress(point);
        }
      },
      options.cancel);
  result.cancelled = finished < count;
  return result;
}

IdentificationResult identifyClosedLoop(const Controller& controller, const StageDynamics& plant, double samplingHz,
                                        const IdentificationSpec& spec, const IdentificationOptions& options) {
  const std::vector<double> grid = identificationGrid(spec);
  return identifyClosedLoop(controller, plant, samplingHz, grid, spec, options);
}

std::vector<Complex> identifiedResponse(const IdentificationResult& identified, ResponseKind kind,
                                        const PlantResponse& plant) {
  const Complex nan(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN());
  std::vector<Complex> out(identified.omega.size(), nan);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (identified.diverged[i] || !identified.computed[i]) continue;
    const Complex s = identified.sensitivity[i], t = identified.complementary[i];
    switch (kind) {
      case ResponseKind::Sensitivity: out[i] = s; break;
      case ResponseKind::Complementary: out[i] = t; break;
      case ResponseKind::Loop: out[i] = t / s; break;
      case ResponseKind::Controller: out[i] = t / s / plant.at(identified.omega[i]); break;
    }
  }
  return out;
}

std::vector<DfUnreliableBand> dfUnreliableBands(const IdentificationResult& identified) {
  std::vector<double> hz;
  std::vector<int> counts;
  for (std::size_t i = 0; i < identified.omega.size(); ++i) {
    if (identified.resetsPerPeriod[i] < 0) continue;
    hz.push_back(radPerSecToHz(identified.omega[i]));
    counts.push_back(identified.resetsPerPeriod[i]);
  }
  return dfUnreliableBands(hz, counts);
}

}  // namespace resetlab
