// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file pareto_figure.hpp
/// The trade-off an automatic tuning run found between tracking and precision: the RMS tracking
/// error against the RMS error under measurement noise (both nm) of every feasible candidate, the
/// non-dominated ones joined as the Pareto front, the starting design and the best candidate.
#include "resetlab/tuning/autotune.hpp"

class QCustomPlot;

namespace resetlab::ui {

/// The legend name of the graph that holds the front's points (by increasing tracking error).
inline constexpr char kParetoFrontName[] = "Pareto front (non-dominated)";

/// Fills `plot` with the Pareto front of `result` (result.pareto) over its feasible candidates.
/// A run with no feasible candidate gets a message instead.
void buildParetoFront(QCustomPlot& plot, const AutotuneResult& result);

}  // namespace resetlab::ui
