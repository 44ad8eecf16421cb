// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/plant/rig.hpp"

#include <cmath>
#include <vector>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"

namespace resetlab {

double Rig::dacStep() const { return dacBits > 0 ? 2.0 * forceLimit / std::ldexp(1.0, dacBits) : 0.0; }

std::string describeRig(const Rig& rig) {
  if (rig.isIdeal()) return "ideal sensor and actuator, no computation delay";
  std::vector<std::string> parts;
  if (rig.sensorResolution > 0.0) parts.push_back(formatNumber(rig.sensorResolution * 1e9) + " nm sensor resolution");
  if (rig.forceLimit > 0.0) parts.push_back("force limit ±" + formatNumber(rig.forceLimit) + " N");
  if (rig.dacBits > 0)
    parts.push_back(std::to_string(rig.dacBits) + "-bit DAC (step " + formatNumber(rig.dacStep()) + " N)");
  if (rig.computationDelay > 0)
    parts.push_back(std::to_string(rig.computationDelay) + " sample" + (rig.computationDelay == 1 ? "" : "s") +
                    " of computation delay");
  std::string text;
  for (const std::string& p : parts) text += (text.empty() ? "" : ", ") + p;
  return text;
}

void validateRig(const Rig& rig, const std::string& key) {
  if (!std::isfinite(rig.sensorResolution) || rig.sensorResolution < 0.0)
    throw InputError(key + ".sensor.resolution_m must be a finite number >= 0 (m; 0: exact), got " +
                     formatNumber(rig.sensorResolution));
  if (!std::isfinite(rig.forceLimit) || rig.forceLimit < 0.0)
    throw InputError(key + ".actuator.force_limit_n must be a finite number >= 0 (N; 0: none), got " +
                     formatNumber(rig.forceLimit));
  if (rig.dacBits < 0 || rig.dacBits > 32)
    throw InputError(key + ".actuator.dac_bits must be in [0, 32] (0: none), got " + std::to_string(rig.dacBits));
  if (rig.dacBits > 0 && rig.forceLimit == 0.0)
    throw InputError(key + ".actuator.dac_bits needs " + key +
                     ".actuator.force_limit_n > 0 (the DAC's range is ±force_limit_n), got no force limit");
  if (rig.computationDelay < 0 || rig.computationDelay > 1000)
    throw InputError(key + ".computation_delay_samples must be in [0, 1000], got " +
                     std::to_string(rig.computationDelay));
}

}  // namespace resetlab
