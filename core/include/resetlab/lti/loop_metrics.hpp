// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file loop_metrics.hpp
/// Loop metrics of a continuous-time (DF) open loop L(jω), DESIGN §3.6:
/// crossover = first |L| = 1 from above; phase margin 180° + ∠L(jω_c) on a continuous phase;
/// gain margin at the −180° crossings (none if absent); bandwidth = first ω where |T| < −3 dB;
/// peak |S|; controller gain at a low- and a high-frequency probe. S = 1/(1+L), T = L/(1+L).
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "resetlab/base/units.hpp"

namespace resetlab {

using FrequencyFunction = std::function<Complex(double omega)>;

/// A log-spaced grid of `count` angular frequencies from `start` to `stop` (inclusive).
std::vector<double> logspace(double start, double stop, int count);

/// Phase of each response in radians, unwrapped along the sequence (the first value is the
/// principal value in (−π, π]). Zero or non-finite values have no phase (NaN) and are skipped.
std::vector<double> unwrappedPhase(std::span<const Complex> response);

struct LoopMetrics {
  std::optional<double> crossover;          ///< ω_c, rad/s (empty: |L| never crosses 1 from above)
  std::optional<double> phaseMarginDeg;     ///< 180° + ∠L(jω_c)
  std::optional<double> gainMarginDb;       ///< −20 log|L| at the phase crossover (empty: none)
  std::optional<double> phaseCrossover;     ///< ω where ∠L = −180° (mod 360°) for the gain margin
  std::optional<double> bandwidth;          ///< first ω where |T| < −3 dB
  double peakSensitivityDb = 0.0;           ///< max |S| in dB
  double peakSensitivityFrequency = 0.0;    ///< where it occurs, rad/s
  double lowFrequencyGainDb = 0.0;          ///< |C(jω_lf)| in dB
  double highFrequencyGainDb = 0.0;         ///< |C(jω_hf)| in dB
};

struct MetricProbes {
  double lowFrequency = hzToRadPerSec(5.0);      ///< tracking index probe, rad/s
  double highFrequency = hzToRadPerSec(1500.0);  ///< precision index probe, rad/s
  double gridStart = hzToRadPerSec(0.1);         ///< analysis grid, rad/s
  double gridStop = hzToRadPerSec(1.0e5);
  int gridPoints = 1000;                         ///< log-spaced base points (subdivided, see analysisGrid)
};

/// The frequencies a loop is analysed on, and L(jω) there.
struct AnalysisGrid {
  std::vector<double> omega;     ///< increasing, rad/s
  std::vector<Complex> response; ///< L(jω)
};

/// `probes.gridPoints` log-spaced frequencies from gridStart to gridStop, with points inserted
/// (halving the interval in log ω, at most 8 times) wherever neighbours differ by more than 15° in
/// phase or 1 dB in gain: a lightly damped resonance gets the points it needs, and the unwrapped
/// phase follows the response, while a smooth loop keeps the base grid.
AnalysisGrid analysisGrid(const FrequencyFunction& loop, const MetricProbes& probes = {});

/// Metrics of the open loop `loop` with controller `controller` (used for the gain probes).
/// Crossings and the peak of |S| are located on analysisGrid(loop, probes) and refined by
/// bisection (golden-section search for the peak).
LoopMetrics loopMetrics(const FrequencyFunction& loop, const FrequencyFunction& controller,
                        const MetricProbes& probes = {});

}  // namespace resetlab
