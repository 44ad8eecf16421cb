// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file reset_law.hpp
/// When a reset element's trigger fires (DESIGN §3.18), as a value the controller carries with its
/// reset element: the zero crossing of §3.8 (band δ = 0, dwell Δ = 0, the default), a reset band
/// δ ≥ 0 (reset when the trigger signal s enters [−δ, δ] from outside, or jumps across it), time
/// regularisation with a dwell Δ ≥ 0 (a reset is dropped unless ⌈Δ f_s⌉ samples have passed since
/// the last one), or both. δ is in the units of the trigger signal (the error, m, for the paper's
/// Reset PID; C_s v with a shaping filter); Δ in seconds. The sampled form is
/// reset_law_trigger.hpp; the amplitude-dependent DF of the band is bandDescribingFunction.
#include <string>

namespace resetlab {

struct ResetLaw {
  double band = 0.0;   ///< δ, in the trigger signal's units; 0: the zero crossing
  double dwell = 0.0;  ///< Δ, s; 0: no time regularisation

  bool isZeroCrossing() const { return band == 0.0 && dwell == 0.0; }
  bool operator==(const ResetLaw&) const = default;
};

/// "zero crossing", "band", "dwell" or "band and dwell": which law it is.
std::string lawName(const ResetLaw& law);

/// The dwell in whole samples at f_s, ⌈Δ f_s⌉ (a product within 1e−9 of an integer counts as
/// that integer, so that 1 ms at 20 kHz is 20 samples, not 21).
long dwellSamples(double dwell, double samplingHz);

/// Throws InputError naming `key` (e.g. "controllers[1].reset_law") unless δ and Δ are finite
/// and ≥ 0.
void validateResetLaw(const ResetLaw& law, const std::string& key);

}  // namespace resetlab
