// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file band_describing_function.hpp
/// The describing function of a reset element with a reset band δ (DESIGN §3.18). For a sine of
/// amplitude A_s > δ at the trigger, the resets fall where it enters [−δ, δ], asin(δ/A_s) ahead of
/// its zero crossings, so the HOSIDF is the shaped-trigger one of §3.13 (shapedSidf) at
///   φ = −∠C_s(jω) − asin(δ/A_s),   A_s = A·|C_pre(jω)|·|C_s(jω)|  (C_s = 1 without a filter),
/// with A the amplitude of the controller's input e. It depends on the amplitude: a band is not
/// a linear filter. For A_s ≤ δ the trigger never leaves the band, R never resets, and its H₁ is
/// the base linear R_bl(jω) (its higher orders 0). A dwell Δ shorter than half a period (π/ω)
/// drops none of the two resets a period, so it leaves the DF as it is; a longer one drops resets
/// and the DF no longer holds (the counted resets per period of the identification say so).
/// ω in rad/s.
#include "resetlab/reset/controller.hpp"

namespace resetlab {

/// H_n of `element` with band δ ≥ 0 at a trigger amplitude A_s > 0, its trigger otherwise turned
/// by `shapingPhase` (−∠C_s, 0 without a filter). δ = 0 is shapedSidf(element, ω, n, φ).
/// Throws InputError for n < 1, ω not finite and > 0, δ < 0, A_s not finite and > 0.
Complex bandSidf(const ResetElement& element, double omega, int order, double band, double triggerAmplitude,
                 double shapingPhase = 0.0);

/// The phase by which the band advances the resets, asin(δ/A_s) (radians; π/2 for A_s ≤ δ, where
/// there is no reset at all).
double bandPhaseLead(double band, double triggerAmplitude);

/// The controller response of controllerResponse() with R's H_n from bandSidf, for an input e of
/// amplitude A (the controller's `resetLaw.band` in its trigger's units). A controller without a
/// band, or without R, is controllerResponse(c, ω, n) itself.
Complex controllerResponseAt(const Controller& c, double omega, double amplitude, int order = 1);

}  // namespace resetlab
