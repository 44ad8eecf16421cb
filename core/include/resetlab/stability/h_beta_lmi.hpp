// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file h_beta_lmi.hpp
/// The H_β condition for n_r reset states as a linear matrix inequality (Beker, Hollot, Chait,
/// Han, Automatica 2004; DESIGN §3.19). With the closed-loop states of an HBetaSystem
/// (stability.hpp), B₀ = E_I selecting the n_r reset states and c₁ the row that β multiplies (the
/// reset surface; C_p of the plant output for the paper's series form), the loop is quadratically
/// stable if there are β ∈ ℝ^{n_r}, P_ρ ≻ 0 and P ≻ 0 with
///   A_clᵀ P + P A_cl ≺ 0,   P E_I = c₁ᵀ βᵀ + E_I P_ρ   (the last n_r columns [C_pᵀβᵀ; 0; P_ρ]),
///   A_ρᵀ P_ρ A_ρ − P_ρ ⪯ 0,
/// the KYP form of H_β(s) = (βc₁ + P_ρE_Iᵀ)(sI − A_cl)⁻¹E_I strictly positive real, A_ρ restricted
/// to the reset states. For n_r = 1 it is the β-interval test of stability.hpp.
///
/// Numerics: A_cl is balanced first (a diagonal similarity D in powers of 2, as LAPACK's dgebal;
/// the states span 10⁻⁹ m to 10⁶ N) and divided by its norm ν, Ã = D⁻¹A_clD/ν, P̃ = D P D. The SDP
/// finds the largest t with
///   ÃᵀP̃ + P̃Ã ⪯ −t I,   I ⪯ P̃ ⪯ 10⁶ I,
/// and t > 0 certifies, t < 0 refutes (no P of condition number ≤ 10⁶ in the balanced coordinates).
/// The margin reported is t/λ_max(P̃) at the solution, a decay rate relative to the loop's speed ν:
/// positive when certified, negative when refuted.
/// solved as an SDP with DSDP; t > 0 certifies. A certificate is accepted only after its matrices
/// pass an eigenvalue check of their own; a solver that does not converge gives "undecided" with
/// its status, never "certified".
#include <optional>
#include <string>

#include "resetlab/stability/stability.hpp"

namespace resetlab {

struct HBetaLmiOptions {
  int maxIterations = 200;  ///< the SDP solver's iteration limit
  /// Solve the SDP even when A_cl is not Hurwitz (its margin is then < 0); by default such a loop
  /// is refuted from its eigenvalues alone.
  bool solveUnstable = false;
};


/// The LMI on `system`, whose b0 has one unit column per reset state and whose aRho is A_ρ on
/// those states. Throws InputError if b0 is not such a selection or c1 weighs a reset state.
HBetaLmi hBetaLmi(const HBetaSystem& system, const HBetaLmiOptions& options = {});

/// The LMI for a controller on a plant (the system of hBetaSystem(controller, plant); the paper's
/// series form on the same chain). Throws InputError as hBetaSystem does.
HBetaLmi hBetaLmi(const Controller& controller, const TransferFunction& plant, const HBetaLmiOptions& options = {});

}  // namespace resetlab
