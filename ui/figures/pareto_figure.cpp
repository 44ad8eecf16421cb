// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/pareto_figure.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "figures/plot_annotations.hpp"
#include "figures/plot_axes.hpp"
#include "figures/plot_curves.hpp"
#include "figures/plot_layout.hpp"
#include "figures/plot_style.hpp"

namespace resetlab::ui {

namespace {

struct Errors {
  std::vector<double> trackingNm, precisionNm;

  void add(const TuningEvaluation& e) {
    trackingNm.push_back(e.metrics.tracking.rms * 1e9);
    precisionNm.push_back(e.metrics.precision.rms * 1e9);
  }
};

// The values' range with a margin of 6 % of the span on each side (5 % of the value for one point).
QCPRange padded(const std::vector<double>& values) {
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double margin = *hi > *lo ? 0.06 * (*hi - *lo) : 0.05 * std::max(std::abs(*hi), 1e-3);
  return {*lo - margin, *hi + margin};
}

}  // namespace

void buildParetoFront(QCustomPlot& plot, const AutotuneResult& result) {
  QCPAxisRect* rect = resetPlot(plot, 1).front();
  setupLinearAxis(rect->axis(QCPAxis::atBottom), QStringLiteral("RMS tracking error [nm]"));
  setupLinearAxis(rect->axis(QCPAxis::atLeft), QStringLiteral("RMS error under measurement noise [nm]"));
  Errors feasible, front, start, best;
  for (const TuningEvaluation& e : result.evaluations)
    if (e.feasible) feasible.add(e);
  for (std::size_t i : result.pareto) front.add(result.evaluations[i]);
  if (feasible.trackingNm.empty()) {
    showPlotMessage(plot, QStringLiteral("No feasible candidate: no Pareto front"));
    return;
  }
  const QColor grey(170, 170, 170);
  addPoints(rect, feasible.trackingNm, feasible.precisionNm, grey, QCPScatterStyle::ssDisc,
            QStringLiteral("feasible candidates"), true, 3.0)
      ->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, grey, grey, 3.0));
  const QColor frontColor(0, 150, 90);
  QCPGraph* g = addCurve(rect, front.trackingNm, front.precisionNm, curvePen(frontColor, 1.4), QString::fromLatin1(kParetoFrontName));
  g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(frontColor, 1.4), QBrush(Qt::white), 6.0));
  g->setLineStyle(QCPGraph::lsLine);
  const TuningEvaluation& s = result.start();
  if (s.metrics.computed) {
    start.add(s);
    addPoints(rect, start.trackingNm, start.precisionNm, QColor(45, 45, 45), QCPScatterStyle::ssSquare,
              QStringLiteral("starting design"), true, 8.0);
  }
  if (result.found) {
    best.add(result.bestEvaluation());
    addPoints(rect, best.trackingNm, best.precisionNm, QColor(224, 82, 28), QCPScatterStyle::ssStar,
              QStringLiteral("best (lowest objective)"), true, 11.0);
  }
  std::vector<double> x = feasible.trackingNm, y = feasible.precisionNm;
  x.insert(x.end(), start.trackingNm.begin(), start.trackingNm.end());
  y.insert(y.end(), start.precisionNm.begin(), start.precisionNm.end());
  rect->axis(QCPAxis::atBottom)->setRange(padded(x));
  rect->axis(QCPAxis::atLeft)->setRange(padded(y));
  rect->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
}

}  // namespace resetlab::ui
