// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file plot_annotations.hpp
/// What a figure marks beside its curves: vertical and horizontal reference lines, labelled
/// points, notes, shaded bands, and a message in place of curves.
#include <vector>

#include <QString>

#include "figures/plot_style.hpp"

namespace resetlab::ui {

/// A vertical line at x across `rect`, with an optional label near its top.
/// `labelRow` stacks labels of nearby markers: row 0 at the top, each row one line lower; row −1 at the
/// bottom, −2 one line above it, and so on. The label reads to the right of the line, or to its left
/// with `labelLeft` (a line near the right edge); where it would run out of the rect it ends at the
/// rect's edge instead, and where it is wider than the rect it is broken into lines. Returns the
/// label (null without one).
QCPItemText* addVerticalMarker(QCPAxisRect* rect, double x, const QColor& color, const QString& label = {},
                               Qt::PenStyle style = Qt::DashLine, int labelRow = 0, bool labelLeft = false);
/// A controller's crossover, for addCrossoverMarkers.
struct CrossoverMark {
  double hz = 0.0;
  QColor color;
};

/// A dashed line at each crossover across every rect of `rects`. With `labelled`, the first rect
/// carries one label "f_c 150 Hz" per distinct frequency (in the colour of the first controller
/// there), the labels stacked up from its bottom so that close crossovers stay readable.
void addCrossoverMarkers(const std::vector<QCPAxisRect*>& rects, const std::vector<CrossoverMark>& marks,
                         bool labelled = true);

/// A horizontal line at y across `rect`.
void addHorizontalLine(QCPAxisRect* rect, double y, const QColor& color, Qt::PenStyle style = Qt::SolidLine);
/// A filled dot at (x, y) with an optional label placed next to it.
void addPointMarker(QCPAxisRect* rect, double x, double y, const QColor& color, const QString& label = {},
                    Qt::Alignment labelSide = Qt::AlignLeft | Qt::AlignBottom);
/// A text note at a position given as fractions of `rect` (0,0 top left), aligned by `alignment`.
QCPItemText* addNote(QCPAxisRect* rect, double fx, double fy, const QString& text,
                     Qt::Alignment alignment = Qt::AlignLeft | Qt::AlignTop, const QColor& color = Qt::black);
/// Keeps `note` whole within its axis rect: once the layout has sized the rect, `text` is broken
/// into lines that fit it.
void wrapWithinRect(QCPItemText* note, const QString& text);
/// A shaded band between x0 and x1 over the full height of `rect`.
void addBand(QCPAxisRect* rect, double x0, double x1, const QColor& fill);

/// A message in the middle of the plot (a controller that could not be computed, no data yet).
void showPlotMessage(QCustomPlot& plot, const QString& message);

}  // namespace resetlab::ui
