// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/reset/controller.hpp"

#include <cmath>
#include <complex>

#include "resetlab/base/errors.hpp"
#include "resetlab/lti/state_space.hpp"

namespace resetlab {

namespace {

TransferFunction product(const std::vector<TransferFunction>& factors) {
  TransferFunction g;
  for (const TransferFunction& f : factors) g = g * f;
  return g;
}

double phaseOf(const std::vector<TransferFunction>& factors, double omega) {
  double phase = 0.0;
  for (const TransferFunction& f : factors) phase += std::arg(f.at(omega));
  return phase;
}

void validateBlock(const TransferFunction& g, const char* name) {
  const TransferFunction normalised = tf(g.num, g.den);  // throws for non-finite or zero denominators
  if (!normalised.isProper())
    throw InputError(std::string("controller: ") + name + " must be proper (degree of num <= degree of den)");
}

}  // namespace

bool hasElement(const Controller& c) { return c.resetElement.has_value() || c.higs.has_value(); }

const char* elementEvents(const Controller& c, bool brief) {
  if (!c.higs) return "resets";
  return brief ? "switches" : "switches to gain mode";
}

Complex elementHarmonic(const Controller& c, double omega, int order) {
  if (c.higs) return higsSidf(*c.higs, omega, order);
  if (!c.shapingFilter) return sidf(*c.resetElement, omega, order);
  return shapedSidf(*c.resetElement, omega, order, shapingPhase(*c.shapingFilter, omega));
}

ResetElement elementBaseLinear(const Controller& c) {
  if (c.higs) return higsIntegrator(*c.higs);
  ResetElement r = *c.resetElement;
  r.aRho.setIdentity();
  return r;
}

Controller baseLinearTwin(const Controller& c) {
  if (!hasElement(c)) return c;
  Controller twin = c;
  twin.resetElement = elementBaseLinear(c);
  twin.higs.reset();
  return twin;
}

bool Controller::isSeries() const { return isUnity(pre) && isZero(parallel) && !shapingFilter; }

void validate(const Controller& c) {
  validateBlock(c.pre, "C_pre");
  validateBlock(c.linearPart, "C_pos");
  validateBlock(c.parallel, "C_par");
  if (c.shapingFilter) validateBlock(*c.shapingFilter, "the shaping filter C_s");
  if (c.higs) {
    if (c.resetElement) throw InputError("controller: R is either a reset element or a HIGS, not both");
    if (c.shapingFilter) throw InputError("controller: a HIGS has no trigger, so it takes no shaping filter");
    (void)higs(c.higs->integratorGain, c.higs->sectorGain);  // throws naming omega_h or k_h
    return;
  }
  if (!c.resetElement) {
    if (!isZero(c.parallel)) throw InputError("controller: C_par must be 0 without a reset element R");
    if (c.shapingFilter) throw InputError("controller: a shaping filter needs a reset element R to trigger");
    return;
  }
  const ResetElement& r = *c.resetElement;
  resetElement(r.A_R, r.B_R, r.C_R, r.D_R, r.aRho);  // throws on inconsistent or non-finite matrices
}

std::vector<TransferFunction> linearFactors(const PidParameters& p) {
  return {integralAction(p.integratorCorner), lead(p.derivativeCorner, p.tamingCorner), lowPass(p.lowPassCorner)};
}

std::vector<TransferFunction> linearFactors(const ResetPidParameters& p) {
  return {integralAction(p.integratorCorner), zero(p.derivativeCorner), lowPass(p.lowPassCorner)};
}

ResetElement resetElementOf(const ResetPidParameters& p) { return gfore(p.alpha * p.derivativeCorner, p.gamma); }

Controller makePid(const PidParameters& p) {
  Controller c;
  c.linearPart = p.kp * product(linearFactors(p));
  return c;
}

Controller makeResetPid(const ResetPidParameters& p) {
  Controller c;
  c.resetElement = resetElementOf(p);
  if (p.placement == ResetPlacement::BeforeLinearPart) {
    c.linearPart = p.kp * product(linearFactors(p));
  } else {
    c.pre = product(linearFactors(p));
    c.linearPart = tf({p.kp}, {1.0});
  }
  return c;
}

Controller makeResetPid(const ResetPidParameters& p, const std::optional<TransferFunction>& shaping) {
  Controller c = makeResetPid(p);
  c.shapingFilter = shaping;
  return c;
}

double controllerPhase(const PidParameters& p, double omega) { return phaseOf(linearFactors(p), omega); }

double controllerPhase(const ResetPidParameters& p, double omega) {
  return std::arg(describingFunction(resetElementOf(p), omega)) + phaseOf(linearFactors(p), omega);
}

double controllerPhase(const ResetPidParameters& p, double omega, const std::optional<TransferFunction>& shaping) {
  if (!shaping) return controllerPhase(p, omega);
  const double phi = shapingPhase(*shaping, omega);
  return std::arg(shapedSidf(resetElementOf(p), omega, 1, phi)) + phaseOf(linearFactors(p), omega);
}

Complex controllerResponse(const Controller& c, double omega, int order) {
  if (order < 1) throw InputError("response order must be >= 1, got " + std::to_string(order));
  if (!hasElement(c)) {
    if (order != 1) return Complex(0.0);
    return isUnity(c.pre) ? c.linearPart.at(omega) : c.linearPart.at(omega) * c.pre.at(omega);
  }
  if (c.isSeries() && c.resetElement) return sidf(*c.resetElement, omega, order) * c.linearPart.at(order * omega);
  const Complex h = elementHarmonic(c, omega, order);
  const Complex pre = c.pre.at(omega);
  if (order == 1) return c.linearPart.at(omega) * (h + c.parallel.at(omega)) * pre;
  if (order % 2 == 0) return Complex(0.0);
  return c.linearPart.at(order * omega) * h * std::polar(std::abs(pre), order * std::arg(pre));
}

TransferFunction baseLinearTransferFunction(const Controller& c) {
  if (!hasElement(c)) return isUnity(c.pre) ? c.linearPart : c.linearPart * c.pre;
  const StateSpace base = elementBaseLinear(c).baseLinear();
  if (c.isSeries() && base.order() == 1) {
    // c(s − a)⁻¹ b + d = (d s + (cb − d a))/(s − a)
    const double a = base.A(0, 0), b = base.B(0, 0), cc = base.C(0, 0), d = base.D(0, 0);
    return tf({d, cc * b - d * a}, {1.0, -a}) * c.linearPart;
  }
  return minreal(c.linearPart * (tf(base) + c.parallel) * c.pre);
}

}  // namespace resetlab
