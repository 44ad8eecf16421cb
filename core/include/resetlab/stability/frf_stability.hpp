// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file frf_stability.hpp
/// Stability from frequency-response data, DESIGN §3.12: the Nyquist test of the base linear loop
/// and the H_β test for one reset state, as pure functions on arrays sampled at the same
/// frequencies ω (rad/s, > 0, strictly increasing). They do not know how the controller is built:
/// the caller evaluates the blocks (a measured plant times controller transfer functions).
///
/// Nyquist rule. L_bl is assumed open-loop stable apart from at most one pole at s = 0 (true for
/// a mass-spring-damper with delay under the paper's controllers). The Nyquist contour runs up
/// the imaginary axis and around s = 0 on a small half-circle to the right; the closed loop is
/// stable iff the image encircles −1 zero times net. Its encirclements are counted as the signed
/// crossings of the ray (−∞, −1) of the real axis: the data branch ω > 0 and its mirror image
/// ω < 0 cross it alike, so each crossing of the data counts twice (clockwise when the unwrapped
/// phase falls through an odd multiple of 180° with |L| > 1, interpolated as in §3.12). The parts
/// outside the data are closed as follows:
///   - high end: the data must reach |L_bl| < −20 dB; beyond it L_bl (strictly proper) stays
///     inside the unit circle and cannot cross the ray;
///   - low end, loop with an integrator (type 1, L ≈ K₀/s with K₀ > 0 near s = 0): the data must
///     start below the gain crossover (|L_bl| > 0 dB) with the phase between −180° and 0°. Below
///     the data the phase is taken to move monotonically to the integrator's −90° as ω → 0, so
///     that part stays in the open lower half-plane; the half-circle around s = 0 maps onto a
///     half-circle at infinity swept clockwise from +90° to −90° through the positive real axis.
///     Neither crosses the ray, so only the data count. (A loop whose phase dips below −180°
///     under the data, e.g. conditionally stable, needs data down to where it recovers.)
///   - low end, loop without an integrator (type 0): L(0) is real, so the data must start where
///     L is within 30° of the real axis; below the data L is taken as L(jω₁), and the closing
///     segment from L(−jω₁) to L(jω₁) counts once if Re L(jω₁) < −1.
/// Anything the data cannot decide is "not checked", with the reason.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "resetlab/stability/stability.hpp"
#include "resetlab/base/units.hpp"

namespace resetlab {

enum class NyquistVerdict { Stable, Unstable, NotChecked };

const char* toString(NyquistVerdict v);  ///< "stable" | "unstable" | "not checked"

struct NyquistReport {
  NyquistVerdict verdict = NyquistVerdict::NotChecked;
  int encirclements = 0;  ///< net clockwise encirclements of −1 = closed-loop poles with Re s > 0
  std::vector<double> criticalCrossingsHz;  ///< where the data cross the real axis left of −1
  std::string reason;  ///< one sentence for the user
};

/// Nyquist test of the base linear loop from its frequency response `loop` = L_bl(jω) at `omega`
/// (rad/s), by the rule above. `polesAtOrigin` is 0 or 1: the number of integrators in L_bl.
/// Throws InputError for arrays of different lengths, fewer than 2 points, frequencies that are
/// not finite, > 0 and increasing, values that are not finite and ≠ 0, or another pole count.
/// The data must sample L_bl densely: where |L_bl| > 1, a phase step above 90° between
/// neighbouring points gives "not checked".
NyquistReport nyquistFromFrf(std::span<const double> omega, std::span<const Complex> loop, int polesAtOrigin = 0);

/// The blocks of the H_β test from data, all at the same frequencies, for the Lur'e loop
/// C_pre → [R ∥ C_par] → C_pos → P of DESIGN §3.11 with one reset state.
/// For the paper's Reset PID: C_pre = 1, R = Σ_r = 1/(s/(αω_d) + 1), C_par = 0, C_pos = Σ_nr.
struct HBetaFrfBlocks {
  std::span<const double> omega;     ///< ω, rad/s
  std::span<const Complex> loop;     ///< L = C_pos·P·C_pre (jω)
  std::span<const Complex> reset;    ///< C_R: the base linear FRF of R (no reset)
  std::span<const Complex> parallel; ///< C_par (empty: 0)
  std::span<const Complex> shaping;  ///< C_s, the shaping filter (empty: 1)
  int loopPolesAtOrigin = 0;         ///< integrators in L (0 or 1): adds the ω → 0 limit
};

/// H_β from data (Hosseini & HosseinNia, IEEE Access 2026; arXiv 2502.09309), DESIGN §3.12:
///   M₁ = 1 + L(C_R + C_par), M₂ = L C_s C_R, M₃ = (1 + L C_par) C_R,
///   N_x = Re(M̄₁M₂), N_y = Re(M̄₁M₃).
/// The condition holds iff the base linear loop is stable and some β′ gives N_y + β′N_x > 0 at
/// every frequency of the data; each ω gives a half-line in β′ and the certified set is their
/// intersection. When L has an integrator, |L| → ∞ as ω → 0 and the limit of
/// (N_y + β′N_x)/|L|² adds Re(conj(C_R + C_par)(C_par + β′C_s)C_R) > 0 at the first point
/// (β′ > 0 when C_par = 0 and C_s = 1).
///
/// Relation to the state-space test (stability.hpp) for R = (A_R, B_R, C_R, 0) with one state,
/// C_pre = C_s = 1, C_par = 0: there H₀ = C_R(s)/(C_R B_R M₁) and H₁ = L C_R(s)/(B_R M₁), so
/// |M₁|² Re H_β(jω) = (N_y + C_R β N_x)/(C_R B_R). With C_R B_R > 0 (any GFORE, FORE or Clegg
/// integrator of positive gain) the two conditions coincide under β′ = C_R·β; for a GFORE
/// (C_R = 1) β′ = β. Only the state-space test sees its ω → ∞ condition lim ω² Re H_β > 0; for
/// A_R < 0 (GFORE, FORE) and L of relative degree ≥ 2 (any mass-spring-damper loop) that limit is
/// −A_R > 0 for every β and adds nothing, so the tests agree. For a Clegg integrator (A_R = 0) it
/// can fail where the data, which end at a finite frequency, still show positivity.
///
/// Returns a StabilityReport: baseLinearStable from `baseLinear`, no poles, the verdict, the β′
/// interval when certified, and a reason naming the frequency that breaks positivity. "Not
/// checked" if the base linear verdict is. Throws InputError for arrays of different lengths or
/// fewer than 2 points.
StabilityReport hBetaFromFrf(const HBetaFrfBlocks& blocks, const NyquistReport& baseLinear);

}  // namespace resetlab
