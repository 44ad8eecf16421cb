// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/dashed_graph.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace resetlab::ui {

namespace {

bool finite(const QPointF& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

QPointF along(const QPointF& a, const QPointF& b, double fraction) { return a + (b - a) * fraction; }

}  // namespace

QVector<QLineF> dashSegments(const QVector<QPointF>& polyline, const std::vector<double>& pattern, double offset) {
  QVector<QLineF> dashes;
  const double period = std::accumulate(pattern.begin(), pattern.end(), 0.0);
  if (pattern.empty() || !(period > 0.0) || polyline.size() < 2) return dashes;
  // Where in the pattern the polyline starts.
  std::size_t index = 0;
  double left = pattern[0];  // of the current dash or gap
  bool on = true;
  for (double skip = std::fmod(std::max(offset, 0.0), period); skip > 0.0;) {
    if (skip < left) {
      left -= skip;
      break;
    }
    skip -= left;
    index = (index + 1) % pattern.size();
    left = pattern[index];
    on = !on;
  }
  for (qsizetype i = 1; i < polyline.size(); ++i) {
    const QPointF& a = polyline[i - 1];
    const QPointF& b = polyline[i];
    if (!finite(a) || !finite(b)) continue;
    const double length = QLineF(a, b).length();
    if (!(length > 0.0)) continue;
    double at = 0.0;  // pixels into this piece
    while (length - at > left) {
      if (on && left > 0.0) dashes.append(QLineF(along(a, b, at / length), along(a, b, (at + left) / length)));
      at += left;
      index = (index + 1) % pattern.size();
      left = pattern[index];
      on = !on;
    }
    if (on) dashes.append(QLineF(along(a, b, at / length), b));
    left -= length - at;
  }
  return dashes;
}

void DashedGraph::drawLinePlot(QCPPainter* painter, const QVector<QPointF>& lines) const {
  const QPen pen = painter->pen();
  const bool exact = painter->modes().testFlag(QCPPainter::pmVectorized) || painter->modes().testFlag(QCPPainter::pmNoCaching);
  if (exact || pen.style() == Qt::SolidLine || pen.style() == Qt::NoPen || pen.color().alpha() == 0) {
    QCPGraph::drawLinePlot(painter, lines);
    return;
  }
  // Qt's patterns are in pen widths (a width below 1 counts as 1).
  const double unit = std::max(pen.widthF(), 1.0);
  std::vector<double> pattern;
  for (qreal length : pen.dashPattern()) pattern.push_back(length * unit);
  const QVector<QLineF> dashes = dashSegments(lines, pattern, pen.dashOffset() * unit);
  QPen solid = pen;
  solid.setStyle(Qt::SolidLine);
  painter->save();
  painter->setPen(solid);
  applyDefaultAntialiasingHint(painter);
  painter->drawLines(dashes);
  painter->restore();
}

}  // namespace resetlab::ui
