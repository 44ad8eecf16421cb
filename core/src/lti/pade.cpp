// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/lti/pade.hpp"

#include <cmath>
#include <string>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"

namespace resetlab {

TransferFunction padeDelay(double delay, int order) {
  if (!(std::isfinite(delay) && delay >= 0.0))
    throw InputError("a delay must be finite and >= 0 s, got " + formatNumber(delay));
  if (order < 1 || order > 10)
    throw InputError("a Padé approximant's order must be from 1 to 10, got " + std::to_string(order));
  if (delay == 0.0) return {};
  // c_0 = 1, c_{k+1} = c_k (m − k) / ((2m − k)(k + 1)); the coefficient of s^k is c_k τ^k.
  Polynomial num(static_cast<std::size_t>(order) + 1), den(num.size());
  double c = 1.0, power = 1.0;
  for (int k = 0; k <= order; ++k) {
    const auto at = static_cast<std::size_t>(order - k);  // highest power first
    den[at] = c * power;
    num[at] = (k % 2 ? -1.0 : 1.0) * c * power;
    c *= static_cast<double>(order - k) / (static_cast<double>(2 * order - k) * (k + 1));
    power *= delay;
  }
  return tf(num, den);
}

}  // namespace resetlab
