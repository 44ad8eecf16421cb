// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file second_order_sections.hpp
/// A discrete SISO block as a cascade of second-order sections (biquads), the form most rig
/// runtimes take:
///   H(z) = gain · Π_i (b0_i + b1_i z⁻¹ + b2_i z⁻²) / (1 + a1_i z⁻¹ + a2_i z⁻²).
/// Poles are the eigenvalues of A; zeros those of A − B C/D (D ≠ 0), else the roots of the
/// numerator of tf(). Complex pairs share a section, real roots are paired in order of decreasing
/// real part, an odd order leaves one first-order section (b2 = a2 = 0) last; a block with fewer
/// zeros than poles has the missing ones as delays z⁻¹ (b0 = 0).
#include <array>
#include <vector>

#include "resetlab/simulation/discrete_controller.hpp"
#include "resetlab/lti/transfer_function.hpp"

namespace resetlab {

struct SecondOrderSection {
  std::array<double, 3> b{1.0, 0.0, 0.0};  ///< b0, b1, b2
  std::array<double, 3> a{1.0, 0.0, 0.0};  ///< 1, a1, a2
};

struct SecondOrderSections {
  double gain = 1.0;
  std::vector<SecondOrderSection> sections;  ///< ⌈order/2⌉ of them; none for a static gain
};

/// The sections of `block` (order 0: its gain D and no section).
SecondOrderSections secondOrderSections(const DiscreteLinearBlock& block);

/// H(z) of the cascade at a complex z.
Complex evaluate(const SecondOrderSections& sos, Complex z);

/// H(z) of the state-space block, C (zI − A)⁻¹ B + D.
Complex evaluate(const DiscreteLinearBlock& block, Complex z);

}  // namespace resetlab
