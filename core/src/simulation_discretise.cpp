// SPDX-License-Identifier: GPL-3.0-or-later
/// @file simulation_discretise.cpp
/// The discretisation of the sampled loop (simulation.hpp): the plant by exact ZOH in physical
/// coordinates, the linear blocks of the chain by Tustin, R by the ZOH of its own state equation.
#include <cmath>

#include "resetlab/errors.hpp"
#include "resetlab/format.hpp"
#include "resetlab/state_space.hpp"
#include "simulation_loop.hpp"

namespace resetlab::detail {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Exact ZOH of the plant, then the similarity transform T = [C; CA; …; CA^{n−1}] (the observability
// matrix) so that the plant state is [y, ẏ, …]: for the all-pole mass-spring-damper CB = 0, so
// these are position and velocity. ZOH commutes with a similarity transform, so the discrete
// transfer function is unchanged.
void discretisePlant(const MassSpringDamper& plant, double h, DiscreteLoop& out) {
  validate(plant);
  const StateSpace ps = ss(plant.transferFunction());
  if (ps.D(0, 0) != 0.0) throw InputError("the plant must be strictly proper");
  const DiscreteStateSpace pd = c2dZoh(ps, h);
  const Eigen::Index n = ps.order();
  MatrixXd obs(n, n);
  MatrixXd row = ps.C;
  for (Eigen::Index i = 0; i < n; ++i) {
    obs.row(i) = row;
    row = row * ps.A;
  }
  const Eigen::FullPivLU<MatrixXd> lu(obs);
  if (lu.isInvertible()) {
    out.ap = obs * pd.A * lu.inverse();
    out.bp = obs * pd.B;
    out.cp = VectorXd::Unit(n, 0);  // C T⁻¹ = e₁ᵀ since the first row of T is C
  } else {
    out.ap = pd.A;
    out.bp = pd.B;
    out.cp = pd.C.transpose();
  }
}

}  // namespace

void requireSampling(double samplingHz) {
  if (!std::isfinite(samplingHz) || samplingHz <= 0.0)
    throw InputError("sampling_hz must be finite and > 0, got " + formatNumber(samplingHz));
}

DiscreteBlock tustinBlock(const TransferFunction& g, double h) {
  const StateSpace s = ss(g);
  DiscreteBlock b;
  if (s.order() == 0) {
    b.d = s.D(0, 0);
    return b;
  }
  const DiscreteStateSpace d = c2dTustin(s, h);
  b.a = d.A;
  b.b = d.B.col(0);
  b.c = d.C.row(0).transpose();
  b.d = d.D(0, 0);
  return b;
}

DiscreteLoop discretise(const Controller& controller, const MassSpringDamper& plant, double samplingHz) {
  requireSampling(samplingHz);
  validate(controller);
  const double h = 1.0 / samplingHz;
  DiscreteLoop d;
  discretisePlant(plant, h, d);
  const StateSpace cs = ss(controller.linearPart);
  if (cs.order() == 0) {
    d.ac = MatrixXd::Zero(0, 0);
    d.bc = MatrixXd::Zero(0, 1);
    d.cc = VectorXd::Zero(0);
    d.dc = cs.D(0, 0);
  } else {
    const DiscreteStateSpace cd = c2dTustin(cs, h);
    d.ac = cd.A;
    d.bc = cd.B;
    d.cc = cd.C.transpose();
    d.dc = cd.D(0, 0);
  }
  if (controller.resetElement) {
    const ResetElement& re = *controller.resetElement;
    const DiscreteStateSpace rd = c2dZoh(re.baseLinear(), h);
    d.hasReset = true;
    d.ar = rd.A;
    d.br = rd.B;
    d.cr = re.C_R.transpose();
    d.dr = re.D_R(0, 0);
    d.aRho = re.aRho;
  } else {
    d.ar = MatrixXd::Zero(0, 0);
    d.br = MatrixXd::Zero(0, 1);
    d.cr = VectorXd::Zero(0);
    d.aRho = MatrixXd::Zero(0, 0);
  }
  d.series = isUnity(controller.pre) && isZero(controller.parallel);
  // Also for a series loop: one the series kernel cannot take (a shaping filter of order > 2)
  // runs on the chain kernel.
  d.pre = tustinBlock(controller.pre, h);
  d.parallel = tustinBlock(controller.parallel, h);
  if (controller.shapingFilter) d.shaping = tustinBlock(*controller.shapingFilter, h);
  return d;
}

}  // namespace resetlab::detail
