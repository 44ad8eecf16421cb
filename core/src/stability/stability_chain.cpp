// SPDX-License-Identifier: GPL-3.0-or-later
/// @file stability_chain.cpp
/// The H_β system of the general chain (stability.hpp): R against the linear rest of the loop,
/// with the shaping filter's output as the reset surface.
#include <algorithm>
#include <string>
#include <vector>

#include "resetlab/base/errors.hpp"
#include "resetlab/stability/stability.hpp"
#include "resetlab/lti/state_space.hpp"

namespace resetlab {

using Eigen::MatrixXd;

namespace {

// R's reset states: the rows of A_ρ that differ from the identity's. Each may mix only reset
// states (x_r⁺ = A_ρ,r x_r), not the states that keep their value.
std::vector<Eigen::Index> resetStateIndices(const ResetElement& r) {
  std::vector<Eigen::Index> out;
  for (Eigen::Index i = 0; i < r.aRho.rows(); ++i) {
    Eigen::RowVectorXd identityRow = Eigen::RowVectorXd::Zero(r.aRho.cols());
    identityRow(i) = 1.0;
    if (r.aRho.row(i) != identityRow) out.push_back(i);
  }
  if (out.empty()) throw InputError("H_beta test: R has no reset state");
  for (Eigen::Index i : out) {
    for (Eigen::Index j = 0; j < r.aRho.cols(); ++j) {
      if (r.aRho(i, j) != 0.0 && std::find(out.begin(), out.end(), j) == out.end()) {
        throw InputError("H_beta test: A_rho row " + std::to_string(i) +
                         " couples the reset state to another state; the test covers x_r+ = A_rho x_r on the reset "
                         "states alone");
      }
    }
  }
  return out;
}

}  // namespace

HBetaSystem hBetaSystem(const Controller& controller, const TransferFunction& plant) {
  if (!controller.resetElement) throw InputError("H_beta test: the controller has no reset element");
  const ResetElement& r = *controller.resetElement;
  const std::vector<Eigen::Index> resetStates = resetStateIndices(r);
  const auto nReset = static_cast<Eigen::Index>(resetStates.size());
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
  s.b0 = MatrixXd::Zero(n, nReset);
  s.c0 = MatrixXd::Zero(nReset, n);
  s.aRho = MatrixXd::Zero(nReset, nReset);
  for (Eigen::Index k = 0; k < nReset; ++k) {
    s.b0(resetStates[k], k) = 1.0;
    s.c0(k, resetStates[k]) = 1.0;  // P_ρ normalised to I
    for (Eigen::Index l = 0; l < nReset; ++l) s.aRho(k, l) = r.aRho(resetStates[k], resetStates[l]);
  }
  s.c1 = MatrixXd::Zero(1, n);
  s.c1.block(0, nr, 1, nn) = shaping.D(0, 0) * lin.C;
  if (ns > 0) s.c1.block(0, nr + nn, 1, ns) = -shaping.C;
  return s;
}

}  // namespace resetlab
