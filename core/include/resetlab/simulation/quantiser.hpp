// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file quantiser.hpp
/// The quantiser Q(v) = q·round(v/q) of rig.hpp (round half away from zero, as C's `round`),
/// bit for bit, without its division, libm call or integer conversion on the usual sample: with z = v·(1/q) (the
/// reciprocal rounded once), |z − fl(v/q)| ≤ 3u|z| (u = 2⁻⁵³), so where z lies farther than
/// 2⁻⁵⁰|z| from every half-integer, fl(v/q) lies in the same open interval (m − ½, m + ½) as z and
/// rounds to the same m. Elsewhere (a tie or nearly, |z| ≥ 2⁵¹, NaN, a reciprocal not normal) it
/// takes q·round(v/q) itself.
#include <cmath>
#include <cstdint>

namespace resetlab::detail {

struct Quantiser {
  double step = 0.0;     ///< q > 0
  double inverse = 0.0;  ///< fl(1/q)
  bool fast = false;     ///< 1/q is a normal number
  static constexpr double kShift = 0x1.8p52;  ///< 1.5·2⁵²

  Quantiser() = default;
  explicit Quantiser(double q) : step(q), inverse(q > 0.0 ? 1.0 / q : 0.0), fast(q > 0.0 && std::isnormal(inverse)) {}

  double operator()(double v) const {
    const double z = v * inverse;
    const double a = std::abs(z);
    if (fast & (a < 0x1p51)) {
      // The integer nearest z for |z| < 2⁵¹ by two roundings of the current mode (to nearest):
      // z + 1.5·2⁵² has unit spacing, so it lands on that integer plus 1.5·2⁵², exactly
      // removable (ties go to even, and ties take the exact path below). The sign of z is kept
      // (−0), as `round` keeps it.
      const double n = std::copysign((z + kShift) - kShift, z);
      if (0.5 - std::abs(z - n) > 0x1p-50 * a) return step * n;
    }
    return step * std::round(v / step);
  }
};

}  // namespace resetlab::detail
