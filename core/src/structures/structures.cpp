// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/structures/structures.hpp"

#include <cmath>
#include <complex>
#include <string>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"

namespace resetlab {

namespace {

using Eigen::MatrixXd;

TransferFunction constant(double k) { return {{k}, {1.0}}; }

// k·[1/s]_γ: A_R = 0, B_R = 1, C_R = k, D_R = 0.
ResetElement resetIntegrator(double gain, double gamma) {
  if (!std::isfinite(gain)) throw InputError("reset integrator gain must be finite, got " + formatNumber(gain));
  return resetElement(MatrixXd::Zero(1, 1), MatrixXd::Constant(1, 1, 1.0), MatrixXd::Constant(1, 1, gain),
                      MatrixXd::Zero(1, 1), MatrixXd::Constant(1, 1, gamma));
}

void requireWeight(double p) {
  if (!(p >= 0.0 && p <= 1.0)) throw InputError("PCI weight p must be in [0, 1], got " + formatNumber(p));
}

// Kp (s/ω_d + 1)/(s/ω_t + 1) · 1/(s/ω_l + 1): the PID without its integral action.
TransferFunction pidWithoutIntegralAction(const PidParameters& p) {
  return p.kp * (lead(p.derivativeCorner, p.tamingCorner) * lowPass(p.lowPassCorner));
}

// The reset-integrator PID: R = pω_i[1/s]_γ, C_par = 1 + (1 − p)ω_i/s.
Controller resetIntegratorPid(const PidParameters& pid, double p, double gamma) {
  Controller c;
  c.resetElement = resetIntegrator(p * pid.integratorCorner, gamma);
  const double linearShare = (1.0 - p) * pid.integratorCorner;
  c.parallel = linearShare == 0.0 ? constant(1.0) : TransferFunction{{1.0, linearShare}, {1.0, 0.0}};
  c.linearPart = pidWithoutIntegralAction(pid);
  return c;
}

double phaseOf(const TransferFunction& g, double omega) { return std::arg(g.at(omega)); }

// The DF of [R ∥ C_par] alone (C_pre = C_pos = 1), with the shaping filter in R's trigger.
Complex resetBlockResponse(const Controller& c, const std::optional<TransferFunction>& shaping, double omega) {
  Controller block = c;
  block.pre = constant(1.0);
  block.linearPart = constant(1.0);
  block.shapingFilter = shaping;
  return controllerResponse(block, omega);
}

}  // namespace

ResetElement resetElementOf(const CglpParameters& p) { return gfore(p.alpha * p.resetCorner, p.gamma); }

TransferFunction leadOf(const CglpParameters& p) { return lead(p.resetCorner, p.tamingCorner); }

Controller makeCglp(const CglpParameters& p, const TransferFunction& linear) {
  Controller c;
  c.resetElement = resetElementOf(p);
  c.linearPart = leadOf(p) * linear;
  return c;
}

Controller makeCglpPid(const CglpPidParameters& p) { return makeCglp(p.cglp, makePid(p.pid).linearPart); }

ResetElement soreElement(double wn, double zeta, double gamma, const std::string& naturalKey,
                         const std::string& dampingKey) {
  if (!(std::isfinite(wn) && wn > 0.0))
    throw InputError(naturalKey + " (the SORE's natural frequency ω_n) must be > 0, got " + formatNumber(wn));
  if (!(std::isfinite(zeta) && zeta > 0.0))
    throw InputError(dampingKey + " (the SORE's damping ζ) must be > 0, got " + formatNumber(zeta));
  Eigen::MatrixXd a(2, 2), b(2, 1), c(1, 2), d = Eigen::MatrixXd::Zero(1, 1);
  a << 0.0, wn, -wn, -2.0 * zeta * wn;
  b << 0.0, wn;
  c << 1.0, 0.0;
  return resetElement(a, b, c, d, gamma * Eigen::MatrixXd::Identity(2, 2));
}

Controller makeClegg(const CleggParameters& p) {
  Controller c;
  c.resetElement = resetIntegrator(p.gain, p.gamma);
  return c;
}

Controller makeFore(const ForeParameters& p) {
  Controller c;
  c.resetElement = gfore(p.corner, p.gamma);
  c.linearPart = constant(p.gain);
  return c;
}

Controller makePci(const PciParameters& p) {
  requireWeight(p.p);
  Controller c;
  c.resetElement = resetIntegrator(p.p * p.gain, 0.0);
  const double linearShare = (1.0 - p.p) * p.gain;
  c.parallel = TransferFunction{{linearShare}, {1.0, 0.0}};
  return c;
}

Controller makeCleggPid(const CleggPidParameters& p) {
  return resetIntegratorPid(p.pid, 1.0, p.gamma);
}

Controller makePciPid(const PciPidParameters& p) {
  requireWeight(p.p);
  return resetIntegratorPid(p.pid, p.p, 0.0);
}

double controllerPhase(const CglpPidParameters& p, double omega, const std::optional<TransferFunction>& shaping) {
  const Controller cglp = makeCglp(p.cglp);
  double phase = std::arg(resetBlockResponse(cglp, shaping, omega)) + phaseOf(leadOf(p.cglp), omega);
  for (const TransferFunction& f : linearFactors(p.pid)) phase += phaseOf(f, omega);
  return phase;
}

double controllerPhase(const CleggPidParameters& p, double omega, const std::optional<TransferFunction>& shaping) {
  const Controller c = makeCleggPid(p);
  return std::arg(resetBlockResponse(c, shaping, omega)) + phaseOf(lead(p.pid.derivativeCorner, p.pid.tamingCorner), omega) +
         phaseOf(lowPass(p.pid.lowPassCorner), omega);
}

double controllerPhase(const PciPidParameters& p, double omega, const std::optional<TransferFunction>& shaping) {
  const Controller c = makePciPid(p);
  return std::arg(resetBlockResponse(c, shaping, omega)) + phaseOf(lead(p.pid.derivativeCorner, p.pid.tamingCorner), omega) +
         phaseOf(lowPass(p.pid.lowPassCorner), omega);
}

}  // namespace resetlab
