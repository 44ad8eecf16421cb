// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file discrete_controller.hpp
/// A controller of controller.hpp as the sampled loop runs it (simulation.hpp): the chain
/// e → C_pre → v → [R ∥ C_par] → C_pos → u, its linear blocks discretised by Tustin and R a
/// sampled element (sampled_element.hpp; for the reset element of DESIGN §3.1 the ZOH of its own
/// state equation), by the very functions the simulation uses. Per sample k:
///   v_k = C_pre(e)_k;  s_k = C_s(v)_k (v_k without a shaping filter);
///   R's step from v_k and s_k: its trigger, its jump, then its flow (sampled_element.hpp) — for
///     the reset element: if s_k·s_{k−1} < 0, or s_k = 0 ≠ s_{k−1}: x_r ← A_ρ x_r
///     (resetCondition, s_{−1} = 0); u_r = C_R x_r + D_R v_k;  x_r ← A_R,d x_r + B_R,d v_k;
///   w_k = u_r + C_par(v)_k  (w_k = v_k without R);  u_k = C_pos(w)_k,
/// each linear block giving its output from its state and input of sample k before its state
/// advances with that input. Matrices are in the discrete time of h = 1/f_s.
#include <memory>
#include <optional>

#include <Eigen/Dense>

#include "resetlab/reset/controller.hpp"
#include "resetlab/simulation/sampled_element.hpp"

namespace resetlab {

/// A SISO linear block in discrete time: x⁺ = A x + B v, w = C x + D v (order 0: w = D v).
struct DiscreteLinearBlock {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(0, 0);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(0);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(0);  ///< the output row, stored as a column
  double d = 0.0;

  Eigen::Index order() const { return a.rows(); }
  bool isUnity() const { return order() == 0 && d == 1.0; }
  bool isZero() const { return order() == 0 && d == 0.0; }
  /// One sample: returns w = C x + D v, then x ← A x + B v, with `scratch` (x's size) for the
  /// update so that nothing is allocated.
  double step(Eigen::VectorXd& x, Eigen::VectorXd& scratch, double v) const {
    if (order() == 0) return d * v;
    const double w = c.dot(x) + d * v;
    scratch.noalias() = a * x;
    scratch.noalias() += b * v;
    x.swap(scratch);
    return w;
  }
};

/// The sampled chain of the file comment.
struct DiscreteController {
  double samplingHz = 0.0;
  DiscreteLinearBlock pre;                        ///< C_pre
  std::optional<DiscreteLinearBlock> shaping;     ///< C_s on R's trigger
  std::shared_ptr<const SampledElement> element;  ///< R; null for a linear controller
  DiscreteLinearBlock parallel;                   ///< C_par
  DiscreteLinearBlock post;                       ///< C_pos

  /// Every state of the chain: C_pre, C_s, R, C_par and C_pos.
  Eigen::Index stateCount() const;
};

/// The controller as simulateClosedLoop discretises it, R the reset element of its ResetElement
/// with its reset law (reset_law_element.hpp; the zero crossing of zero_crossing_reset.hpp unless
/// the controller sets another). Throws InputError for f_s not finite and > 0 or an
/// invalid controller (validate(Controller)).
DiscreteController discreteController(const Controller& controller, double samplingHz);

}  // namespace resetlab
