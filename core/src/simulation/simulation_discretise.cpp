// SPDX-License-Identifier: GPL-3.0-or-later
/// @file simulation_discretise.cpp
/// The discretisation of the sampled loop (simulation.hpp): the plant by exact ZOH in physical
/// coordinates, the linear blocks of the chain by Tustin, R by the ZOH of its own state equation.
#include <algorithm>
#include <cmath>
#include <string>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/lti/state_space.hpp"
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

// A full-order stage (DESIGN §3.17): the exact ZOH of its state space, in its own coordinates (a
// fitted model's are each mode's share of the position and a rate, rational_model.hpp).
void discretisePlant(const StateSpace& ps, double h, DiscreteLoop& out) {
  const Eigen::Index n = ps.A.rows();
  if (n < 1 || ps.A.cols() != n || ps.B.rows() != n || ps.B.cols() != 1 || ps.C.rows() != 1 || ps.C.cols() != n)
    throw InputError("the stage model must be SISO with a square A, a column B and a row C of its size");
  if (!ps.A.allFinite() || !ps.B.allFinite() || !ps.C.allFinite())
    throw InputError("the stage model must have finite coefficients");
  if (ps.D.size() != 1 || ps.D(0, 0) != 0.0) throw InputError("the plant must be strictly proper");
  const DiscreteStateSpace pd = c2dZoh(ps, h);
  out.ap = pd.A;
  out.bp = pd.B.col(0);
  out.cp = pd.C.row(0).transpose();
}

void discretisePlant(const StageDynamics& plant, double h, DiscreteLoop& out) {
  if (plant.stateSpace) discretisePlant(*plant.stateSpace, h, out);
  else discretisePlant(plant.massSpringDamper, h, out);
}

// The plant delay τ = (D + f)h, D whole samples and 0 ≤ f < 1 (DESIGN §3.12): the force reaching
// the stage at sample k is w_k = (1 − f)·u_{k−D} + f·u_{k−D−1}, the first-order (linear)
// fractional-delay interpolation between the two samples around k − τ/h. The past forces
// u_{k−1} … u_{k−M} (M = D, or D + 1 when f > 0) are appended to the plant state as a shift
// register, so the kernels advance one linear plant and need not know about the delay.
void appendDelay(double delay, double h, DiscreteLoop& out) {
  if (!std::isfinite(delay) || delay < 0.0)
    throw InputError("plant.delay_s must be finite and >= 0, got " + formatNumber(delay));
  const double samples = delay / h;
  // A delay within rounding of a whole number of samples is that number (0.1 ms at 20 kHz is 2).
  const double nearest = std::round(samples);
  const double whole = std::abs(samples - nearest) <= 1e-9 * std::max(1.0, samples) ? nearest : std::floor(samples);
  const double fraction = std::max(0.0, samples - whole) <= 1e-9 * std::max(1.0, samples) ? 0.0 : samples - whole;
  if (whole > 1e6) throw InputError("plant.delay_s is " + formatNumber(delay) + " s, more than 10^6 samples of the loop");
  const auto d = static_cast<Eigen::Index>(whole);
  const Eigen::Index m = fraction > 0.0 ? d + 1 : d;
  if (m == 0) return;
  const Eigen::Index n = out.ap.rows();
  MatrixXd a = MatrixXd::Zero(n + m, n + m);
  VectorXd b = VectorXd::Zero(n + m);
  a.topLeftCorner(n, n) = out.ap;
  const VectorXd bp = out.bp;
  // w_k from u_k (D = 0) or from the register holding u_{k−D}, and f·u_{k−D−1}.
  if (d == 0) b.head(n) = (1.0 - fraction) * bp;
  else a.block(0, n + d - 1, n, 1) = (1.0 - fraction) * bp;
  if (fraction > 0.0) a.block(0, n + d, n, 1) += fraction * bp;
  // The register: u_{k} moves into slot 1, slot j into slot j + 1.
  b[n] = 1.0;
  for (Eigen::Index j = 1; j < m; ++j) a(n + j, n + j - 1) = 1.0;
  out.ap = std::move(a);
  out.bp = b;
  VectorXd cp = VectorXd::Zero(n + m);
  cp.head(n) = out.cp;
  out.cp = std::move(cp);
}

}  // namespace

void requireSampling(double samplingHz) {
  if (!std::isfinite(samplingHz) || samplingHz <= 0.0)
    throw InputError("sampling_hz must be finite and > 0, got " + formatNumber(samplingHz));
}

DiscreteLinearBlock tustinBlock(const TransferFunction& g, double h) {
  const StateSpace s = ss(g);
  DiscreteLinearBlock b;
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

DiscreteLoop discretise(const Controller& controller, const StageDynamics& plant, double plantDelay,
                        double samplingHz) {
  DiscreteLoop d;
  d.controller = discreteController(controller, samplingHz);
  // From the transfer functions, as the frequency domain decides it: a C_pre of s/s is not 1.
  // C_par counts as the discrete controller has it: an element may take a static one into its own
  // output (a HIGS does, discreteController), which leaves the series.
  d.series = isUnity(controller.pre) && (isZero(controller.parallel) || d.controller.parallel.isZero());
  const double h = 1.0 / samplingHz;
  discretisePlant(plant, h, d);
  d.boundedPlantStates = d.ap.rows();
  appendDelay(plantDelay, h, d);
  return d;
}

DiscreteLoop discretise(const DiscreteController& controller, const StageDynamics& plant, double plantDelay) {
  requireSampling(controller.samplingHz);
  const auto check = [](const DiscreteLinearBlock& b, const char* name) {
    const Eigen::Index n = b.order();
    if (b.a.cols() != n || b.b.size() != n || b.c.size() != n)
      throw InputError(std::string("discrete controller: ") + name + " must have A n×n, B and C of n entries, got A " +
                       std::to_string(b.a.rows()) + "×" + std::to_string(b.a.cols()) + ", B " +
                       std::to_string(b.b.size()) + ", C " + std::to_string(b.c.size()));
    if (!b.a.allFinite() || !b.b.allFinite() || !b.c.allFinite() || !std::isfinite(b.d))
      throw InputError(std::string("discrete controller: ") + name + " must have finite coefficients");
  };
  check(controller.pre, "C_pre");
  if (controller.shaping) check(*controller.shaping, "C_s");
  check(controller.parallel, "C_par");
  check(controller.post, "C_pos");
  if (!controller.element && !controller.parallel.isZero())
    throw InputError("discrete controller: C_par must be 0 without an element R");
  DiscreteLoop d;
  d.controller = controller;
  d.series = controller.pre.isUnity() && controller.parallel.isZero();
  const double h = 1.0 / controller.samplingHz;
  discretisePlant(plant, h, d);
  d.boundedPlantStates = d.ap.rows();
  appendDelay(plantDelay, h, d);
  return d;
}

}  // namespace resetlab::detail
