// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file frf_fit.hpp
/// A mass-spring-damper model fitted to a measured FRF, DESIGN §3.12: the time domain needs a
/// model, so a measured stage is simulated as P̂(s) = e^{−sτ}/(m s² + c s + k).
///
/// The fit minimises the weighted complex log error
///   J = Σ_i w_i |ln(P̂(jω_i)/P_i)|²,  ln(P̂/P) = ln|P̂/P| + j∠(P̂/P),
/// i.e. the magnitude error in nepers and the phase error in radians (for small errors it is the
/// relative complex error (P̂ − P)/P). Unlike the relative error itself it stays bounded near an
/// antiresonance or a resonance that the model does not have, so such a mode outside the crossover
/// band does not drag the fit. The weight w_i = W(ω_i)·Δ_i is the band weight (fitWeight) times
/// the log-frequency width Δ_i each point stands for, so the result does not depend on how densely
/// the data are sampled.
///
/// Method: for a fixed τ, the linear least squares of 1/(P_i e^{jω_iτ}) ≈ k − mω_i² + jcω_i with
/// weights w_i|P_i|² (which approximates J) gives a start; Levenberg–Marquardt then minimises J in
/// (m, c, k), or (m, c, k, τ) when τ is fitted. A fitted τ starts from a grid search over
/// [0, maxDelay] on the data near the band, refined there before it is refined on all the data.
#include <cstddef>
#include <optional>

#include "resetlab/plant/measured_frf.hpp"
#include "resetlab/plant/plant.hpp"

namespace resetlab {

struct MassSpringDamperFitOptions {
  std::optional<double> fixedDelay;  ///< τ in s; empty: τ is fitted, ≥ 0
  double maxDelay = 1.0e-3;          ///< s, upper end of the search for a fitted τ
  double weightFloor = 0.01;         ///< weight far from the band (1 inside it), in (0, 1]
};

struct MassSpringDamperFit {
  MassSpringDamper model;            ///< m (kg), c (N·s/m), k (N/m)
  double delay = 0.0;                ///< τ, s
  bool delayFitted = false;          ///< τ was fitted (not fixed by the options)
  double fitBandLowHz = 0.0;         ///< the crossover band the fit is weighted towards
  double fitBandHighHz = 0.0;
  std::size_t bandPoints = 0;        ///< data points inside the band
  double worstMagnitudeErrorDb = 0.0;  ///< max over the band of |20 log10|P̂/P||
  double worstMagnitudeErrorHz = 0.0;  ///< where it occurs
  double worstPhaseErrorDeg = 0.0;     ///< max over the band of |∠(P̂/P)|
  double worstPhaseErrorHz = 0.0;      ///< where it occurs
  double rmsLogError = 0.0;          ///< √(J/Σw): weighted RMS of |ln(P̂/P)| over all the data

  /// P̂(jω) = e^{−jωτ}/(m(jω)² + c jω + k), ω in rad/s.
  Complex response(double omega) const;
};

/// The band weight W(ω): 1 inside [ω_lo, ω_hi]; outside, floor + (1 − floor)·exp(−d²/(2σ²)) with
/// d the distance to the band in ln ω and σ = ½ ln 2 (half an octave). Smooth (C¹), flat on the
/// band, never below the floor: a resonance just under the band (the stage's first, below a
/// crossover) still counts (W ≈ 0.25 at 55 Hz for a 100 Hz band edge), while a mode a few octaves
/// above it that the model lacks weighs little. Frequencies in rad/s.
double fitWeight(double omega, double bandLow, double bandHigh, double floor);

/// Fits P̂ to the FRF with the weight centred on the crossover band [bandLowHz, bandHighHz] and
/// reports the worst magnitude and phase errors over the data points in that band.
/// Throws InputError for a band that is not 0 < low < high (finite) or bad options, and
/// DesignError if the band holds fewer than 5 data points or the fit is not physical
/// (m ≤ 0, c < 0 or k < 0).
MassSpringDamperFit fitMassSpringDamper(const MeasuredFrf& frf, double bandLowHz, double bandHighHz,
                                        const MassSpringDamperFitOptions& options = {});

}  // namespace resetlab
