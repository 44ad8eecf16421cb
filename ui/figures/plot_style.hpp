// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file plot_style.hpp
/// The look every ResetLab figure shares, and the small drawing helpers the figure builders use:
/// stacked axis rects with aligned margins, log frequency axes in Hz with decade ticks, dB and
/// degree axes, curves that drop non-finite points, markers and notes. Fonts are in points, so a
/// figure reads the same on screen, in a PNG and in a PDF page.
#include <span>
#include <vector>

#include <QColor>
#include <QPen>
#include <QString>

#include "figures/qcustomplot_include.hpp"

namespace resetlab::ui {

/// Font sizes (points) of the figures.
inline constexpr double kTickFontPt = 8.0;
inline constexpr double kLabelFontPt = 9.0;
inline constexpr double kLegendFontPt = 8.0;
inline constexpr double kNoteFontPt = 8.0;

/// Neutral colours: reference lines (0 dB, −180°), reference signals, grid.
QColor referenceLineColor();
QColor referenceSignalColor();

/// Clears `plot` (plottables, items, layout, legend) and lays out `rows` axis rects stacked
/// vertically with aligned left and right margins; the legend sits inside the first rect (top
/// right). Returns the rects from top to bottom.
/// With reuseLayoutBetweenBuilds, the rects of the previous build are kept when it had as many
/// rows, their axes restored to the state of new ones; QCustomPlot caches the rendered tick labels
/// per axis, so the first replot after a rebuild costs what any replot costs.
std::vector<QCPAxisRect*> resetPlot(QCustomPlot& plot, int rows = 1);

/// Lets resetPlot reuse the axis rects of `plot` (a window plot rebuilt on every edit).
void reuseLayoutBetweenBuilds(QCustomPlot& plot);

/// Log frequency axis in Hz over [fromHz, toHz]: ticks at every decade labelled 1, 10, 100, 1k,
/// 10k; minor ticks and a light grid at 2…9; title "Frequency [Hz]" unless `withTitle` is false.
void setupFrequencyAxis(QCPAxis* axis, double fromHz, double toHz, bool withTitle = true);
/// A linear axis with a title (units in brackets), tick and label fonts and the grid.
void setupLinearAxis(QCPAxis* axis, const QString& title);
/// A degree axis: ticks every `stepDeg` (multiples allowed when the range is large).
void setupPhaseAxis(QCPAxis* axis, const QString& title, double stepDeg = 45.0);
/// Sets the range of a value axis to the finite data of the visible graphs of `rect`, rounded
/// outwards to multiples of `step`, never narrower than `minSpan`, and clamped below at `floor`.
void fitValueAxis(QCPAxisRect* rect, double step, double minSpan, double floor = -1e300);

/// A solid pen of the given colour and width (points), with round joins.
QPen curvePen(const QColor& color, double width = 1.6, Qt::PenStyle style = Qt::SolidLine);

/// Width of the narrowest plot of a report page minus its margins, px.
inline constexpr double kReportPlotWidth = 580.0;

/// The points of a curve as a graph holds them. Shared, never changed once made: QCPGraph::setData
/// shares them, so a curve computed once (figure_curves.hpp) is drawn by any number of graphs
/// without a copy.
using CurvePoints = QSharedPointer<QCPGraphDataContainer>;
/// The points (x_i, yScale·y_i), dropping those where either is not finite.
CurvePoints curvePoints(std::span<const double> x, std::span<const double> y, double yScale = 1.0);

/// Adds a line graph to `rect` (bottom and left axes); points where x or y is not finite are
/// dropped. `legend` false keeps it out of the legend.
QCPGraph* addCurve(QCPAxisRect* rect, std::span<const double> x, std::span<const double> y, const QPen& pen,
                   const QString& name, bool legend = true);
/// The same with points made before (an empty curve if `points` is null).
QCPGraph* addCurve(QCPAxisRect* rect, const CurvePoints& points, const QPen& pen, const QString& name,
                   bool legend = true);
/// The same with markers and no connecting line.
QCPGraph* addPoints(QCPAxisRect* rect, std::span<const double> x, std::span<const double> y, const QColor& color,
                    QCPScatterStyle::ScatterShape shape, const QString& name, bool legend = true, double size = 6.0);
/// Moves the legend out of the axis rect into a row under the plot, up to `columns` entries per row
/// (fewer when the entries are too wide for them to fit side by side).
void placeLegendBelow(QCustomPlot& plot, int columns, double usableWidth = kReportPlotWidth);
/// A legend-only entry (an empty graph with this style), e.g. "markers: simulated identification".
void addLegendEntry(QCustomPlot& plot, const QPen& pen, const QCPScatterStyle& scatter, const QString& name);

/// A vertical line at x across `rect`, with an optional label near its top.
/// `labelRow` stacks labels of nearby markers: row 0 at the top, each row one line lower; row −1 at the
/// bottom, −2 one line above it, and so on.
void addVerticalMarker(QCPAxisRect* rect, double x, const QColor& color, const QString& label = {},
                       Qt::PenStyle style = Qt::DashLine, int labelRow = 0);
/// A horizontal line at y across `rect`.
void addHorizontalLine(QCPAxisRect* rect, double y, const QColor& color, Qt::PenStyle style = Qt::SolidLine);
/// A filled dot at (x, y) with an optional label placed next to it.
void addPointMarker(QCPAxisRect* rect, double x, double y, const QColor& color, const QString& label = {},
                    Qt::Alignment labelSide = Qt::AlignLeft | Qt::AlignBottom);
/// A text note at a position given as fractions of `rect` (0,0 top left), aligned by `alignment`.
QCPItemText* addNote(QCPAxisRect* rect, double fx, double fy, const QString& text,
                     Qt::Alignment alignment = Qt::AlignLeft | Qt::AlignTop, const QColor& color = Qt::black);
/// A shaded band between x0 and x1 over the full height of `rect`.
void addBand(QCPAxisRect* rect, double x0, double x1, const QColor& fill);

/// A message in the middle of the plot (a controller that could not be computed, no data yet).
void showPlotMessage(QCustomPlot& plot, const QString& message);

/// Hover helper for the window: the point of a visible graph nearest to `pixel` (within
/// `radius` pixels), described as "Reset PID A: 150 Hz, −3.21 dB"; empty if none is near.
QString nearestPointText(const QCustomPlot& plot, const QPointF& pixel, double radius = 12.0);

/// `count` log-spaced frequencies in Hz from `fromHz` to `toHz` (inclusive).
std::vector<double> hzGrid(double fromHz, double toHz, int count);
/// A number with `decimals` decimals and a typographic minus sign (−).
QString formatNumber(double value, int decimals);
/// A number with `significant` significant digits (e.g. 9.24×10⁵ as "9.24e5" → "9.24·10⁵").
QString formatScientific(double value, int significant = 3);

}  // namespace resetlab::ui
