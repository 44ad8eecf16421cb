// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file pade.hpp
/// The Padé approximant of a delay, for the certificates that need a finite state space of a
/// stage with a delay: e^{−sτ} ≈ Σ_k (−1)^k c_k (sτ)^k / Σ_k c_k (sτ)^k, k = 0…m, with
/// c_k = (2m − k)! m! / ((2m)! k! (m − k)!). It is all-pass (|·| = 1 at every ω), and its phase
/// follows −ωτ closely while ωτ stays well below m (python-control's `pade`).
#include "resetlab/lti/transfer_function.hpp"

namespace resetlab {

/// The approximant of order m ∈ [1, 10] of e^{−sτ} (τ ≥ 0, s; τ = 0 gives 1). Throws InputError
/// otherwise.
TransferFunction padeDelay(double delay, int order);

}  // namespace resetlab
