// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/structures/structure_tuning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/lti/loop_metrics.hpp"

namespace resetlab {

namespace {

constexpr double kGammaLow = -1.0 + 1e-9;
constexpr double kGammaHigh = 1.0 - 1e-9;
constexpr int kGammaScan = 64;

void requirePositive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) throw InputError(std::string(what) + " must be > 0, got " + formatNumber(value));
}

void requireGamma(double gamma) {
  if (!(gamma > -1.0 && gamma <= 1.0)) throw InputError("gamma must be in (-1, 1], got " + formatFixed(gamma, 4));
}

// The PID's integral action and low-pass at ω_c, the lead left out (ω_d = ω_t = ω_c: lead = 1).
PidParameters pidShape(double crossover, const TuningRatios& ratios) {
  requirePositive(crossover, "crossover frequency");
  requirePositive(ratios.integrator, "integrator_ratio (ω_c/ω_i)");
  requirePositive(ratios.lowPass, "lowpass_ratio (ω_l/ω_c)");
  PidParameters p;
  p.integratorCorner = crossover / ratios.integrator;
  p.lowPassCorner = crossover * ratios.lowPass;
  p.derivativeCorner = p.tamingCorner = crossover;
  return p;
}

// The lead centred on ω_c that adds φ = −180° + PM − `otherDeg` (everything else at ω_c).
void placeLead(PidParameters& p, double crossover, double phaseMarginDeg, double otherDeg, const std::string& what) {
  if (!std::isfinite(phaseMarginDeg)) throw InputError("phase margin must be finite");
  const double phi = -180.0 + phaseMarginDeg - otherDeg;
  if (!(phi > 0.0 && phi < 90.0)) {
    throw DesignError(what + ": a phase margin of " + formatFixed(phaseMarginDeg, 2) + "° at " +
                      formatFixed(radPerSecToHz(crossover), 2) + " Hz needs a linear lead of " + formatFixed(phi, 2) +
                      "°, but one lead filter gives between 0° and 90° (exclusive)");
  }
  const double sinPhi = std::sin(degToRad(phi));
  const double a = std::sqrt((1.0 + sinPhi) / (1.0 - sinPhi));
  p.derivativeCorner = crossover / a;
  p.tamingCorner = crossover * a;
}

Controller withShaping(Controller c, const std::optional<TransferFunction>& shaping) {
  c.shapingFilter = shaping;
  return c;
}

}  // namespace

double solveGamma(const std::function<double(double)>& phaseDeg, double targetDeg, const std::string& what) {
  if (!std::isfinite(targetDeg)) throw InputError(what + ": the phase target must be finite");
  // From the least reset (γ → 1) down: the first bracket of the target.
  double hi = kGammaHigh, fHi = phaseDeg(hi) - targetDeg;
  double lowest = fHi, highest = fHi;
  if (fHi == 0.0) return hi;
  for (int k = 1; k < kGammaScan; ++k) {
    const double lo = kGammaHigh + (kGammaLow - kGammaHigh) * k / (kGammaScan - 1.0);
    const double fLo = phaseDeg(lo) - targetDeg;
    lowest = std::min(lowest, fLo);
    highest = std::max(highest, fLo);
    if (std::isfinite(fLo) && std::isfinite(fHi) && (fLo > 0.0) != (fHi > 0.0)) {
      double a = lo, b = hi;
      const bool lowPositive = fLo > 0.0;
      for (int i = 0; i < 200 && b - a > 1e-14; ++i) {
        const double mid = 0.5 * (a + b);
        ((phaseDeg(mid) - targetDeg > 0.0) == lowPositive ? a : b) = mid;
      }
      return 0.5 * (a + b);
    }
    hi = lo;
    fHi = fLo;
  }
  throw DesignError(what + ": no γ in (−1, 1) reaches " + formatFixed(targetDeg, 2) + "°; γ gives phases from " +
                    formatFixed(targetDeg + lowest, 2) + "° to " + formatFixed(targetDeg + highest, 2) + "°");
}

double crossoverGain(const Controller& c, const PlantResponse& plant, double crossover) {
  const double loop = std::abs(controllerResponse(c, crossover) * plant.at(crossover));
  if (!(loop > 0.0) || !std::isfinite(loop))
    throw DesignError("the loop gain at the crossover " + formatNumber(radPerSecToHz(crossover)) + " Hz is " +
                      formatNumber(loop) + ", so no gain places the crossover there");
  return 1.0 / loop;
}

Controller withGain(Controller c, double k) {
  c.linearPart = k * c.linearPart;
  return c;
}

double highFrequencyGainFactor(const Controller& own, const Controller& reference, double probe) {
  requirePositive(probe, "high-frequency probe");
  return std::abs(controllerResponse(reference, probe)) / std::abs(controllerResponse(own, probe));
}

ResetPidTuning tuneResetPid(const PlantResponse& plant, double crossover, double phaseMarginDeg,
                            std::optional<double> gamma, double alpha, const TuningRatios& ratios,
                            ResetPlacement placement, const std::optional<TransferFunction>& shaping) {
  if (!shaping) {
    ResetPidTuning t = tuneResetPid(plant, crossover, phaseMarginDeg, gamma, alpha, ratios);
    t.parameters.placement = placement;
    return t;
  }
  // Validation and the unshaped shape first (throws as tuneResetPid for bad ratios and ranges).
  ResetPidTuning t = tuneResetPid(plant, crossover, phaseMarginDeg, gamma.value_or(0.5), alpha, ratios);
  ResetPidParameters p = t.parameters;
  p.placement = placement;
  const double plantDeg = continuousPhaseDeg(plant, crossover);
  const auto phaseDeg = [&](double g) {
    ResetPidParameters q = p;
    q.gamma = g;
    return plantDeg + radToDeg(controllerPhase(q, crossover, shaping));
  };
  if (!gamma) p.gamma = solveGamma(phaseDeg, -180.0 + phaseMarginDeg, "Reset PID with a shaping filter");
  t.phaseAtCrossoverDeg = phaseDeg(p.gamma);
  p.kp = 1.0;
  p.kp = crossoverGain(makeResetPid(p, shaping), plant, crossover);
  t.parameters = p;
  return t;
}

CglpPidTuning tuneCglpPid(const PlantResponse& plant, double crossover, double phaseMarginDeg,
                          const TuningRatios& ratios, const CglpRule& rule, const std::optional<TransferFunction>& shaping) {
  CglpPidTuning t;
  t.parameters.pid = pidShape(crossover, ratios);
  requirePositive(rule.alpha, "alpha");
  requirePositive(rule.resetRatio, "reset_ratio (ω_c/ω_r)");
  requirePositive(rule.tamingRatio, "taming_ratio (ω_t/ω_c)");
  CglpParameters& cglp = t.parameters.cglp;
  cglp.resetCorner = crossover / rule.resetRatio;
  cglp.alpha = rule.alpha;
  cglp.tamingCorner = crossover * rule.tamingRatio;
  const auto cglpPhaseDeg = [&](double g) {
    CglpParameters q = cglp;
    q.gamma = g;
    return radToDeg(std::arg(controllerResponse(withShaping(makeCglp(q), shaping), crossover)));
  };
  if (rule.gamma) {
    requireGamma(*rule.gamma);
    cglp.gamma = *rule.gamma;
  } else {
    cglp.gamma = solveGamma(cglpPhaseDeg, rule.phaseDeg, "CgLp");
  }
  t.cglpPhaseDeg = cglpPhaseDeg(cglp.gamma);
  const double otherDeg =
      continuousPhaseDeg(plant, crossover) + radToDeg(controllerPhase(t.parameters, crossover, shaping));
  placeLead(t.parameters.pid, crossover, phaseMarginDeg, otherDeg, "PID + CgLp");
  t.leadPhaseDeg = -180.0 + phaseMarginDeg - otherDeg;
  t.parameters.pid.kp = 1.0;
  t.parameters.pid.kp = crossoverGain(withShaping(makeCglpPid(t.parameters), shaping), plant, crossover);
  return t;
}

PidParameters tunePidAround(const PlantResponse& plant, double crossover, double phaseMarginDeg,
                            const TuningRatios& ratios, const Controller& block, const std::string& what) {
  PidParameters p = pidShape(crossover, ratios);
  double otherDeg = continuousPhaseDeg(plant, crossover) + radToDeg(std::arg(controllerResponse(block, crossover)));
  for (const TransferFunction& f : linearFactors(p)) otherDeg += radToDeg(std::arg(f.at(crossover)));
  placeLead(p, crossover, phaseMarginDeg, otherDeg, what);
  p.kp = 1.0;
  Controller c = block;
  c.linearPart = block.linearPart * makePid(p).linearPart;
  p.kp = crossoverGain(c, plant, crossover);
  return p;
}

PidParameters tunePidWithIntegralBlock(const PlantResponse& plant, double crossover, double phaseMarginDeg,
                                       const TuningRatios& ratios,
                                       const std::function<Controller(const PidParameters&)>& make,
                                       const std::string& what) {
  PidParameters p = pidShape(crossover, ratios);  // lead = 1 (ω_d = ω_t = ω_c), Kp = 1
  const double otherDeg = continuousPhaseDeg(plant, crossover) + radToDeg(std::arg(controllerResponse(make(p), crossover)));
  placeLead(p, crossover, phaseMarginDeg, otherDeg, what);
  p.kp = 1.0;
  p.kp = crossoverGain(make(p), plant, crossover);
  return p;
}

CleggPidParameters tuneCleggPid(const PlantResponse& plant, double crossover, double phaseMarginDeg,
                                const TuningRatios& ratios, double gamma, const std::optional<TransferFunction>& shaping) {
  requireGamma(gamma);
  CleggPidParameters p{pidShape(crossover, ratios), gamma};
  const double otherDeg = continuousPhaseDeg(plant, crossover) + radToDeg(controllerPhase(p, crossover, shaping));
  placeLead(p.pid, crossover, phaseMarginDeg, otherDeg, "PID with a Clegg integrator");
  p.pid.kp = 1.0;
  p.pid.kp = crossoverGain(withShaping(makeCleggPid(p), shaping), plant, crossover);
  return p;
}

PciPidParameters tunePciPid(const PlantResponse& plant, double crossover, double phaseMarginDeg,
                            const TuningRatios& ratios, double weight, const std::optional<TransferFunction>& shaping) {
  PciPidParameters p{pidShape(crossover, ratios), weight};
  const double otherDeg = continuousPhaseDeg(plant, crossover) + radToDeg(controllerPhase(p, crossover, shaping));
  placeLead(p.pid, crossover, phaseMarginDeg, otherDeg, "PID with a PCI");
  p.pid.kp = 1.0;
  p.pid.kp = crossoverGain(withShaping(makePciPid(p), shaping), plant, crossover);
  return p;
}

ResetChainTuning tuneResetChain(const Controller& blocks, const PlantResponse& plant, double crossover,
                                double phaseMarginDeg, bool gammaForAll, std::optional<double> gamma,
                                std::optional<double> kp) {
  requirePositive(crossover, "crossover frequency");
  if (!blocks.resetElement) throw InputError("tuneResetChain: the chain has no reset element R");
  validate(blocks);
  const auto withGamma = [&](double g) {
    Controller c = blocks;
    const Eigen::Index n = c.resetElement->order();
    c.resetElement->aRho = g * Eigen::MatrixXd::Identity(n, n);
    return c;
  };
  ResetChainTuning t;
  t.controller = blocks;
  if (gammaForAll) {
    if (gamma) {
      requireGamma(*gamma);
      t.gamma = *gamma;
    } else {
      // ∠L_DF(jω_c) continued in γ from the base linear loop, whose phase is continuous in ω.
      const Controller linear = withGamma(1.0);
      const Complex base = controllerResponse(linear, crossover) * plant.at(crossover);
      const std::vector<double> grid = logspace(crossover * 1e-4, crossover, 400);
      std::vector<Complex> values(grid.size());
      for (std::size_t i = 0; i < grid.size(); ++i) values[i] = controllerResponse(linear, grid[i]) * plant.at(grid[i]);
      const double baseDeg = radToDeg(unwrappedPhase(values).back());
      const auto phaseDeg = [&](double g) {
        return baseDeg + radToDeg(std::arg(controllerResponse(withGamma(g), crossover) * plant.at(crossover) / base));
      };
      // The target −180° + PM taken in the 360° turn of the base phase.
      double target = -180.0 + phaseMarginDeg;
      target += 360.0 * std::round((baseDeg - target) / 360.0);
      t.gamma = solveGamma(phaseDeg, target, "reset chain");
    }
    t.controller = withGamma(*t.gamma);
  }
  if (kp) {
    requirePositive(*kp, "kp");
    t.kp = *kp;
  } else {
    t.kp = crossoverGain(t.controller, plant, crossover);
  }
  t.controller = withGain(t.controller, t.kp);
  return t;
}

}  // namespace resetlab
