// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/structures/tuning.hpp"

#include <cmath>
#include <string>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/lti/loop_metrics.hpp"

namespace resetlab {

namespace {

constexpr double kGammaLow = -1.0 + 1e-9;
constexpr double kGammaHigh = 1.0 - 1e-9;

void requirePositive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InputError(std::string(what) + " must be > 0, got " + formatNumber(value));
  }
}

void validateRatios(const TuningRatios& r) {
  requirePositive(r.integrator, "integrator_ratio (ω_c/ω_i)");
  requirePositive(r.derivative, "derivative_ratio (ω_c/ω_d)");
  requirePositive(r.lowPass, "lowpass_ratio (ω_l/ω_c)");
}

// Phase of the plant at ω in degrees, continuous from low frequency.
double plantPhaseDeg(const PlantResponse& plant, double omega) { return continuousPhaseDeg(plant, omega); }

// ∠L_DF(jω_c) of a Reset PID, as a sum of continuous phases.
double resetPidPhaseDeg(double plantPhase, double crossover, const ResetPidParameters& p) {
  return radToDeg(controllerPhase(p, crossover)) + plantPhase;
}

ResetPidParameters resetPidShape(double crossover, double alpha, double gamma, const TuningRatios& ratios) {
  ResetPidParameters p;
  p.kp = 1.0;
  p.integratorCorner = crossover / ratios.integrator;
  p.derivativeCorner = crossover / ratios.derivative;
  p.lowPassCorner = crossover * ratios.lowPass;
  p.alpha = alpha;
  p.gamma = gamma;
  return p;
}

}  // namespace

double continuousPhaseDeg(const PlantResponse& plant, double omega) { return radToDeg(plant.continuousPhase(omega)); }

PidTuning tunePid(const PlantResponse& plant, double crossover, double phaseMarginDeg, const TuningRatios& ratios) {
  requirePositive(crossover, "crossover frequency");
  validateRatios(ratios);
  if (!std::isfinite(phaseMarginDeg)) throw InputError("phase margin must be finite");
  PidTuning t;
  PidParameters& p = t.parameters;
  p.integratorCorner = crossover / ratios.integrator;
  p.lowPassCorner = crossover * ratios.lowPass;
  // The controller without its lead (ω_d = ω_t: the lead factor is 1): the lag and low-pass phases.
  p.derivativeCorner = p.tamingCorner = crossover;
  const double withoutLeadDeg = radToDeg(controllerPhase(p, crossover));
  const double plantDeg = plantPhaseDeg(plant, crossover);
  t.leadPhaseDeg = -180.0 + phaseMarginDeg - (plantDeg + withoutLeadDeg);
  if (!(t.leadPhaseDeg > 0.0 && t.leadPhaseDeg < 90.0)) {
    throw DesignError("PID: a phase margin of " + formatFixed(phaseMarginDeg, 2) + "° at " + formatFixed(radPerSecToHz(crossover), 2) +
                      " Hz needs a lead of " + formatFixed(t.leadPhaseDeg, 2) +
                      "°, but one lead filter gives between 0° and 90° (exclusive)");
  }
  const double sinPhi = std::sin(degToRad(t.leadPhaseDeg));
  t.leadRatio = std::sqrt((1.0 + sinPhi) / (1.0 - sinPhi));
  p.derivativeCorner = crossover / t.leadRatio;
  p.tamingCorner = crossover * t.leadRatio;
  p.kp = 1.0;
  const Complex loop = makePid(p).linearPart.at(crossover) * plant.at(crossover);
  p.kp = 1.0 / std::abs(loop);
  return t;
}

PhaseRange resetPidPhaseRange(const PlantResponse& plant, double crossover, double alpha,
                              const TuningRatios& ratios) {
  const double plantDeg = plantPhaseDeg(plant, crossover);
  // More reset (smaller γ) gives more phase lead: the minimum is at γ → 1, the maximum at γ → −1.
  return {resetPidPhaseDeg(plantDeg, crossover, resetPidShape(crossover, alpha, kGammaHigh, ratios)),
          resetPidPhaseDeg(plantDeg, crossover, resetPidShape(crossover, alpha, kGammaLow, ratios))};
}

ResetPidTuning tuneResetPid(const PlantResponse& plant, double crossover, double phaseMarginDeg,
                            std::optional<double> gamma, double alpha, const TuningRatios& ratios) {
  requirePositive(crossover, "crossover frequency");
  requirePositive(alpha, "alpha");
  validateRatios(ratios);
  if (gamma && !(*gamma > -1.0 && *gamma <= 1.0))
    throw InputError("gamma must be in (-1, 1], got " + formatFixed(*gamma, 4));
  const double plantDeg = plantPhaseDeg(plant, crossover);
  ResetPidTuning t;
  if (gamma) {
    t.parameters = resetPidShape(crossover, alpha, *gamma, ratios);
  } else {
    if (!std::isfinite(phaseMarginDeg)) throw InputError("phase margin must be finite");
    const double target = -180.0 + phaseMarginDeg;
    double lo = kGammaLow, hi = kGammaHigh;  // phase(lo) is the largest, phase(hi) the smallest
    const double phaseLo = resetPidPhaseDeg(plantDeg, crossover, resetPidShape(crossover, alpha, lo, ratios));
    const double phaseHi = resetPidPhaseDeg(plantDeg, crossover, resetPidShape(crossover, alpha, hi, ratios));
    if (!(target >= phaseHi && target <= phaseLo)) {
      throw DesignError("Reset PID: a phase margin of " + formatFixed(phaseMarginDeg, 2) + "° at " +
                        formatFixed(radPerSecToHz(crossover), 2) + " Hz is unreachable; γ in (−1, 1) gives phase margins from " +
                        formatFixed(180.0 + phaseHi, 2) + "° to " + formatFixed(180.0 + phaseLo, 2) + "° with α = " + formatFixed(alpha, 3));
    }
    for (int i = 0; i < 200 && hi - lo > 1e-14; ++i) {
      const double mid = 0.5 * (lo + hi);
      const double phase = resetPidPhaseDeg(plantDeg, crossover, resetPidShape(crossover, alpha, mid, ratios));
      (phase > target ? lo : hi) = mid;
    }
    t.parameters = resetPidShape(crossover, alpha, 0.5 * (lo + hi), ratios);
  }
  t.phaseAtCrossoverDeg = resetPidPhaseDeg(plantDeg, crossover, t.parameters);
  const Complex loop = controllerResponse(makeResetPid(t.parameters), crossover) * plant.at(crossover);
  t.parameters.kp = 1.0 / std::abs(loop);
  return t;
}

ResetPidParameters matchHighFrequencyGain(const ResetPidParameters& reset, const Controller& reference,
                                          double highFrequencyProbe) {
  requirePositive(highFrequencyProbe, "high-frequency probe");
  ResetPidParameters p = reset;
  const double own = std::abs(controllerResponse(makeResetPid(reset), highFrequencyProbe));
  const double target = std::abs(controllerResponse(reference, highFrequencyProbe));
  p.kp = reset.kp * target / own;
  return p;
}

}  // namespace resetlab
