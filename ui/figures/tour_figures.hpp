// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file tour_figures.hpp
/// The figures a tour step names by file stem (tourFigureStems): the window's figures, the
/// paper's, and the tour's own "reset_signal", each with the step's highlights drawn on it. The
/// window's tour panel and the handout draw them with the same builders.
#include <QString>
#include <string>

#include "figures/figure_data.hpp"
#include "figures/qcustomplot_include.hpp"

namespace resetlab::ui {

/// Fills `plot` with the figure `stem` of `data` (its highlights included). An unknown stem, or a
/// figure the study cannot draw, gives a message in the plot instead.
void buildTourFigure(const std::string& stem, QCustomPlot& plot, const FigureData& data);
/// The figure's title for a caption, e.g. "Sensitivity S and complementary sensitivity T" (the
/// paper's figures take theirs from `data`).
QString tourFigureTitle(const std::string& stem, const FigureData& data);
/// Whether the stem is one of the window's plot-grid figures (the window highlights those where
/// they are; the tour panel draws the others).
bool isPlotGridFigure(const std::string& stem);

/// A sine at the crossover through the reset element of the first shown controller with one,
/// beside its linear twin (A_ρ = I), with the reset instants marked: what a reset does to a signal.
void buildResetSignal(QCustomPlot& plot, const FigureData& data);

}  // namespace resetlab::ui
