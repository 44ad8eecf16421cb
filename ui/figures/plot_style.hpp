// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file plot_style.hpp
/// The look every ResetLab figure shares: fonts in points (so a figure reads the same on screen,
/// in a PNG and in a PDF page), neutral colours, the axis style and the curve pens.
#include <string>

#include <QColor>
#include <QFont>
#include <QPen>

#include "figures/qcustomplot_include.hpp"

namespace resetlab::ui {

/// Font sizes (points) of the figures.
inline constexpr double kTickFontPt = 8.0;
inline constexpr double kLabelFontPt = 9.0;
inline constexpr double kLegendFontPt = 8.0;
inline constexpr double kNoteFontPt = 8.0;

/// Width of the narrowest plot of a report page minus its margins, px.
inline constexpr double kReportPlotWidth = 580.0;

/// Neutral colours: reference lines (0 dB, −180°), reference signals, grid.
QColor referenceLineColor();
QColor referenceSignalColor();

/// The colour of a controller in every plot: PID (dark grey), Reset PID A (blue), Reset PID B
/// (red-orange) by name, any other by its index in the design from a palette of four others.
QColor controllerColor(const std::string& name, int index);

/// The plot's font at `points`, without ligatures (exported text stays searchable).
QFont plotFont(const QCustomPlot& plot, double points, bool bold = false);

/// Fonts, pens, ticks and grid of an axis in ResetLab's style.
void styleAxis(QCPAxis* axis);

/// A solid pen of the given colour and width (points), with round joins.
QPen curvePen(const QColor& color, double width = 1.6, Qt::PenStyle style = Qt::SolidLine);

}  // namespace resetlab::ui
