// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file vector_fit.hpp
/// A full-order model of a measured stage (DESIGN §3.17): vector fitting (Gustavsen & Semlyen
/// 1999, relaxed as in Gustavsen 2006) of P(jω) ≈ (Σ r_k/(jω − p_k) + d)·e^{−jωτ}.
///
/// vectorFit, for samples f_i = f(jω_i) and weights w_i > 0, starting from complex pairs
/// p = −β/100 ± jβ with β log-spaced over the data, repeats:
///  1. the pole step: with σ(s) = Σ c̃_k/(s − p_k) + d̃ and (σf)(s) ≈ Σ c_k/(s − p_k) + d, the
///     linear least squares w_i[(σf)(jω_i) − σ(jω_i) f_i] = 0 in (c, d, c̃, d̃), with the relaxation
///     row Re Σ_i σ(jω_i) = N (so d̃ is free; when |d̃| < 10⁻⁸ it is solved again with d̃ = 1);
///  2. the new poles are the zeros of σ, eig(A − b c̃ᵀ/d̃) in the real block form; an unstable one
///     is flipped into the left half plane (p ← −Re p + j Im p);
/// until the poles move by less than 10⁻¹² relative (or the iterations run out), then the
/// residues for the final poles by the linear least squares w_i[G(jω_i) − f_i] = 0. Pairs are
/// handled in real arithmetic (Gustavsen's real basis), so every pair is exactly conjugate.
///
/// fitFullOrderModel removes a delay τ estimated beforehand (the mass-spring-damper fit's,
/// frf_fit.hpp), fits with w_i = √(W(ω_i)·Δ_i)/|P_i| (the relative error, the band weight W of
/// fitWeight and the log-frequency width Δ_i of each point), and takes the user's order or the
/// lowest even order whose worst errors over the crossover band meet the target: magnitude within
/// ±target dB and phase within target·(180/π)·ln 10/20 degrees (the same relative error, 6.6° per
/// dB). The model is strictly proper (d = 0) unless asked otherwise: the sampled loop needs it.
/// With refineDelay the estimated τ is refined by the fit itself first (FullOrderFitOptions).
#include <optional>
#include <span>

#include "resetlab/plant/measured_frf.hpp"
#include "resetlab/plant/rational_model.hpp"

namespace resetlab {

struct VectorFitOptions {
  int iterations = 20;     ///< at most this many pole steps
  bool fitDirect = false;  ///< fit d; otherwise d = 0
  /// Starting poles in PoleResidueModel's form (each pair once, Im > 0) of the right order; empty:
  /// the log-spaced pairs of the file comment.
  std::vector<Complex> startingPoles;
};

/// Fits an `order`-state model to f at ω (rad/s) with weights w (as the file comment). Throws
/// InputError if the sizes differ, order < 1 or 2·(points) < order + 1 unknowns, or a value is not
/// finite (ω > 0, w > 0).
PoleResidueModel vectorFit(std::span<const double> omega, std::span<const Complex> values,
                           std::span<const double> weights, int order, const VectorFitOptions& options = {});

/// The highest order the full-order model may have.
inline constexpr int kMaxModelOrder = 30;

struct FullOrderFitOptions {
  std::optional<int> order;  ///< empty: the lowest even order meeting the target ("auto")
  int maxOrder = 20;         ///< the highest order "auto" tries
  double targetDb = 0.5;     ///< band error target, dB (and 6.6°/dB in phase)
  double weightFloor = 0.1;  ///< the band weight's floor (fitWeight)
  /// Refine the given delay τ₀ (an estimate) before the final fit: the τ in [0.75τ₀ − 5 µs,
  /// 1.25τ₀ + 5 µs] (and ≥ 0) that minimises the weighted residual of the fit at the order chosen
  /// at τ₀ (a grid of 9, then golden-section search to 10⁻³ of the window). The search only ranks
  /// delays, so it fits a log-uniform subset of at most 500 points (every k-th, weights ×√k: the
  /// same residual integral), warm-started from the poles at τ₀ and stopped at a 10⁻⁸ pole change;
  /// the fit at the refined τ then uses all the points, as at τ₀.
  bool refineDelay = false;
  VectorFitOptions fit;
};

/// Worst errors of a model against the data over some points.
struct FrfFitErrors {
  double magnitudeDb = 0.0;  ///< max |20 log10|P̂/P||
  double magnitudeHz = 0.0;  ///< where
  double phaseDeg = 0.0;     ///< max |∠(P̂/P)|, degrees
  double phaseHz = 0.0;      ///< where
  std::size_t points = 0;    ///< how many points were compared
};

struct FullOrderFit {
  PoleResidueModel model;     ///< the rational part G(s), without the delay
  double delay = 0.0;         ///< τ, s, kept outside the rational part
  bool orderChosen = false;   ///< the order was chosen ("auto") rather than given
  double targetDb = 0.0;      ///< the band target the order was chosen by (dB)
  double bandLowHz = 0.0;     ///< the crossover band
  double bandHighHz = 0.0;
  FrfFitErrors band;          ///< over the data points inside the band
  FrfFitErrors all;           ///< over all the data

  int order() const { return model.order(); }
  /// P̂(jω) = G(jω)·e^{−jωτ}, ω in rad/s.
  Complex response(double omega) const { return model.at(omega) * delayFactor(omega, delay); }
};

/// The phase target (degrees) that goes with a magnitude target (dB): the same relative error.
double phaseTargetDeg(double targetDb);

/// Worst errors of P̂ (model with the delay) against the points of `frf` whose frequency is in
/// [lowHz, highHz] (all of them for 0, ∞).
FrfFitErrors fitErrors(const PoleResidueModel& model, double delay, const MeasuredFrf& frf, double lowHz,
                       double highHz);

/// Fits the full-order model to the FRF with the delay τ (s, ≥ 0) taken out, weighted towards the
/// crossover band [bandLowHz, bandHighHz]. Throws InputError naming the key for an order < 1 or
/// above maxOrder (plant.model_order), a target not finite and > 0 (plant.model_error_db), a band
/// that is not 0 < low < high or a delay not finite and ≥ 0; DesignError if "auto" finds no even
/// order up to maxOrder that meets the target, naming the best order's worst error and its
/// frequency, or if the band holds no data point.
FullOrderFit fitFullOrderModel(const MeasuredFrf& frf, double delay, double bandLowHz, double bandHighHz,
                               const FullOrderFitOptions& options = {});

}  // namespace resetlab
