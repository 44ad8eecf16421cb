// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file figures.hpp
/// One function per figure: (results) → a filled QCustomPlot. The window and the headless report
/// both call these; nothing is drawn twice. Each builder clears the plot first, uses log frequency
/// axes in Hz, a legend, and the same colour per controller everywhere (controllerColor). A
/// controller that could not be computed gets a clear message in the plot instead of curves.
#include <QColor>
#include <QString>

#include "figures/figure_data.hpp"
#include "figures/figure_kind.hpp"

class QCustomPlot;

namespace resetlab::ui {

QString figureTitle(FigureKind kind);  ///< e.g. "Open-loop describing function"
QString figureFileStem(FigureKind kind);  ///< e.g. "open_loop_bode" (for exported file names)
/// What the figure shows: its definition, its formula and where it comes from in the paper (the
/// tooltip of a window plot's title).
QString figureHelp(FigureKind kind);

/// Fills `plot` with the figure. Never draws NaN as data: non-finite points are dropped.
void buildFigure(FigureKind kind, QCustomPlot& plot, const FigureData& data);

void buildOpenLoopBode(QCustomPlot& plot, const FigureData& data);
void buildSensitivity(QCustomPlot& plot, const FigureData& data);
void buildTracking(QCustomPlot& plot, const FigureData& data);
void buildNoise(QCustomPlot& plot, const FigureData& data);
void buildResetElementDf(QCustomPlot& plot, const FigureData& data);
void buildStage(QCustomPlot& plot, const FigureData& data);

/// "m = 1.759 kg, c = 24.52 N·s/m, k = 2.137·10⁵ N/m" for legends and captions.
QString stageModelLabel(const MassSpringDamper& model);
/// For a measured stage, where the time-domain results come from: "simulated on the model fitted
/// to the measured FRF (m = …, delay … ms), not on the data", or in `compact` figures "simulated
/// on the fitted model (Stage tab)" for an axis label; empty for a model stage. Every time-domain
/// figure and the identified points carry it.
QString simulatedStageNote(const StudyResult& study, bool compact = false);

}  // namespace resetlab::ui
