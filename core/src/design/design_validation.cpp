// SPDX-License-Identifier: GPL-3.0-or-later
/// @file design_validation.cpp
/// What makes a design valid: the ranges of its plant, controllers, scenario and probes, the
/// references between its controllers, and its tuner settings checked against it.
#include <algorithm>
#include <cmath>
#include <set>

#include "resetlab/design/controller_name.hpp"
#include "resetlab/design/design.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/structures/structure_registry.hpp"
#include "structures/blocks.hpp"
#include "structures/common_parameters.hpp"

namespace resetlab {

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

void validateController(const Design& d, const ControllerSpec& c, const std::string& key) {
  if (!isControllerName(c.name)) fail(key + ".name", "lower-case letters, digits, '_' or '-' (1–64)", "'" + c.name + "'");
  const Structure* structure = findStructure(c.kind);
  if (!structure) {
    std::string kinds;
    for (const std::string& k : structureKinds()) kinds += (kinds.empty() ? "\"" : ", \"") + k + "\"";
    fail(key + ".kind", "one of " + kinds, "\"" + c.kind + "\"");
  }
  if (c.shapingFilter) {
    if (!structure->info().triggered())
      fail(key + ".shaping_filter", "absent for a " + c.kind + " (it has no reset element that a trigger fires)", "a filter");
    detail::checkBlock(key + ".shaping_filter", *c.shapingFilter, false);
  }
  if (!c.resetLaw.isZeroCrossing()) {
    const std::string law = key + ".reset_law";
    if (!structure->info().triggered())
      fail(law, "absent for a " + c.kind + " (it has no reset element that a trigger fires)", "a reset law");
    validateResetLaw(c.resetLaw, law);
    if (c.resetLaw.dwell >= d.scenario.noise.duration)
      fail(law + ".dwell_s", "shorter than the noise run (scenario.noise.duration_s = " +
                                 formatNumber(d.scenario.noise.duration) + " s)", c.resetLaw.dwell);
  }
  structure->validate(c, key, [&d](const std::string& name) { return d.find(name); });
}

// --- the tuner's settings ---

// The range a variable's bounds must lie in, as text for the message; empty if they do.
std::string outOfRange(const ParameterDescriptor& p, const VariableBounds& b, const Design& design) {
  if (!p.range.contains(b.low) || !p.range.contains(b.high)) {
    const std::string range = p.range.text(p.unit);
    return range.rfind("in ", 0) == 0 ? "inside " + range.substr(3) : range;
  }
  if (p.key == "crossover_hz" && b.high > design.samplingHz / 10.0)
    return "at most f_s/10 = " + formatNumber(design.samplingHz / 10.0) + " Hz (a " + formatNumber(design.samplingHz) +
           " Hz loop cannot realise more)";
  return "";
}

[[noreturn]] void failTuning(const std::string& key, const std::string& message) { throw InputError(key + ": " + message); }

// The name of a field in messages: "tuning.vary" in a file, "--vary" on the command line.
std::string field(const std::string& key, const std::string& name, const std::string& option) {
  return key.empty() ? option : key + "." + name;
}

}  // namespace

bool isControllerName(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  return std::all_of(name.begin(), name.end(),
                     [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-'; });
}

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
  positive("scenario.settle_band_nm", d.scenario.settleBand * 1e9);
  validateRig(d.scenario.rig, "scenario");
  if (d.scenario.rig.sensorResolution >= d.scenario.trajectory.amplitude)
    fail("scenario.sensor.resolution_m",
         "smaller than the trajectory's amplitude (scenario.trajectory.amplitude_nm = " +
             formatNumber(d.scenario.trajectory.amplitude * 1e9) + " nm), or the sensor cannot see the move",
         d.scenario.rig.sensorResolution);
  positive("probes.low_hz", d.probes.lowHz);
  positive("probes.high_hz", d.probes.highHz);
  if (d.tuning) validateTuningSettings(*d.tuning, d, "tuning");
}

void validateTuningSettings(const TuningSettings& s, const Design& design, const std::string& key) {
  const ControllerSpec* spec = nullptr;
  if (!s.controller.empty()) {
    spec = design.find(s.controller);
    if (!spec) failTuning(field(key, "controller", "--controller"), "the design has no controller named '" + s.controller + "'");
  }
  const Structure* structure = spec ? findStructure(spec->kind) : nullptr;
  for (std::size_t i = 0; i < s.vary.size(); ++i) {
    const TuningVariable& v = s.vary[i];
    if (std::find(s.vary.begin(), s.vary.begin() + static_cast<std::ptrdiff_t>(i), v) != s.vary.begin() + static_cast<std::ptrdiff_t>(i))
      failTuning(field(key, "vary", "--vary"), "'" + v + "' is named twice");
    if (!tuningParameter(v)) failTuning(field(key, "vary", "--vary"), "unknown tuning variable '" + v + "'");
    if (structure && !structure->tuningVariable(v)) {
      std::string names;
      for (const ParameterDescriptor& d : structure->parameters())
        if (!d.tuningName.empty()) names += (names.empty() ? "" : ", ") + d.tuningName;
      if (structure->info().hasResetElement)
        for (const ParameterDescriptor& d : detail::resetLawParameters()) names += ", " + d.tuningName;
      const std::string& name = structure->info().name;
      failTuning(field(key, "vary", "--vary"), "controller '" + spec->name + "' is a " + name + " and has no " + v +
                                                   "; a " + name + " can vary " + names);
    }
  }
  // No variables named: the defaults of the controller's structure (unknown without a controller).
  const std::vector<TuningVariable> varied = s.vary.empty() && spec ? defaultVariables(*spec) : s.vary;
  const auto varies = [&](const TuningVariable& v) {
    return (s.vary.empty() && !spec) || std::find(varied.begin(), varied.end(), v) != varied.end();
  };
  // What the phase-margin target solves (a Reset PID's γ) cannot vary with it.
  for (const Structure* candidate : structure ? std::vector<const Structure*>{structure} : structures()) {
    for (const ParameterDescriptor& d : candidate->parameters()) {
      if (!d.solvedForPhaseMargin || d.tuningName.empty() || !varies(d.tuningName) || !varies("phase_margin")) continue;
      failTuning(field(key, "vary", "--vary"), d.tuningName + " and phase_margin cannot vary together: with " + d.symbol +
                                                   " a number the phase-margin target has no effect (vary phase_margin to "
                                                   "keep " + d.symbol + " \"auto\", solved for it)");
    }
  }
  for (const auto& [v, b] : s.bounds) {
    const std::string k = field(key, "bounds." + v, "--bounds " + v);
    if (!varies(v)) failTuning(k, v + " is not a varied variable; add it to the variables or drop its bounds");
    if (!std::isfinite(b.low) || !std::isfinite(b.high) || !(b.low < b.high))
      failTuning(k, "the bounds " + formatNumber(b.low) + ":" + formatNumber(b.high) + " are empty; expected LOW < HIGH");
    const ParameterDescriptor* p = structure ? structure->tuningVariable(v) : tuningParameter(v);
    const std::string range = p ? outOfRange(*p, b, design) : std::string();
    if (!range.empty())
      failTuning(k, "the bounds " + formatNumber(b.low) + ":" + formatNumber(b.high) + " must be " + range);
  }
  if (!(s.trackingWeight >= 0.0 && s.trackingWeight <= 1.0))
    failTuning(field(key, "weight", "--weight"), "must be in [0, 1], got " + formatNumber(s.trackingWeight));
  if (s.budget < 10 || s.budget > 1000000)
    failTuning(field(key, "budget", "--budget"), "must be a whole number of evaluations in [10, 1000000], got " + std::to_string(s.budget));
}

}  // namespace resetlab
