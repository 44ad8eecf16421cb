// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file move_settle.hpp
/// The move-and-settle time of a point-to-point run (DESIGN §4), the figure of merit of wafer
/// stages and wire bonders: for each move, the time from the end of the move until the error |e|
/// stays within a band up to the start of the next move, or after the last move up to the end of
/// the run; the worst over the moves. Sample k stands for t = k·h. A move ends at its end sample
/// and the next starts at its start sample: for back-to-back moves (the triangular reference) the
/// same sample, so such a move settles at 0 or does not settle.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace resetlab {

/// The settle of every move of a run.
struct MoveSettle {
  /// Per move, s after its end; empty where the move does not settle (|e| > band when the next
  /// move starts, or at the end of the run).
  std::vector<std::optional<double>> moves;
  /// The longest; empty if a move does not settle, or there is none.
  std::optional<double> worst;
  std::size_t worstMove = 0;  ///< the move it belongs to (the first that does not settle)
};

/// The settle of the moves of a run whose error (m) is `error`, sampled every `sampleTime` s.
/// Move i ends at sample moveEnds[i]; its window runs to moveStarts[i + 1] (the next move's first
/// sample), or to the run's last sample after the last move. It settles at the first sample s of
/// the window from which |e_k| ≤ band for every k up to the window's end: (s − moveEnds[i])·h.
/// Throws InputError if the moves are fewer than one, moveStarts and moveEnds differ in length, a
/// move ends before it starts or after the next starts, a sample lies beyond the run, band < 0 or
/// not finite, or sampleTime is not finite and > 0.
MoveSettle moveAndSettle(std::span<const double> error, double sampleTime, std::span<const std::size_t> moveStarts,
                         std::span<const std::size_t> moveEnds, double band);

}  // namespace resetlab
