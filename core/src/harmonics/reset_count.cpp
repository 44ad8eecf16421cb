// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/harmonics/reset_count.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"

namespace resetlab {

namespace {

// Rounding slack on the period boundaries: p·f_s/f computed as 199.99999999 must give 200.
constexpr double kSlack = 1e-9;

void requireSamplesPerPeriod(const char* function, double samplesPerPeriod) {
  if (!std::isfinite(samplesPerPeriod) || !(samplesPerPeriod >= 2.0))
    throw InputError(std::string(function) + ": samplesPerPeriod (f_s/f) must be finite and >= 2, got " +
                     formatNumber(samplesPerPeriod));
}

std::size_t boundary(double offset, std::size_t period, double samplesPerPeriod) {
  return static_cast<std::size_t>(std::ceil(offset + static_cast<double>(period) * samplesPerPeriod - kSlack));
}

std::size_t wholePeriods(const char* function, std::size_t samples, double offset, double samplesPerPeriod) {
  const double periods = std::floor((static_cast<double>(samples) - offset) / samplesPerPeriod + kSlack);
  if (periods < 1.0)
    throw InputError(std::string(function) + ": the window of " + std::to_string(samples) +
                     " samples holds no whole period of " + formatNumber(samplesPerPeriod) + " samples" +
                     (offset > 0.0 ? " after the offset of " + formatNumber(offset) : ""));
  return static_cast<std::size_t>(periods);
}

// The middle of the widest gap between the phases (sample index mod f_s/f) of the resets.
double resetFreeOffset(std::span<const std::uint8_t> resets, double samplesPerPeriod) {
  std::vector<double> phases;
  for (std::size_t k = 0; k < resets.size(); ++k)
    if (resets[k]) phases.push_back(std::fmod(static_cast<double>(k), samplesPerPeriod));
  if (phases.empty()) return 0.0;
  std::sort(phases.begin(), phases.end());
  double widest = phases.front() + samplesPerPeriod - phases.back();  // across the period's end
  double middle = phases.back() + 0.5 * widest;
  for (std::size_t i = 1; i < phases.size(); ++i) {
    const double gap = phases[i] - phases[i - 1];
    if (gap > widest) {
      widest = gap;
      middle = phases[i - 1] + 0.5 * gap;
    }
  }
  return std::fmod(middle, samplesPerPeriod);
}

}  // namespace

PeriodResetCounts resetsPerPeriod(std::span<const std::uint8_t> resets, double samplesPerPeriod) {
  requireSamplesPerPeriod("resetsPerPeriod", samplesPerPeriod);
  PeriodResetCounts out;
  out.boundaryOffset = resetFreeOffset(resets, samplesPerPeriod);
  const std::size_t periods = wholePeriods("resetsPerPeriod", resets.size(), out.boundaryOffset, samplesPerPeriod);
  out.perPeriod.resize(periods);
  for (std::size_t p = 0; p < periods; ++p) {
    const std::size_t end = std::min(resets.size(), boundary(out.boundaryOffset, p + 1, samplesPerPeriod));
    for (std::size_t k = boundary(out.boundaryOffset, p, samplesPerPeriod); k < end; ++k)
      out.perPeriod[p] += resets[k] ? 1 : 0;
  }
  out.max = *std::max_element(out.perPeriod.begin(), out.perPeriod.end());
  out.mean = std::accumulate(out.perPeriod.begin(), out.perPeriod.end(), 0.0) / static_cast<double>(periods);
  return out;
}

PeriodPeaks peakPerPeriod(std::span<const double> signal, double samplesPerPeriod) {
  requireSamplesPerPeriod("peakPerPeriod", samplesPerPeriod);
  const std::size_t periods = wholePeriods("peakPerPeriod", signal.size(), 0.0, samplesPerPeriod);
  PeriodPeaks out;
  out.perPeriod.resize(periods);
  for (std::size_t p = 0; p < periods; ++p) {
    const std::size_t end = std::min(signal.size(), boundary(0.0, p + 1, samplesPerPeriod));
    for (std::size_t k = boundary(0.0, p, samplesPerPeriod); k < end; ++k) {
      if (!std::isfinite(signal[k]))
        throw InputError("peakPerPeriod: sample " + std::to_string(k) + " is not finite (" + formatNumber(signal[k]) + ")");
      out.perPeriod[p] = std::max(out.perPeriod[p], std::abs(signal[k]));
    }
  }
  out.max = *std::max_element(out.perPeriod.begin(), out.perPeriod.end());
  return out;
}

std::optional<int> mostResetsPerPeriod(std::span<const int> maxResetsPerPeriod) {
  const auto most = std::max_element(maxResetsPerPeriod.begin(), maxResetsPerPeriod.end());
  if (most == maxResetsPerPeriod.end() || *most < 0) return std::nullopt;
  return *most;
}

std::vector<DfUnreliableBand> dfUnreliableBands(std::span<const double> hz, std::span<const int> maxResetsPerPeriod) {
  if (hz.size() != maxResetsPerPeriod.size())
    throw InputError("dfUnreliableBands: " + std::to_string(hz.size()) + " frequencies but " +
                     std::to_string(maxResetsPerPeriod.size()) + " reset counts; expected one count per frequency");
  for (std::size_t i = 0; i < hz.size(); ++i) {
    if (!std::isfinite(hz[i]) || !(hz[i] > 0.0))
      throw InputError("dfUnreliableBands: hz[" + std::to_string(i) + "] must be finite and > 0, got " + formatNumber(hz[i]));
    if (i > 0 && !(hz[i] > hz[i - 1]))
      throw InputError("dfUnreliableBands: frequencies must increase strictly, but hz[" + std::to_string(i) +
                       "] = " + formatNumber(hz[i]) + " follows " + formatNumber(hz[i - 1]));
    if (maxResetsPerPeriod[i] < 0)
      throw InputError("dfUnreliableBands: the reset count at " + formatNumber(hz[i]) + " Hz must be >= 0, got " +
                       std::to_string(maxResetsPerPeriod[i]));
  }
  std::vector<DfUnreliableBand> bands;
  bool open = false;
  for (std::size_t i = 0; i < hz.size(); ++i) {
    if (maxResetsPerPeriod[i] <= kDfResetsPerPeriod) {
      open = false;
      continue;
    }
    if (!open) bands.push_back({hz[i], hz[i], maxResetsPerPeriod[i]});
    open = true;
    bands.back().highHz = hz[i];
    bands.back().maxResetsPerPeriod = std::max(bands.back().maxResetsPerPeriod, maxResetsPerPeriod[i]);
  }
  return bands;
}

}  // namespace resetlab
