// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file reset_count.hpp
/// Ground truth for the closed-loop harmonics (DESIGN §3.11, closed_loop_harmonics.hpp) from a
/// sampled run in periodic steady state under a sine of frequency f: the resets in each period,
/// counted from the run's reset flags, and the peak |x| in each period of a sampled signal (with
/// x = (y + n)/a under a sensor sine of amplitude a, the time-domain counterpart of |S_∞|).
/// A window starts at the span's first sample and holds `samplesPerPeriod` = f_s/f samples per
/// period, a real number; period p is the samples k with b_p ≤ k < b_{p+1},
/// b_p = ⌈offset + p·f_s/f⌉. Only whole periods count: a partial period at the end is ignored.
/// Frequencies at this edge are in Hz, as the sweep reports them.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace resetlab {

/// The describing function and every HOSIDF assume this many resets per period.
inline constexpr int kDfResetsPerPeriod = 2;

struct PeriodResetCounts {
  std::vector<int> perPeriod;   ///< resets in each whole period
  int max = 0;                  ///< max of perPeriod
  double mean = 0.0;            ///< mean of perPeriod
  double boundaryOffset = 0.0;  ///< samples from the window start to the first period, [0, f_s/f)
};

/// Resets in each period of a window of reset flags (nonzero where the reset fired).
/// The periods start `boundaryOffset` samples into the window, at the middle of the widest
/// reset-free stretch of the period (resets taken by their phase, sample index mod f_s/f), so no
/// boundary sits on a reset: a reset that jitters by a sample from one period to the next cannot
/// then be read as 1 + 3 resets instead of 2 + 2. Without resets the offset is 0. A window of two
/// periods or more always holds a whole period after the offset.
/// Throws InputError if samplesPerPeriod is not finite and >= 2, or if no whole period is left.
PeriodResetCounts resetsPerPeriod(std::span<const std::uint8_t> resets, double samplesPerPeriod);

struct PeriodPeaks {
  std::vector<double> perPeriod;  ///< max |x| in each whole period
  double max = 0.0;               ///< max of perPeriod
};

/// max |x_k| in each whole period of the window (offset 0: periods start at the first sample).
/// Throws InputError if samplesPerPeriod is not finite and >= 2, the window holds no whole
/// period, or a sample is not finite.
PeriodPeaks peakPerPeriod(std::span<const double> signal, double samplesPerPeriod);

/// A frequency band where the sampled loop resets more than twice per period, so neither the DF
/// nor the HOSIDF prediction holds there.
struct DfUnreliableBand {
  double lowHz = 0.0;          ///< lowest sweep frequency of the band with more than 2 resets
  double highHz = 0.0;         ///< highest such frequency (equal to lowHz for a lone point)
  int maxResetsPerPeriod = 0;  ///< the largest count in the band
};

/// The bands of a sweep where the measured resets per period (the max over the measured periods
/// at each frequency) exceed kDfResetsPerPeriod. Consecutive sweep points above it merge into one
/// band, whose edges are placed at its outermost points above it: the true edges lie between
/// those and their neighbours in the sweep, so the sweep spacing is their uncertainty.
/// Throws InputError if the lengths differ, a frequency is not finite and > 0, the frequencies do
/// not increase strictly, or a count is negative.
std::vector<DfUnreliableBand> dfUnreliableBands(std::span<const double> hz, std::span<const int> maxResetsPerPeriod);

/// The largest of a sweep's reset counts (one per frequency, negative where none was measured);
/// none if no frequency was measured.
std::optional<int> mostResetsPerPeriod(std::span<const int> maxResetsPerPeriod);

}  // namespace resetlab
