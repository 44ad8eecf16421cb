// SPDX-License-Identifier: GPL-3.0-or-later
// The open-loop describing function L_DF(jω) = C_DF(jω)·P(jω) of every shown controller, with its
// crossover and phase margin marked.
#include "figures/display_format.hpp"
#include "figures/figure_curves.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/figures.hpp"
#include "figures/plot_annotations.hpp"
#include "figures/plot_layout.hpp"
#include "figures/plot_style.hpp"
#include "resetlab/study/controller_responses.hpp"

namespace resetlab::ui {

void buildOpenLoopBode(QCustomPlot& plot, const FigureData& data) {
  if (!data.study) return buildFigure(FigureKind::OpenLoopBode, plot, data);
  const StudyResult& study = *data.study;
  const std::vector<QCPAxisRect*> rects = resetPlot(plot, 2);
  const std::vector<ShownController> shown = shownControllers(data);
  const double f0 = responseStartHz();
  const double f1 = responseStopHz(study.design);
  std::vector<BodePoints> curves;
  for (const ShownController& s : shown) {
    if (!s.result->ok()) continue;
    const Controller& c = s.result->controller;
    BodePoints curve;
    const std::shared_ptr<const ControllerCurves> points = curvesOf(data, *s.result);
    curve.magnitude = points->openLoopDb;
    curve.phase = points->openLoopDeg;
    curve.pen = curvePen(s.color);
    const LoopMetrics& m = s.result->metrics;
    QString name = s.label + (hasElement(c) ? QStringLiteral(" (DF)") : QString());
    if (data.compact) {
      curve.name = name;
      curves.push_back(std::move(curve));
      continue;
    }
    if (m.crossover && m.phaseMarginDeg)
      name += QStringLiteral(": f_c %1 Hz, PM %2°")
                  .arg(displayFixed(radPerSecToHz(*m.crossover), 1), displayFixed(*m.phaseMarginDeg, 1));
    name += m.gainMarginDb ? QStringLiteral(", GM %1 dB").arg(displayFixed(*m.gainMarginDb, 1)) : QStringLiteral(", GM none");
    curve.name = name;
    curves.push_back(std::move(curve));
  }
  drawBode(rects, curves, f0, f1);
  addHorizontalLine(rects[0], 0.0, referenceLineColor());
  addHorizontalLine(rects[1], -180.0, referenceLineColor());
  for (const ShownController& s : shown) {
    if (!s.result->ok()) continue;
    const LoopMetrics& m = s.result->metrics;
    if (!m.crossover) continue;
    const double fc = radPerSecToHz(*m.crossover);
    addVerticalMarker(rects[0], fc, s.color);
    addVerticalMarker(rects[1], fc, s.color);
    addPointMarker(rects[0], fc, 0.0, s.color);
    if (m.phaseMarginDeg) addPointMarker(rects[1], fc, -180.0 + *m.phaseMarginDeg, s.color);
    if (m.gainMarginDb && m.phaseCrossover)
      addPointMarker(rects[0], radPerSecToHz(*m.phaseCrossover), -*m.gainMarginDb, s.color);
  }
  addNote(rects[1], 0.01, 0.03,
          data.compact ? QStringLiteral("dots: f_c (PM) and the −180° crossing (GM)")
                       : QStringLiteral("dots: gain crossover f_c (PM = 180° + ∠L there) and the −180° crossing (GM)"));
  rects[0]->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignLeft);
  if (curves.empty()) showPlotMessage(plot, QStringLiteral("No controller of the design could be computed"));
  noteFailures(rects[0], shown, data.compact);
}

}  // namespace resetlab::ui
