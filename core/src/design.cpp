// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/design.hpp"

#include <cmath>
#include <set>

#include "resetlab/errors.hpp"
#include "resetlab/format.hpp"

namespace resetlab {

const char* toString(FeedforwardKind k) {
  switch (k) {
    case FeedforwardKind::None: return "none";
    case FeedforwardKind::Acceleration: return "acceleration";
    case FeedforwardKind::Inverse: return "inverse";
  }
  return "?";
}

const ControllerSpec* Design::find(const std::string& controllerName) const {
  for (const ControllerSpec& c : controllers)
    if (c.name == controllerName) return &c;
  return nullptr;
}

namespace {

[[noreturn]] void fail(const std::string& key, const std::string& expected, const std::string& got) {
  throw InputError(key + " must be " + expected + ", got " + got);
}

[[noreturn]] void fail(const std::string& key, const std::string& expected, double got) {
  fail(key, expected, formatNumber(got));
}

[[noreturn]] void fail(const std::string& key, const std::string& expected, int got) {
  fail(key, expected, std::to_string(got));
}

void positive(const std::string& key, double v) {
  if (!std::isfinite(v) || v <= 0.0) fail(key, "> 0", v);
}

void nonNegative(const std::string& key, double v) {
  if (!std::isfinite(v) || v < 0.0) fail(key, ">= 0", v);
}

bool isIdentifier(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-')) return false;
  return true;
}

void validateController(const Design& d, const ControllerSpec& c, const std::string& key) {
  if (!isIdentifier(c.name)) fail(key + ".name", "lower-case letters, digits, '_' or '-' (1–64)", "'" + c.name + "'");
  positive(key + ".crossover_hz", c.crossoverHz);
  if (!std::isfinite(c.phaseMarginDeg) || c.phaseMarginDeg <= 0.0 || c.phaseMarginDeg >= 180.0)
    fail(key + ".phase_margin_deg", "in (0, 180) degrees", c.phaseMarginDeg);
  positive(key + ".integrator_ratio", c.ratios.integrator);
  positive(key + ".lowpass_ratio", c.ratios.lowPass);
  if (c.kind == ControllerKind::ResetPid) {
    positive(key + ".derivative_ratio", c.ratios.derivative);
    positive(key + ".alpha", c.alpha);
    if (c.gamma && (!std::isfinite(*c.gamma) || *c.gamma <= -1.0 || *c.gamma > 1.0))
      fail(key + ".gamma", "a number in (-1, 1] or \"auto\"", *c.gamma);
    if (c.gainRule == GainRule::MatchHighFrequencyGain) {
      const ControllerSpec* ref = d.find(c.reference);
      if (!ref || ref->kind != ControllerKind::Pid)
        fail(key + ".reference", "the name of a pid controller of this design", "'" + c.reference + "'");
    }
  }
}

}  // namespace

void validate(const Design& d) {
  validate(d.plant);
  positive("sampling_hz", d.samplingHz);
  if (d.samplingHz > 1e7) fail("sampling_hz", "<= 1e7", d.samplingHz);
  if (d.controllers.empty()) fail("controllers", "a list of at least one controller", "an empty list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < d.controllers.size(); ++i) {
    const std::string key = "controllers[" + std::to_string(i) + "]";
    validateController(d, d.controllers[i], key);
    if (!names.insert(d.controllers[i].name).second)
      fail(key + ".name", "unique within the design", "a second '" + d.controllers[i].name + "'");
  }
  const TrajectorySpec& t = d.scenario.trajectory;
  positive("scenario.trajectory.amplitude_nm", t.amplitude * 1e9);
  if (t.moves < 0 || t.moves > 1000) fail("scenario.trajectory.moves", "an integer in [0, 1000]", t.moves);
  positive("scenario.trajectory.max_velocity", t.maxVelocity);
  positive("scenario.trajectory.max_acceleration", t.maxAcceleration);
  positive("scenario.trajectory.max_jerk", t.maxJerk);
  positive("scenario.trajectory.max_snap", t.maxSnap);
  nonNegative("scenario.trajectory.settle_s", t.settle);
  if (t.settle > 10.0) fail("scenario.trajectory.settle_s", "<= 10", t.settle);
  nonNegative("scenario.feedforward.mismatch", d.scenario.feedforward.mismatch);
  const NoiseSpec& n = d.scenario.noise;
  nonNegative("scenario.noise.amplitude_nm", n.amplitude * 1e9);
  positive("scenario.noise.duration_s", n.duration);
  if (n.duration > 600.0) fail("scenario.noise.duration_s", "<= 600", n.duration);
  if (!(n.window > 0.0 && n.window <= n.duration))
    fail("scenario.noise.window_s", "in (0, duration_s]", n.window);
  const IdentificationSpec& id = d.scenario.identification;
  positive("scenario.identification.start_hz", id.startHz);
  if (!(id.stopHz > id.startHz)) fail("scenario.identification.stop_hz", "> start_hz", id.stopHz);
  if (!(id.stopHz < d.samplingHz / 2.0))
    fail("scenario.identification.stop_hz", "below the Nyquist frequency sampling_hz/2", id.stopHz);
  if (id.points < 1 || id.points > 2000) fail("scenario.identification.points", "an integer in [1, 2000]", id.points);
  positive("scenario.identification.amplitude_nm", id.amplitude * 1e9);
  nonNegative("scenario.identification.settle_s", id.settleTime);
  if (id.settlePeriods < 0) fail("scenario.identification.settle_periods", ">= 0", id.settlePeriods);
  if (id.measurePeriods < 1) fail("scenario.identification.measure_periods", ">= 1", id.measurePeriods);
  positive("probes.low_hz", d.probes.lowHz);
  positive("probes.high_hz", d.probes.highHz);
  if (d.tuning) validateTuningSettings(*d.tuning, d, "tuning");
}

}  // namespace resetlab
