// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/base/format.hpp"

#include <cmath>
#include <cstdio>

namespace resetlab {

std::string formatNumber(double value, int significant) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant, value);
  return buffer;
}

std::string formatPlain(double value, int significant) {
  const double magnitude = std::abs(value);
  if (std::isfinite(value) && magnitude >= std::pow(10.0, significant) && magnitude < 1e7) return formatFixed(value, 0);
  return formatNumber(value, significant);
}

std::string formatFixed(double value, int decimals) {
  char buffer[512];  // %.*f of 1e300 needs 300 digits
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string formatNanometres(double metres, int decimals) { return formatFixed(metres * 1e9, decimals); }

}  // namespace resetlab
