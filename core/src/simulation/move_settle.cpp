// SPDX-License-Identifier: GPL-3.0-or-later
/// @file move_settle.cpp
/// The move-and-settle time of a point-to-point run.
#include "resetlab/simulation/move_settle.hpp"

#include <cmath>
#include <string>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"

namespace resetlab {

namespace {

void check(std::size_t samples, double sampleTime, std::span<const std::size_t> starts,
           std::span<const std::size_t> ends, double band) {
  if (!std::isfinite(sampleTime) || sampleTime <= 0.0)
    throw InputError("move and settle: the sample time must be > 0 s, got " + formatNumber(sampleTime));
  if (!std::isfinite(band) || band < 0.0)
    throw InputError("move and settle: the band must be >= 0 m, got " + formatNumber(band));
  if (ends.empty() || starts.size() != ends.size())
    throw InputError("move and settle: expected as many move starts as move ends, at least one; got " +
                     std::to_string(starts.size()) + " and " + std::to_string(ends.size()));
  for (std::size_t i = 0; i < ends.size(); ++i) {
    const std::string move = "move and settle: move " + std::to_string(i + 1);
    if (ends[i] < starts[i]) throw InputError(move + " ends before it starts");
    if (ends[i] >= samples)
      throw InputError(move + " ends at sample " + std::to_string(ends[i]) + " but the run has " +
                       std::to_string(samples));
    if (i + 1 < ends.size() && starts[i + 1] < ends[i]) throw InputError(move + " ends after the next one starts");
  }
}

}  // namespace

MoveSettle moveAndSettle(std::span<const double> error, double sampleTime, std::span<const std::size_t> moveStarts,
                         std::span<const std::size_t> moveEnds, double band) {
  check(error.size(), sampleTime, moveStarts, moveEnds, band);
  const auto inBand = [&](std::size_t k) { return std::abs(error[k]) <= band; };  // NaN is outside
  MoveSettle out;
  bool unsettled = false;
  for (std::size_t i = 0; i < moveEnds.size(); ++i) {
    const std::size_t end = moveEnds[i];
    const std::size_t until = i + 1 < moveEnds.size() ? moveStarts[i + 1] : error.size() - 1;
    std::optional<double> settle;
    if (inBand(until)) {
      std::size_t from = until;  // the first sample from which |e| stays within the band
      while (from > end && inBand(from - 1)) --from;
      settle = static_cast<double>(from - end) * sampleTime;
    }
    out.moves.push_back(settle);
    if (unsettled) continue;
    if (!settle) {
      unsettled = true;
      out.worst.reset();
      out.worstMove = i;
    } else if (!out.worst || *settle > *out.worst) {
      out.worst = settle;
      out.worstMove = i;
    }
  }
  return out;
}

}  // namespace resetlab
