// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file closed_loop_harmonics.hpp
/// Closed-loop higher-order sinusoidal-input sensitivity functions (HOSISFs) and the
/// pseudo-sensitivity of a reset control loop, DESIGN §3.11 (van Eijk, Kostić, HosseinNia,
/// IEEE L-CSS 2025; Dastjerdi et al., arXiv 2001.10487). The describing function keeps only the
/// first harmonic; these maps add the odd harmonics that the reset puts into the loop.
/// Frequencies are rad/s; magnitudes are plain ratios (not dB).
#include <cstddef>
#include <span>
#include <vector>

#include "resetlab/reset/controller.hpp"
#include "resetlab/lti/loop_metrics.hpp"
#include "resetlab/plant/plant_response.hpp"
#include "resetlab/reset/reset_element.hpp"

namespace resetlab {

/// A reset control loop in Lur'e form: C_pre → [R ∥ C_par] → C_pos → P, closed by unit negative
/// feedback. With w the external input (a reference, or a sensor sine), z the error, y the input
/// of R and u the output of R:
///   z = w − P C_pos (u + C_par y),   y = C_pre z,
/// so that z = G_wz w + G_uz u and y = G_wy w + G_uy u with
///   G_wz = 1/(1 + P C_pos C_par C_pre),  G_uz = −P C_pos G_wz,
///   G_wy = C_pre G_wz,                   G_uy = C_pre G_uz.
/// A sensor sine n enters as w = −n (then z = −(y + n)), with the same magnitudes.
/// R is strictly proper (D_R = 0): a feed-through belongs in C_par. With a shaping filter C_s, R
/// resets on the zero crossings of C_s y and its HOSIDFs are those of shapedSidf (DESIGN §3.13,
/// φ = −∠C_s(jω)); without one, of sidf. The linear blocks are
/// frequency responses G(jω) as functions of ω (rad/s); a TransferFunction goes in as
/// `[g](double w) { return g.at(w); }` (its call operator takes s, not ω).
struct LureLoop {
  FrequencyFunction pre;       ///< C_pre(jω)
  ResetElement reset;          ///< R, strictly proper (for a HIGS: its integrator mode, R_bl)
  std::optional<Higs> higs;    ///< R is this HIGS: its H_n (higsSidf) replace the reset element's
  FrequencyFunction parallel;  ///< C_par(jω)
  FrequencyFunction post;      ///< C_pos(jω)
  FrequencyFunction plant;     ///< P(jω)
  FrequencyFunction shaping;   ///< C_s(jω) of R's trigger; empty: none (R resets on y itself)
};

/// The Lur'e form of a controller's chain (controller.hpp) on the stage P (a model or measured
/// data with its delay; a copy is kept): its C_pre, R with D_R = 0, C_par plus the D_R of R, C_pos
/// and shaping filter. For the paper's Reset PID (eq. rpid1): C_pre = 1, R = Σ_r, C_par = 0,
/// C_pos = Σ_nr. Throws InputError for a linear controller (no reset element).
LureLoop lureForm(const Controller& controller, const PlantResponse& plant);

/// The HOSISFs of a loop at frequencies ω_i for the odd orders n = 1, 3, …, N, with the
/// pseudo-sensitivity and the predicted resets per period derived from them.
struct ClosedLoopHarmonics {
  std::vector<double> omega;  ///< ω_i, rad/s
  int maxOrder = 1;           ///< N (odd)
  /// S^n_wz, from w to the nth harmonic of the error z, frequency-major: S^n_wz(ω_i) is entry
  /// i·harmonicCount() + (n − 1)/2.
  std::vector<Complex> errorHarmonics;
  /// S^n_wy, from w to the nth harmonic of R's input y; stored as errorHarmonics.
  std::vector<Complex> resetInputHarmonics;
  /// |S_∞(ω_i)| = max over one period of |Σ_n |S^n_wz| sin(nωt + ∠S^n_wz)|.
  std::vector<double> pseudoSensitivity;
  /// σ₂ = (√(Σ_n |S^n_wz|²) − |S¹_wz|)/|S¹_wz|: the weight of the higher harmonics in z.
  std::vector<double> sigma2;
  /// Zero crossings per period of q(t) = Σ_n |S^n_wy| sin(nωt + ∠S^n_wy), R's input, or with a
  /// shaping filter of its output Σ_n |C_s(jnω)S^n_wy| sin(nωt + ∠C_s(jnω)S^n_wy): the resets per
  /// period the harmonics predict (the DF and every HOSIDF assume exactly two).
  std::vector<int> predictedResetsPerPeriod;

  /// Number of odd orders stored per frequency, (N + 1)/2.
  int harmonicCount() const { return (maxOrder + 1) / 2; }
  /// S^n_wz(ω_i); n = 1 is the DF sensitivity 1/(1 + L_DF). Even n gives 0.
  /// Throws InputError for i out of range or n outside [1, N].
  Complex sensitivity(std::size_t i, int n) const;
  /// S^n_wy(ω_i), as sensitivity().
  Complex resetInputSensitivity(std::size_t i, int n) const;
};

/// |S_∞| between the frequencies of `h`: linear in log ω of log |S_∞|. Throws InputError outside
/// [first, last] frequency (never extrapolated) or if `h` has no frequencies.
double pseudoSensitivityAt(const ClosedLoopHarmonics& h, double omega);

/// HOSISFs of `loop` at each ω of `omega` (rad/s) up to the odd order `maxOrder` = N:
///   first harmonic  S¹_wy = G_wy/(1 − G_uy H₁),  S¹_wz = G_wz + G_uz H₁ S¹_wy  (= S_DF);
///   odd n ≥ 3       D_n = H_n(ω) S¹_wy e^{j(n−1)∠S¹_wy} / (1 − G_uy(jnω) R_bl(jnω)),
///                   S^n_wz = G_uz(jnω) D_n,  S^n_wy = G_uy(jnω) D_n,
/// with H_n = sidf(R, ω, n) (shapedSidf with a shaping filter) and R_bl the base linear R (A_ρ = I). The linear maps are evaluated
/// at nω directly, so any grid (e.g. logarithmic) serves. The maximum over the period is located
/// on a uniform grid of 16(N + 1) samples per period, and every sampled local maximum that could
/// hold it is refined by Newton's method on the analytic derivative; crossings are counted on the
/// same grid, wrap-around included.
/// Truncation: the loop suppresses the harmonics nω only up to about the crossover ω_c, so below
/// it the sum needs orders well past ω_c/ω. On the paper's designs N = 15 is within 0.05 dB of
/// N = 31 from 4ω_c/15 up; lower down, N ≥ 8ω_c/ω is.
/// Throws InputError if N is even or < 1, if an ω is not finite and > 0, if a block of the loop
/// is empty, or if R is inconsistent or has a feed-through.
ClosedLoopHarmonics closedLoopHarmonics(const LureLoop& loop, std::span<const double> omega, int maxOrder = 15);

}  // namespace resetlab
