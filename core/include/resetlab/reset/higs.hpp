// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file higs.hpp
/// The hybrid integrator-gain system (HIGS; Deenen, Heertjes, Heemels, Nijmeijer 2017), DESIGN
/// §3.19: state x, output u = x,
///   integrator mode  ẋ = ω_h e   while u stays in the sector between 0 and k_h e,
///   gain mode        u = k_h e   while integrating would leave it (ω_h e² > k_h e ė).
/// Its output is continuous: it switches modes, it never jumps. Its sampled law (the projection
/// form, higs_element.hpp) is u_k = Π_k(u_{k−1} + h ω_h e_k), Π_k the clip to [0, k_h e_k].
/// ω_h in rad/s; k_h dimensionless when e and u share a unit.
#include "resetlab/lti/state_space.hpp"
#include "resetlab/reset/reset_element.hpp"

namespace resetlab {

struct Higs {
  double integratorGain = 1.0;  ///< ω_h, rad/s: ẋ = ω_h e in integrator mode
  double sectorGain = 1.0;      ///< k_h: the sector [0, k_h] and the gain mode u = k_h e

  bool operator==(const Higs&) const = default;
};

/// The HIGS with ω_h and k_h; throws InputError naming `omega_h` or `k_h` unless each is finite
/// and > 0.
Higs higs(double integratorGain, double sectorGain);

/// The mode switch of the DF's sine e = sin θ: integrator mode on [0, γ], gain mode on [γ, π],
/// γ = 2 arctan(k_h ω/ω_h). Radians, in (0, π).
double higsSwitchAngle(const Higs& h, double omega);

/// The nth sinusoidal-input describing function of the HIGS at ω (rad/s, > 0), exactly from its
/// piecewise output u(θ) = (ω_h/ω)(1 − cos θ) on [0, γ], k_h sin θ on [γ, π], odd half-wave
/// symmetric: N_n = b_n + j a_n with b_n, a_n = (2/π)∫₀^π u(θ) {sin, cos}(nθ) dθ for odd n, 0 for
/// even n. n = 1 is the DF of DESIGN §3.19. Throws InputError for n < 1 or ω not finite and > 0.
Complex higsSidf(const Higs& h, double omega, int order = 1);

/// The HIGS in integrator mode only, ω_h/s, as a reset element that never resets (A_ρ = 1): its
/// base linear system for the closed-loop harmonics and the base linear loop.
ResetElement higsIntegrator(const Higs& h);

}  // namespace resetlab
