// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/controller.hpp"

#include "resetlab/errors.hpp"

namespace resetlab {

Controller makePid(const PidParameters& p) {
  Controller c;
  c.kind = ControllerKind::Pid;
  c.linearPart = p.kp * (integralAction(p.integratorCorner) * lead(p.derivativeCorner, p.tamingCorner) *
                         lowPass(p.lowPassCorner));
  return c;
}

Controller makeResetPid(const ResetPidParameters& p) {
  Controller c;
  c.kind = ControllerKind::ResetPid;
  c.resetElement = gfore(p.alpha * p.derivativeCorner, p.gamma);
  c.linearPart = p.kp * (integralAction(p.integratorCorner) * zero(p.derivativeCorner) * lowPass(p.lowPassCorner));
  return c;
}

Complex controllerResponse(const Controller& c, double omega, int order) {
  if (order < 1) throw InputError("response order must be >= 1, got " + std::to_string(order));
  if (!c.resetElement) return order == 1 ? c.linearPart.at(omega) : Complex(0.0);
  return sidf(*c.resetElement, omega, order) * c.linearPart.at(order * omega);
}

TransferFunction baseLinearTransferFunction(const Controller& c) {
  if (!c.resetElement) return c.linearPart;
  const StateSpace base = c.resetElement->baseLinear();
  if (base.order() != 1) throw InputError("base linear transfer function needs a one-state reset element");
  // c(s − a)⁻¹ b + d = (d s + (cb − d a))/(s − a)
  const double a = base.A(0, 0), b = base.B(0, 0), cc = base.C(0, 0), d = base.D(0, 0);
  return tf({d, cc * b - d * a}, {1.0, -a}) * c.linearPart;
}

}  // namespace resetlab
