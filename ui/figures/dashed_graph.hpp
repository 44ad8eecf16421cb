// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file dashed_graph.hpp
/// Dashed and dotted curves that stay cheap to draw on screen.
///
/// Qt's dash stroker turns a wide dashed polyline into a filled outline, vertex by vertex: a
/// 600-point dashed Bode curve took about 1 ms per replot, as much as all the solid curves of a
/// plot together. On screen DashedGraph cuts the polyline into its dashes in pixel space and draws
/// them as plain solid lines, which go through the fast line rasteriser. Vector output (PDF, SVG)
/// and the exports, which QCustomPlot draws without its caches, keep Qt's exact dashes.
#include <QLineF>
#include <QPointF>
#include <QVector>
#include <vector>

#include "figures/qcustomplot_include.hpp"

namespace resetlab::ui {

/// The "on" pieces of `polyline` for a dash `pattern` of alternating on/off lengths (pixels,
/// starting with "on", at least one entry > 0), the pattern running on along the whole polyline
/// from `offset` pixels into it. A vertex with a non-finite coordinate breaks the line; the pattern
/// goes on after the gap.
QVector<QLineF> dashSegments(const QVector<QPointF>& polyline, const std::vector<double>& pattern, double offset = 0.0);

/// A graph for a dashed or dotted pen (drawn as QCPGraph draws it where exact dashes are asked for).
class DashedGraph : public QCPGraph {
public:
  using QCPGraph::QCPGraph;

protected:
  void drawLinePlot(QCPPainter* painter, const QVector<QPointF>& lines) const override;
};

}  // namespace resetlab::ui
