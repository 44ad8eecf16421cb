// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file rational_model.hpp
/// A full-order rational model of the stage in pole–residue form (DESIGN §3.17):
///   G(s) = Σ_k r_k/(s − p_k) + d,
/// from force (N) to position (m), rad/s inside. A complex pole stands for its conjugate pair: it is
/// stored once, with Im p > 0, and its residue r stands for (r, r̄); a real pole has a real residue.
/// The delay is not part of it (the stage keeps it apart, as the vector fit does).
#include <optional>
#include <vector>

#include "resetlab/base/units.hpp"
#include "resetlab/lti/state_space.hpp"

namespace resetlab {

struct PoleResidueModel {
  std::vector<Complex> poles;     ///< real poles (Im = 0) and one pole of each pair (Im > 0), rad/s
  std::vector<Complex> residues;  ///< r_k, one per entry of `poles` (real for a real pole)
  double direct = 0.0;            ///< d, m/N

  /// The number of states: one per real pole, two per pair.
  int order() const;
  /// Every pole, each pair as p and p̄.
  std::vector<Complex> allPoles() const;
  /// True if every pole has Re p < 0.
  bool stable() const;
  /// G(jω), ω in rad/s.
  Complex at(double omega) const;
  /// A real realisation, block diagonal: a real pole is ẋ = p x + r u; a pair, with
  /// r/(s − p) + r̄/(s − p̄) = (b₁s + b₀)/(s² + a₁s + a₀), is the observer form
  /// A = [−a₁ 1; −a₀ 0], B = [b₁; b₀]; y = Σ (first state of each block) + d u. Each block's first
  /// state is that mode's share of the position (m), the second one rate-like (m/s), so the
  /// sampled loop's divergence bound applies to them as to the mass-spring-damper's [y, ẏ].
  StateSpace stateSpace() const;

  bool operator==(const PoleResidueModel&) const = default;
};

/// The partial fractions of a strictly proper G(s) with simple poles: p_k the roots of the
/// denominator, r_k = num(p_k)/den′(p_k). Empty if G is not strictly proper or two poles lie within
/// 10⁻⁶ (relative) of each other (a double pole, such as a free mass's 1/s², has no such form).
std::optional<PoleResidueModel> poleResidueModel(const TransferFunction& g);

}  // namespace resetlab
