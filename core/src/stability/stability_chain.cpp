// SPDX-License-Identifier: GPL-3.0-or-later
/// @file stability_chain.cpp
/// The H_β system of the general chain (stability.hpp): R against the linear rest of the loop,
/// with the shaping filter's output as the reset surface.
#include <string>

#include "resetlab/base/errors.hpp"
#include "resetlab/stability/stability.hpp"
#include "resetlab/lti/state_space.hpp"

namespace resetlab {

using Eigen::MatrixXd;

namespace {

// The index of R's one reset state: the only row of A_ρ that differs from the identity, and
// that row diagonal.
Eigen::Index resetStateIndex(const ResetElement& r) {
  if (r.resetStateCount() != 1)
    throw InputError("H_beta test: R must have exactly one reset state, it has " + std::to_string(r.resetStateCount()));
  for (Eigen::Index i = 0; i < r.aRho.rows(); ++i) {
    for (Eigen::Index j = 0; j < r.aRho.cols(); ++j) {
      if (j == i) continue;
      if (r.aRho(i, j) != 0.0) {
        throw InputError("H_beta test: A_rho row " + std::to_string(i) +
                         " couples the reset state to another state; the test covers x_r+ = gamma x_r");
      }
    }
    if (r.aRho(i, i) != 1.0) return i;
  }
  throw InputError("H_beta test: R has no reset state");  // unreachable: resetStateCount() == 1
}

}  // namespace

HBetaSystem hBetaSystem(const Controller& controller, const TransferFunction& plant) {
  if (!controller.resetElement) throw InputError("H_beta test: the controller has no reset element");
  const ResetElement& r = *controller.resetElement;
  const Eigen::Index i = resetStateIndex(r);
  // R strictly proper; its feed-through joins C_par.
  const TransferFunction parallel = controller.parallel + tf({r.D_R(0, 0)}, {1.0});
  const TransferFunction loop = controller.pre * plant * controller.linearPart;
  const StateSpace lin = ss(minreal(feedback(loop, parallel)));  // L_eff, from u_r to −v, minimal
  if (lin.D(0, 0) != 0.0) throw InputError("H_beta test needs C_pre·P·C_pos strictly proper");
  const StateSpace shaping = ss(controller.shapingFilter.value_or(TransferFunction{}));
  const Eigen::Index nr = r.order(), nn = lin.order(), ns = shaping.order(), n = nr + nn + ns;
  HBetaSystem s;
  s.aCl = MatrixXd::Zero(n, n);
  s.aCl.block(0, 0, nr, nr) = r.A_R;
  s.aCl.block(0, nr, nr, nn) = -r.B_R * lin.C;
  s.aCl.block(nr, 0, nn, nr) = lin.B * r.C_R;
  s.aCl.block(nr, nr, nn, nn) = lin.A;
  if (ns > 0) {
    s.aCl.block(nr + nn, nr, ns, nn) = -shaping.B * lin.C;
    s.aCl.block(nr + nn, nr + nn, ns, ns) = shaping.A;
  }
  s.b0 = MatrixXd::Zero(n, 1);
  s.b0(i, 0) = 1.0;
  s.c0 = MatrixXd::Zero(1, n);
  s.c0(0, i) = 1.0;  // P_ρ normalised to 1
  s.c1 = MatrixXd::Zero(1, n);
  s.c1.block(0, nr, 1, nn) = shaping.D(0, 0) * lin.C;
  if (ns > 0) s.c1.block(0, nr + nn, 1, ns) = -shaping.C;
  return s;
}

}  // namespace resetlab
