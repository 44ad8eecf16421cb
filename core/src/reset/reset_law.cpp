// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/reset/reset_law.hpp"

#include <algorithm>
#include <cmath>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"

namespace resetlab {

std::string lawName(const ResetLaw& law) {
  if (law.band > 0.0 && law.dwell > 0.0) return "band and dwell";
  if (law.band > 0.0) return "band";
  if (law.dwell > 0.0) return "dwell";
  return "zero crossing";
}

long dwellSamples(double dwell, double samplingHz) {
  const double n = dwell * samplingHz;
  const double nearest = std::round(n);
  return static_cast<long>(std::abs(n - nearest) <= 1e-9 * std::max(1.0, nearest) ? nearest : std::ceil(n));
}

void validateResetLaw(const ResetLaw& law, const std::string& key) {
  if (!std::isfinite(law.band) || law.band < 0.0)
    throw InputError(key + ".band must be a finite number >= 0 (in the trigger signal's units), got " +
                     formatNumber(law.band));
  if (!std::isfinite(law.dwell) || law.dwell < 0.0)
    throw InputError(key + ".dwell_s must be a finite number >= 0 (s), got " + formatNumber(law.dwell));
}

}  // namespace resetlab
