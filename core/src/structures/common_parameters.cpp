// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <limits>
#include "common_parameters.hpp"

#include <algorithm>

#include "resetlab/base/units.hpp"

#include "resetlab/structures/controller_spec.hpp"

namespace resetlab::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

ParameterDescriptor positiveRatio(const std::string& key, const std::string& symbol, double defaultValue, double sliderHigh,
                                  const std::string& description) {
  ParameterDescriptor d;
  d.key = key;
  d.symbol = symbol;
  d.description = description;
  d.range = {0.0, kInf, false, false};
  d.defaultValue = defaultValue;
  d.logarithmic = true;
  d.sliderLow = 1.0;
  d.sliderHigh = sliderHigh;
  d.decimals = 2;
  d.tuningName = key;
  d.tuningBounds = [](double x, double) { return std::pair{0.5 * x, 2.0 * x}; };
  return d;
}

}  // namespace

ParameterDescriptor crossoverParameter() {
  ParameterDescriptor d;
  d.key = "crossover_hz";
  d.symbol = "f_c";
  d.unit = "Hz";
  d.description = "Crossover frequency f_c: Kp makes |L_DF(j2πf_c)| = 1. The paper uses 150 Hz for the PID and "
                  "Controller A, 200 Hz for Controller B; at most f_s/10.";
  d.range = {0.0, kInf, false, false};
  d.defaultValue = 150.0;
  d.logarithmic = true;
  d.sliderLow = 10.0;
  d.sliderHigh = 2000.0;
  d.decimals = 1;
  d.tuningName = "crossover";
  d.tuningBounds = [](double x, double samplingHz) {
    const double high = std::min(2.0 * x, samplingHz / 10.0);
    return std::pair{std::min(0.5 * x, 0.5 * high), high};
  };
  d.get = [](const ControllerSpec& s) { return ParameterValue(s.crossoverHz); };
  d.set = [](ControllerSpec& s, const ParameterValue& v) { s.crossoverHz = std::get<double>(v); };
  return d;
}

ParameterDescriptor ratioParameter(const std::string& key, const std::string& symbol, double value, double high,
                                   const std::string& description) {
  ParameterDescriptor d = integratorRatioParameter();
  d.key = d.tuningName = key;
  d.symbol = symbol;
  d.defaultValue = value;
  d.sliderHigh = high;
  d.description = description;
  return d;
}

ParameterDescriptor higsGainParameter(const std::string& description, double value, double sliderHigh) {
  ParameterDescriptor d;
  d.key = d.tuningName = "higs_gain";
  d.symbol = "k_h";
  d.description = description;
  d.range = {0.0, kInf, false, false};
  d.defaultValue = value;
  d.logarithmic = true;
  d.sliderLow = 0.1;
  d.sliderHigh = sliderHigh;
  d.decimals = 3;
  d.tuningBounds = [](double x, double) { return std::pair{0.2 * x, 5.0 * x}; };
  return d;
}

namespace {

ParameterDescriptor resetLawParameter(const std::string& key, const std::string& symbol, const std::string& unit,
                                      const std::string& tuningName, double ResetLaw::*field,
                                      const std::string& description) {
  ParameterDescriptor d;
  d.key = key;
  d.symbol = symbol;
  d.unit = unit;
  d.description = description;
  d.range = {0.0, kInf, true, false};
  d.defaultValue = 0.0;
  d.editable = false;
  d.tuningName = tuningName;
  d.tuningBounds = [](double x, double) { return std::pair{0.0, 2.0 * x}; };
  d.get = [field](const ControllerSpec& s) { return ParameterValue(s.resetLaw.*field); };
  d.set = [field](ControllerSpec& s, const ParameterValue& v) { s.resetLaw.*field = std::get<double>(v); };
  return d;
}

}  // namespace

const std::vector<ParameterDescriptor>& resetLawParameters() {
  static const std::vector<ParameterDescriptor> parameters{
      resetLawParameter("reset_law.band", "δ", "", "reset_band", &ResetLaw::band,
                        "The reset band: R resets when its trigger signal enters [−δ, δ] from outside or jumps "
                        "across it (in the trigger signal's units; 0: the zero crossing)."),
      resetLawParameter("reset_law.dwell_s", "Δ", "s", "dwell", &ResetLaw::dwell,
                        "The dwell: a reset is dropped unless ⌈Δ f_s⌉ samples have passed since the last one "
                        "(0: none)."),
  };
  return parameters;
}

ParameterDescriptor phaseMarginParameter(const std::string& metBy) {
  ParameterDescriptor d;
  d.key = "phase_margin_deg";
  d.symbol = "PM";
  d.unit = "°";
  d.description = "Target phase margin 180° + ∠L_DF(jω_c), met by " + metBy + ". The paper uses 45°.";
  d.range = {0.0, 180.0, false, false};
  d.defaultValue = 45.0;
  d.sliderLow = 5.0;
  d.sliderHigh = 85.0;
  d.decimals = 1;
  d.tuningName = "phase_margin";
  d.tuningBounds = [](double x, double) { return std::pair{std::min(30.0, x), std::max(70.0, x)}; };
  d.get = [](const ControllerSpec& s) { return ParameterValue(s.phaseMarginDeg); };
  d.set = [](ControllerSpec& s, const ParameterValue& v) { s.phaseMarginDeg = std::get<double>(v); };
  return d;
}

ParameterDescriptor integratorRatioParameter() {
  return positiveRatio("integrator_ratio", "ω_c/ω_i", TuningRatios{}.integrator, 100.0,
                       "Integrator corner ω_i = ω_c / ratio in the factor (1 + ω_i/s). The paper uses 10.");
}

ParameterDescriptor lowPassRatioParameter() {
  return positiveRatio("lowpass_ratio", "ω_l/ω_c", TuningRatios{}.lowPass, 50.0,
                       "Low-pass corner ω_l = ratio · ω_c in the factor 1/(s/ω_l + 1). The paper uses 7.");
}

ParameterDescriptor derivativeRatioParameter(const std::string& description) {
  return positiveRatio("derivative_ratio", "ω_c/ω_d", TuningRatios{}.derivative, 50.0, description);
}

ParameterDescriptor alphaParameter(const std::string& description) {
  ParameterDescriptor d;
  d.key = "alpha";
  d.symbol = "α";
  d.description = description;
  d.range = {0.0, kInf, false, false};
  d.defaultValue = 0.7;
  d.sliderLow = 0.1;
  d.sliderHigh = 2.0;
  d.decimals = 3;
  d.tuningName = "alpha";
  d.tuningBounds = [](double x, double) { return std::pair{std::min(0.3, x), std::max(2.0, x)}; };
  return d;
}

ParameterDescriptor gammaParameter(GammaRule rule, const std::string& description, bool solvedForPhaseMargin,
                                   double numberDefault) {
  ParameterDescriptor d;
  d.key = "gamma";
  d.symbol = "γ";
  d.description = description;
  d.range = {-1.0, 1.0, false, true};
  d.autoAllowed = rule == GammaRule::AutoAllowed;
  if (!d.autoAllowed) d.defaultValue = numberDefault;
  d.expected = d.autoAllowed ? "a number in (-1, 1] or \"auto\"" : "a number in (-1, 1]";
  d.sliderLow = -0.99;
  d.sliderHigh = 1.0;
  d.decimals = 3;
  d.tuningName = "gamma";
  d.tuningBounds = [](double, double) { return std::pair{-0.9, 0.9}; };
  d.solvedForPhaseMargin = solvedForPhaseMargin;
  return d;
}

TuningRatios ratiosOf(const ControllerSpec& spec) {
  TuningRatios r;
  r.integrator = spec.parameters.number("integrator_ratio", r.integrator);
  r.derivative = spec.parameters.number("derivative_ratio", r.derivative);
  r.lowPass = spec.parameters.number("lowpass_ratio", r.lowPass);
  return r;
}

ParameterDescriptor positiveParameter(const std::string& key, const std::string& symbol, double value, double low,
                                      double high, const std::string& description) {
  ParameterDescriptor d;
  d.key = d.tuningName = key;
  d.symbol = symbol;
  d.description = description;
  d.range = {0.0, std::numeric_limits<double>::infinity(), false, false};
  d.defaultValue = value;
  d.sliderLow = low;
  d.sliderHigh = high;
  d.tuningBounds = [low, high](double x, double) { return std::pair{std::min(low, x), std::max(high, x)}; };
  return d;
}

TunedValue cornerHz(const std::string& key, const std::string& label, double omega) {
  return {key, label, "Hz", radPerSecToHz(omega), {}};
}

std::vector<TunedValue> pidCorners(const PidParameters& p) {
  return {cornerHz("integrator_hz", "f_i", p.integratorCorner), cornerHz("derivative_hz", "f_d", p.derivativeCorner),
          cornerHz("taming_hz", "f_t", p.tamingCorner), cornerHz("lowpass_hz", "f_l", p.lowPassCorner)};
}

}  // namespace resetlab::detail
