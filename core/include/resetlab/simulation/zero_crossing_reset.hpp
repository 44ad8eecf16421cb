// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file zero_crossing_reset.hpp
/// The reset element of DESIGN §3.1 as the sampled loop runs it (§3.8): the first implementation
/// of sampled_element.hpp, a HybridElement (hybrid_element.hpp) of
///   flow     the ZOH of its own state equation (linear_flow.hpp), so the reset acts on the
///            physical state: A = e^{A_R h}, B = ∫₀ʰ e^{A_R τ} dτ B_R, C = C_R, D = D_R;
///   trigger  the zero crossing of s (zero_crossing.hpp), s_{−1} = 0;
///   jump     x_r ← A_ρ x_r.
/// Per sample k: if s_k·s_{k−1} < 0, or s_k = 0 ≠ s_{k−1}: x_r ← A_ρ x_r; then
/// u_r = C_R x_r + D_R v_k and x_r ← A x_r + B v_k. h = 1/f_s.
#include <memory>

#include "resetlab/lti/state_space.hpp"
#include "resetlab/reset/reset_element.hpp"
#include "resetlab/simulation/hybrid_element.hpp"
#include "resetlab/simulation/linear_flow.hpp"
#include "resetlab/simulation/sampled_element.hpp"
#include "resetlab/simulation/zero_crossing.hpp"

namespace resetlab {

/// The element of the file comment, with N states (Eigen::Dynamic: any number).
template <int N>
using ZeroCrossingReset = HybridElement<LinearFlow<N>, ZeroCrossingTrigger, MatrixJump<N>>;

/// The flow of R sampled at f_s: the ZOH of (A_R, B_R), with C_R and D_R. N must be R's order or
/// Eigen::Dynamic (precondition); R valid (validate it with resetElement()).
template <int N>
LinearFlow<N> zohFlow(const ResetElement& r, double samplingHz) {
  const DiscreteStateSpace d = c2dZoh(r.baseLinear(), 1.0 / samplingHz);
  LinearFlow<N> flow;
  flow.a = d.A;
  flow.b = d.B.col(0);
  flow.c = r.C_R.row(0).transpose();
  flow.d = r.D_R(0, 0);
  return flow;
}

/// R's jump x_r ← A_ρ x_r (N as for zohFlow).
template <int N>
MatrixJump<N> aRhoJump(const ResetElement& r) {
  return {r.aRho};
}

/// R sampled at f_s, behind the SampledElement interface (one state on fixed sizes). Throws
/// InputError for f_s not finite and > 0 or an inconsistent R (resetElement()).
std::shared_ptr<const SampledElement> zeroCrossingReset(const ResetElement& element, double samplingHz);

}  // namespace resetlab
