// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file identification.hpp
/// Closed-loop identification of S and T in simulation, as in the paper (DESIGN §3.10). At each
/// frequency f a sine n(t) = a sin(2πft) is injected at the sensor of the sampled loop of
/// simulation.hpp (r = 0, no feedforward, no other noise). After settling for at least
/// `settleTime` and at least `settlePeriods` periods, the first harmonics Y of y and N of n are
/// taken over P ≥ `measurePeriods` periods, and
///   T(jω) = Y/(−N)      (from −n to y),
///   S(jω) = (Y + N)/N   (from n to y + n),
/// so S + T = 1. Window and harmonic: the window holds the integer number of samples closest to P
/// whole periods, where P ∈ [measurePeriods, 2·measurePeriods] is the count for which P·f_s/f is
/// closest to an integer (exactly whole periods whenever f_s/f is rational with a small
/// denominator, e.g. every f that divides f_s). The harmonic is a least-squares fit of
/// A cos ωt + B sin ωt + D over that window (IEEE Std 1057 three-parameter sine fit at the known
/// frequency), which is exact for a steady-state sinusoid whatever the window; the near-whole
/// window keeps the reset's higher harmonics from leaking into it. N is the exact phasor −ja of the
/// injected sine. Over the same window the sweep also counts, per period, the resets of the
/// sampled loop and the peak |y + n|/a (reset_count.hpp): the describing function and every HOSIDF
/// assume two resets per period, and the peak is the time-domain counterpart of the
/// pseudo-sensitivity |S_∞| (closed_loop_harmonics.hpp). Frequencies in rad/s inside; the spec's
/// grid is in Hz.
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "resetlab/reset/controller.hpp"
#include "resetlab/design/design.hpp"
#include "resetlab/reset/loop.hpp"
#include "resetlab/base/parallel.hpp"
#include "resetlab/plant/plant.hpp"
#include "resetlab/harmonics/reset_count.hpp"

namespace resetlab {

/// One finished frequency, as passed to the progress callback.
struct IdentificationPoint {
  std::size_t index = 0;  ///< position in the frequency list
  double omega = 0.0;     ///< rad/s
  Complex sensitivity;    ///< identified S (NaN if diverged)
  Complex complementary;  ///< identified T (NaN if diverged)
  double peak = 0.0;        ///< max over the measured periods of |y + n|/a (NaN if diverged)
  int resetsPerPeriod = -1;  ///< max over the measured periods of the resets counted (−1 if diverged)
  bool diverged = false;
  std::size_t finished = 0;  ///< points finished so far, this one included
  std::size_t total = 0;
};

struct IdentificationOptions {
  /// Called once per finished point, from the worker threads (not the caller's thread). Calls are
  /// serialised by a mutex, so the callback need not be reentrant, but it must be safe to call
  /// from another thread (e.g. post to a UI thread) and should return quickly.
  std::function<void(const IdentificationPoint&)> progress;
  /// Checked between points and every 4096 samples; when it becomes true the sweep stops, the
  /// unfinished points keep computed = 0 and the result says cancelled.
  const CancelFlag* cancel = nullptr;
  double divergenceBound = 1.0;  ///< m, as SimulationOptions::divergenceBound
  double plantDelay = 0.0;       ///< s, as SimulationOptions::plantDelay
  Rig rig{};                     ///< the sensor, actuator and computation, as SimulationOptions::rig
};

struct IdentificationResult {
  std::vector<double> omega;             ///< rad/s
  std::vector<Complex> sensitivity;      ///< identified S(jω); NaN where diverged or not computed
  std::vector<Complex> complementary;    ///< identified T(jω); NaN where diverged or not computed
  std::vector<Complex> sensitivityDf;    ///< S_DF = 1/(1 + L_DF) (loop.hpp), continuous time
  std::vector<Complex> complementaryDf;  ///< T_DF = L_DF/(1 + L_DF)
  std::vector<double> peak;              ///< max |y + n|/a over the measured periods; NaN where none
  std::vector<int> resetsPerPeriod;      ///< max resets in one measured period; −1 where none
  std::vector<std::uint8_t> diverged;    ///< 1 where the simulation at that frequency diverged
  std::vector<std::uint8_t> computed;    ///< 1 where the point was simulated (0 only if cancelled)
  bool cancelled = false;
};

/// Identifies S and T at the given frequencies (rad/s, each finite, > 0 and below the Nyquist
/// frequency π f_s), the points in parallel (parallelFor). Amplitude, settling and window come
/// from `spec` (its grid is ignored).
/// Throws InputError for a bad frequency or spec value, or as simulateClosedLoop.
IdentificationResult identifyClosedLoop(const Controller& controller, const StageDynamics& plant, double samplingHz,
                                        std::span<const double> omega, const IdentificationSpec& spec,
                                        const IdentificationOptions& options = {});

/// The same on the spec's grid: `points` log-spaced frequencies from startHz to stopHz (one point:
/// startHz).
IdentificationResult identifyClosedLoop(const Controller& controller, const StageDynamics& plant, double samplingHz,
                                        const IdentificationSpec& spec, const IdentificationOptions& options = {});

/// The spec's frequency grid in rad/s. Throws InputError for a bad grid.
std::vector<double> identificationGrid(const IdentificationSpec& spec);

/// The response of the kind from an identification: S and T as identified, the loop as
/// L = T/S and the controller as C = L/P(jω), P the stage the sweep simulated. NaN where a point
/// diverged or was not computed.
std::vector<Complex> identifiedResponse(const IdentificationResult& identified, ResponseKind kind,
                                        const PlantResponse& plant);

/// The bands of the sweep where the sampled loop reset more than twice in a period
/// (dfUnreliableBands over its computed points): there neither the DF nor the HOSIDF holds.
std::vector<DfUnreliableBand> dfUnreliableBands(const IdentificationResult& identified);

}  // namespace resetlab
