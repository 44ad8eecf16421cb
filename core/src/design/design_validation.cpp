// SPDX-License-Identifier: GPL-3.0-or-later
/// @file design_validation.cpp
/// What makes a design valid: the ranges of its plant, controllers, scenario and probes, the
/// references between its controllers, and its tuner settings checked against it.
#include <algorithm>
#include <cmath>
#include <set>

#include "resetlab/design/design.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"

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

bool isIdentifier(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-')) return false;
  return true;
}

constexpr int kMaxBlockOrder = 20;

std::string size(Eigen::Index rows, Eigen::Index cols) { return std::to_string(rows) + "×" + std::to_string(cols); }

void finiteMatrix(const std::string& key, const Eigen::MatrixXd& m) {
  if (!m.allFinite()) fail(key, "a matrix of finite numbers", "a non-finite entry");
}

void shape(const std::string& key, const Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols) {
  if (m.rows() != rows || m.cols() != cols) fail(key, size(rows, cols), size(m.rows(), m.cols()));
  finiteMatrix(key, m);
}

// A proper SISO block with finite entries and at most kMaxBlockOrder states (at least one if asked).
void validateBlock(const std::string& key, const LinearBlock& block, bool needsState) {
  Eigen::Index order = 0;
  if (const TransferFunction* g = std::get_if<TransferFunction>(&block)) {
    for (double v : g->num)
      if (!std::isfinite(v)) fail(key + ".num", "finite numbers", v);
    for (double v : g->den)
      if (!std::isfinite(v)) fail(key + ".den", "finite numbers", v);
    if (std::all_of(g->den.begin(), g->den.end(), [](double v) { return v == 0.0; }))
      fail(key + ".den", "a polynomial that is not zero", g->den.empty() ? "an empty list" : "zeros only");
    const TransferFunction n = tf(g->num, g->den);
    if (!n.isProper())
      fail(key, "a proper transfer function (degree of num <= degree of den)",
           "num of degree " + std::to_string(n.num.size() - 1) + " over den of degree " + std::to_string(n.den.size() - 1));
    order = n.order();
  } else {
    const StateSpace& m = std::get<StateSpace>(block);
    order = m.A.rows();
    shape(key + ".A", m.A, order, order);
    shape(key + ".B", m.B, order, 1);
    shape(key + ".C", m.C, 1, order);
    shape(key + ".D", m.D, 1, 1);
  }
  if (order > kMaxBlockOrder) fail(key, "of order <= " + std::to_string(kMaxBlockOrder), static_cast<int>(order));
  if (needsState && order < 1) fail(key, "a block with at least one state", "a static gain");
}

void gammaInRange(const std::string& key, const std::optional<double>& gamma, bool autoAllowed) {
  if (!gamma) {
    if (!autoAllowed) fail(key, "a number in (-1, 1]", "\"auto\"");
    return;
  }
  if (!std::isfinite(*gamma) || *gamma <= -1.0 || *gamma > 1.0)
    fail(key, autoAllowed ? "a number in (-1, 1] or \"auto\"" : "a number in (-1, 1]", *gamma);
}

void validateStructure(const ControllerSpec& c, const std::string& key) {
  if (!c.structure) fail(key + ".reset", "present for a controller of kind reset (its reset element R)", "nothing");
  const ResetStructureSpec& s = *c.structure;
  validateBlock(key + ".reset", s.reset, true);
  if (s.pre) validateBlock(key + ".pre", *s.pre, false);
  if (s.parallel) validateBlock(key + ".parallel", *s.parallel, false);
  if (s.post) validateBlock(key + ".post", *s.post, false);
  const Eigen::Index n = std::holds_alternative<StateSpace>(s.reset) ? std::get<StateSpace>(s.reset).A.rows()
                                                                    : transferFunctionOf(s.reset).order();
  if (s.aRho) {
    shape(key + ".reset.A_rho", *s.aRho, n, n);
    if (c.gamma) fail(key + ".gamma", "absent when reset.A_rho is given (A_rho sets the reset)", *c.gamma);
  } else {
    gammaInRange(key + ".gamma", c.gamma, true);
    if (!c.gamma && c.kp) fail(key + ".kp", "\"auto\" when gamma is \"auto\" (the phase margin is taken at crossover_hz)", *c.kp);
  }
  if (c.kp) positive(key + ".kp", *c.kp);
}

void validateController(const Design& d, const ControllerSpec& c, const std::string& key) {
  if (!isIdentifier(c.name)) fail(key + ".name", "lower-case letters, digits, '_' or '-' (1–64)", "'" + c.name + "'");
  positive(key + ".crossover_hz", c.crossoverHz);
  if (!std::isfinite(c.phaseMarginDeg) || c.phaseMarginDeg <= 0.0 || c.phaseMarginDeg >= 180.0)
    fail(key + ".phase_margin_deg", "in (0, 180) degrees", c.phaseMarginDeg);
  positive(key + ".integrator_ratio", c.ratios.integrator);
  positive(key + ".lowpass_ratio", c.ratios.lowPass);
  if (c.shapingFilter) {
    if (c.kind == ControllerKind::Pid) fail(key + ".shaping_filter", "absent for a pid (it has no reset element to trigger)", "a filter");
    validateBlock(key + ".shaping_filter", *c.shapingFilter, false);
  }
  if (c.kind != ControllerKind::ResetPid && c.gainRule != GainRule::Crossover)
    fail(key + ".gain_rule", "\"crossover\" for a controller of kind " + std::string(toString(c.kind)), "\"match_pid_hf\"");
  switch (c.kind) {
    case ControllerKind::Cglp:
      positive(key + ".alpha", c.alpha);
      gammaInRange(key + ".gamma", c.gamma, true);
      if (!std::isfinite(c.cglpPhaseDeg) || c.cglpPhaseDeg <= 0.0 || c.cglpPhaseDeg >= 90.0)
        fail(key + ".cglp_phase_deg", "in (0, 90) degrees", c.cglpPhaseDeg);
      positive(key + ".reset_ratio", c.resetRatio);
      positive(key + ".taming_ratio", c.tamingRatio);
      break;
    case ControllerKind::Clegg: gammaInRange(key + ".gamma", c.gamma, false); break;
    case ControllerKind::Pci:
      if (!(c.pciWeight >= 0.0 && c.pciWeight <= 1.0)) fail(key + ".pci_weight", "in [0, 1]", c.pciWeight);
      break;
    case ControllerKind::Reset: validateStructure(c, key); break;
    case ControllerKind::Pid:
    case ControllerKind::ResetPid: break;
  }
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

// --- the tuner's settings ---

bool appliesTo(TuningVariable v, ControllerKind kind) {
  if (kind == ControllerKind::ResetPid) return true;
  return v != TuningVariable::Gamma && v != TuningVariable::Alpha && v != TuningVariable::DerivativeRatio;
}

// The range a variable's bounds must lie in, as text for the message; empty if they do.
std::string outOfRange(TuningVariable v, const VariableBounds& b, const Design& design) {
  switch (v) {
    case TuningVariable::Gamma:
      return b.low > -1.0 && b.high <= 1.0 ? "" : "inside (-1, 1]";
    case TuningVariable::Crossover:
      if (!(b.low > 0.0)) return "> 0 Hz";
      return b.high <= design.samplingHz / 10.0
                 ? ""
                 : "at most f_s/10 = " + formatNumber(design.samplingHz / 10.0) + " Hz (a " +
                       formatNumber(design.samplingHz) + " Hz loop cannot realise more)";
    case TuningVariable::PhaseMargin:
      return b.low > 0.0 && b.high < 180.0 ? "" : "inside (0, 180) degrees";
    case TuningVariable::Alpha:
    case TuningVariable::IntegratorRatio:
    case TuningVariable::DerivativeRatio:
    case TuningVariable::LowPassRatio:
      return b.low > 0.0 ? "" : "> 0";
  }
  return "";
}

[[noreturn]] void failTuning(const std::string& key, const std::string& message) { throw InputError(key + ": " + message); }

// The name of a field in messages: "tuning.vary" in a file, "--vary" on the command line.
std::string field(const std::string& key, const std::string& name, const std::string& option) {
  return key.empty() ? option : key + "." + name;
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
  positive("scenario.settle_band_nm", d.scenario.settleBand * 1e9);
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
  for (std::size_t i = 0; i < s.vary.size(); ++i) {
    const TuningVariable v = s.vary[i];
    if (std::find(s.vary.begin(), s.vary.begin() + static_cast<std::ptrdiff_t>(i), v) != s.vary.begin() + static_cast<std::ptrdiff_t>(i))
      failTuning(field(key, "vary", "--vary"), "'" + std::string(toString(v)) + "' is named twice");
    if (spec && !appliesTo(v, spec->kind))
      failTuning(field(key, "vary", "--vary"), "controller '" + spec->name + "' is a PID and has no " + toString(v) +
                              "; a PID can vary crossover, phase_margin, integrator_ratio, lowpass_ratio");
  }
  // No variables named: the defaults of the controller's kind (unknown without a controller).
  const std::vector<TuningVariable> varied = s.vary.empty() && spec ? defaultVariables(spec->kind) : s.vary;
  const auto varies = [&](TuningVariable v) {
    return (s.vary.empty() && !spec) || std::find(varied.begin(), varied.end(), v) != varied.end();
  };
  if (varies(TuningVariable::Gamma) && varies(TuningVariable::PhaseMargin))
    failTuning(field(key, "vary", "--vary"), "gamma and phase_margin cannot vary together: with γ a number the phase-margin target has no "
                        "effect (vary phase_margin to keep γ \"auto\", solved for it)");
  for (const auto& [v, b] : s.bounds) {
    const std::string k = field(key, "bounds." + std::string(toString(v)), "--bounds " + std::string(toString(v)));
    if (!varies(v)) failTuning(k, std::string(toString(v)) + " is not a varied variable; add it to the variables or drop its bounds");
    if (!std::isfinite(b.low) || !std::isfinite(b.high) || !(b.low < b.high))
      failTuning(k, "the bounds " + formatNumber(b.low) + ":" + formatNumber(b.high) + " are empty; expected LOW < HIGH");
    const std::string range = outOfRange(v, b, design);
    if (!range.empty())
      failTuning(k, "the bounds " + formatNumber(b.low) + ":" + formatNumber(b.high) + " must be " + range);
  }
  if (!(s.trackingWeight >= 0.0 && s.trackingWeight <= 1.0))
    failTuning(field(key, "weight", "--weight"), "must be in [0, 1], got " + formatNumber(s.trackingWeight));
  if (s.budget < 10 || s.budget > 1000000)
    failTuning(field(key, "budget", "--budget"), "must be a whole number of evaluations in [10, 1000000], got " + std::to_string(s.budget));
}

}  // namespace resetlab
