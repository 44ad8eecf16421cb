// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file rig.hpp
/// The sensor, the actuator and the computation of the rig, as the sampled loop sees them (DESIGN
/// §3.17). Per sample k, extending simulation.hpp:
///   1. y_meas = Q_s(y_k + n_k), Q_s(v) = q_s·round(v/q_s) for a resolution q_s > 0 (round half
///      away from zero, as C's `round`);
///   2. e_k = r_k − y_meas, then the controller and its reset law;
///   3. u_cmd = controller output + feedforward; u_dac = Q_u(sat(u_cmd)): saturation at ±u_max,
///      and with DAC bits b the quantiser of step Δ = 2u_max/2^b;
///   4. the plant receives u_dac from d_c samples earlier (u before sample 0 is 0), then the plant
///      delay as today.
/// Everything is off by default (q_s = 0, u_max = 0, b = 0, d_c = 0), and off is the loop of
/// simulation.hpp exactly. Units: m, N, samples.
#include <string>

namespace resetlab {

struct Rig {
  double sensorResolution = 0.0;  ///< q_s, m; 0: the position is read exactly
  double forceLimit = 0.0;        ///< u_max, N; 0: no saturation
  int dacBits = 0;                ///< b; 0: no DAC quantisation (needs a force limit)
  int computationDelay = 0;       ///< d_c, whole samples

  bool isIdeal() const { return sensorResolution == 0.0 && forceLimit == 0.0 && dacBits == 0 && computationDelay == 0; }
  /// Δ = 2u_max/2^b, or 0 without DAC bits.
  double dacStep() const;
  bool operator==(const Rig&) const = default;
};

/// "ideal sensor and actuator", or e.g. "1 nm encoder, ±50 N force limit, 16-bit DAC, 1 sample of
/// computation delay": what ran, for the report's scenario text.
std::string describeRig(const Rig& rig);

/// Throws InputError naming `key` + ".sensor.resolution_m" etc. (key: "scenario") unless q_s and
/// u_max are finite and ≥ 0, b ∈ [0, 32] (and > 0 only with u_max > 0), d_c ∈ [0, 1000].
void validateRig(const Rig& rig, const std::string& key);

}  // namespace resetlab
