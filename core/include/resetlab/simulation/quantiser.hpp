// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file quantiser.hpp
/// The quantiser Q(v) = q·round(v/q) of rig.hpp (round half away from zero, as C's `round`),
/// bit for bit, without its division and libm call on the usual sample: with z = v·(1/q) (the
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

  Quantiser() = default;
  explicit Quantiser(double q) : step(q), inverse(q > 0.0 ? 1.0 / q : 0.0), fast(q > 0.0 && std::isnormal(inverse)) {}

  double operator()(double v) const {
    const double z = v * inverse;
    const double a = std::abs(z);
    if (fast & (a < 0x1p51)) {
      // round(z) for |z| < 2⁵²: truncate z + sign(z)·pred(½), with the sign of z kept (−0).
      const double n = std::copysign(
          static_cast<double>(static_cast<std::int64_t>(z + std::copysign(0x1.fffffffffffffp-2, z))), z);
      if (0.5 - std::abs(z - n) > 0x1p-50 * a) return step * n;
    }
    return step * std::round(v / step);
  }
};

}  // namespace resetlab::detail
