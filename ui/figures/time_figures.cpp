// SPDX-License-Identifier: GPL-3.0-or-later
// Time-domain figures: the tracking error on the paper's triangular reference (Fig. 9) and the
// steady-state error under measurement noise (Fig. 10), errors r − y in nm.
#include <algorithm>
#include <cmath>

#include "figures/display_format.hpp"
#include "figures/figure_curves.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/figures.hpp"
#include "figures/plot_annotations.hpp"
#include "figures/plot_axes.hpp"
#include "figures/plot_curves.hpp"
#include "figures/plot_layout.hpp"
#include "figures/plot_style.hpp"

namespace resetlab::ui {

namespace {

// Why a controller has no run to show; the window, short of room, points to its notes instead.
QString missingRunNote(const ShownController& s, bool compact) {
  return compact ? QStringLiteral("%1: no run (see the notes)").arg(s.label)
                 : QString::fromStdString(*s.result->timeDomainError);
}

QString divergedNote(const ShownController& s, const SimulationResult& r) {
  return QStringLiteral("%1: the simulation diverged at t = %2 s (shown up to there)")
      .arg(s.label, displayFixed(r.divergenceTime.value_or(r.t.empty() ? 0.0 : r.t.back()), 4));
}

}  // namespace

void buildTracking(QCustomPlot& plot, const FigureData& data) {
  if (!data.study) return buildFigure(FigureKind::Tracking, plot, data);
  const StudyResult& study = *data.study;
  QCPAxisRect* rect = resetPlot(plot, 1).front();
  const std::vector<ShownController> shown = shownControllers(data);
  setupLinearAxis(rect->axis(QCPAxis::atBottom), QStringLiteral("Time [s]"));
  setupLinearAxis(rect->axis(QCPAxis::atLeft), QStringLiteral("Tracking error r − y [nm]"));
  QCPAxis* refAxis = rect->axis(QCPAxis::atRight);
  setupLinearAxis(refAxis, QStringLiteral("Reference r [nm]"));
  refAxis->setVisible(true);
  refAxis->grid()->setVisible(false);
  refAxis->setLabelColor(referenceSignalColor());
  refAxis->setTickLabelColor(referenceSignalColor());

  QStringList notes;
  const SimulationResult* first = nullptr;
  double tEnd = 0.0;
  for (const ShownController& s : shown) {
    const SimulationResult* r = s.result->ok() ? runOf(*s.result, SimulationCase::Tracking) : nullptr;
    if (!r) {
      if (s.result->ok() && s.result->timeDomainError) notes << missingRunNote(s, data.compact);
      continue;
    }
    const std::shared_ptr<const ControllerCurves> points = curvesOf(data, *s.result);
    if (!first) {
      first = r;
      // The reference, behind the errors, on the right axis.
      QCPGraph* g = addCurve(rect, points->referenceNm, curvePen(referenceSignalColor(), 1.0, Qt::DashLine),
                             QStringLiteral("reference r (right axis)"));
      g->setValueAxis(refAxis);
    }
    tEnd = std::max(tEnd, r->t.back());
    QString name = s.label;
    if (s.result->tracking && !data.compact)
      name += QStringLiteral(": RMS %1 nm, max %2 nm")
                  .arg(displayFixed(s.result->tracking->rms * 1e9, 1), displayFixed(s.result->tracking->max * 1e9, 1));
    addCurve(rect, points->trackingErrorNm, curvePen(s.color, 1.3), name);
    if (r->diverged) notes << divergedNote(s, *r);
  }
  if (!first) {
    showPlotMessage(plot, QStringLiteral("No tracking simulation to show"));
    noteFailures(rect, shown, data.compact);
    return;
  }
  rect->axis(QCPAxis::atBottom)->setRange(0.0, tEnd);
  const double amp = study.design.scenario.trajectory.amplitude * 1e9;
  refAxis->setRange(-1.15 * amp, 1.15 * amp);
  fitValueAxis(rect, 10.0, 40.0);
  const QCPRange yr = rect->axis(QCPAxis::atLeft)->range();
  const double span = std::max(std::abs(yr.lower), std::abs(yr.upper));
  rect->axis(QCPAxis::atLeft)->setRange(-span, span);
  addHorizontalLine(rect, 0.0, referenceLineColor());
  // The metrics' window: from the end of the first move to the end of the last; the settle after
  // it is in neither figure.
  if (const TimeDomainInputs* in = study.inputs.get()) {
    addVerticalMarker(rect, static_cast<double>(in->firstMoveEnd) / study.design.samplingHz, referenceLineColor(),
                      QStringLiteral("RMS window →"), Qt::DotLine);
    if (in->lastMoveEnd + 1 < in->tracking.reference.size())
      addVerticalMarker(rect, static_cast<double>(in->lastMoveEnd) / study.design.samplingHz, referenceLineColor(),
                        QStringLiteral("← RMS window"), Qt::DotLine, 0, true);
  }
  if (!notes.isEmpty())
    addNote(rect, 0.01, 0.98, notes.join(QLatin1Char('\n')), Qt::AlignLeft | Qt::AlignBottom, QColor(150, 30, 30));
  // On a measured stage the runs use the fitted model: said on the axis (the caption says which).
  if (const QString stage = simulatedStageNote(study, true); !stage.isEmpty())
    rect->axis(QCPAxis::atBottom)->setLabel(QStringLiteral("Time [s], ") + stage);
  placeLegendBelow(plot, 2, legendWidth(plot, data));
  noteFailures(rect, shown, data.compact);
}

void buildNoise(QCustomPlot& plot, const FigureData& data) {
  if (!data.study) return buildFigure(FigureKind::Noise, plot, data);
  const StudyResult& study = *data.study;
  const std::vector<ShownController> all = shownControllers(data);
  struct Shown {
    ShownController controller;
    const SimulationResult* run;
    std::shared_ptr<const ControllerCurves> points;
  };
  std::vector<Shown> runs;
  QStringList notes;
  for (const ShownController& s : all) {
    const SimulationResult* r = s.result->ok() ? runOf(*s.result, SimulationCase::Noise) : nullptr;
    if (r) runs.push_back({s, r, curvesOf(data, *s.result)});
    else if (s.result->ok() && s.result->timeDomainError) notes << missingRunNote(s, data.compact);
  }
  // One strip per controller, as Fig. 10; more than a few strips would be too low to read, so
  // beyond them the errors share one axis with a legend, as the tracking figure has them.
  constexpr std::size_t kMostStrips = 4;
  const bool overlaid = runs.size() > kMostStrips;
  const int strips = overlaid ? 1 : std::max<int>(1, static_cast<int>(runs.size()));
  const std::vector<QCPAxisRect*> rects = resetPlot(plot, strips);
  plot.legend->setVisible(overlaid && !runs.empty());
  if (runs.empty()) {
    setupLinearAxis(rects[0]->axis(QCPAxis::atBottom), QStringLiteral("Time [s]"));
    setupLinearAxis(rects[0]->axis(QCPAxis::atLeft), QStringLiteral("Error r − y [nm]"));
    showPlotMessage(plot, QStringLiteral("No noise simulation to show"));
    noteFailures(rects[0], all, data.compact);
    return;
  }
  double peak = 0.0;
  double tEnd = 0.0;
  for (const Shown& run : runs) {
    peak = std::max(peak, run.points->noisePeakNm);
    tEnd = std::max(tEnd, run.run->t.back());
  }
  const double step = peak > 40.0 ? 20.0 : (peak > 10.0 ? 5.0 : 2.0);
  const double lim = std::max(step, std::ceil(1.1 * peak / step) * step);
  const double window = study.design.scenario.noise.window;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const ShownController& s = runs[i].controller;
    const SimulationResult* r = runs[i].run;
    QCPAxisRect* rect = rects[overlaid ? 0 : i];
    QString text = s.label;
    if (s.result->noise)
      text += QStringLiteral(": max %1 nm, RMS %2 nm").arg(displayFixed(s.result->noise->max * 1e9, 1),
                                                          displayFixed(s.result->noise->rms * 1e9, 2));
    if (r->diverged) text += QStringLiteral(" — diverged");
    const bool first = !overlaid || i == 0;  // the rect's first run: its axes, window and zero line
    if (first) {
      const bool last = overlaid || i + 1 == runs.size();
      setupLinearAxis(rect->axis(QCPAxis::atBottom), last ? QStringLiteral("Time [s]") : QString());
      setupLinearAxis(rect->axis(QCPAxis::atLeft), QStringLiteral("r − y [nm]"));
      rect->axis(QCPAxis::atBottom)->setRange(0.0, tEnd);
      rect->axis(QCPAxis::atLeft)->setRange(-lim, lim);
      addBand(rect, std::max(0.0, r->t.back() - window), r->t.back(), QColor(235, 235, 235));
    }
    addCurve(rect, runs[i].points->noiseErrorNm, curvePen(s.color, 0.9), overlaid ? text : s.label);
    if (first) addHorizontalLine(rect, 0.0, referenceLineColor());
    if (overlaid) continue;
    addNote(rect, 0.01, 0.04, text + QStringLiteral(" over the last %1 s (shaded)").arg(displayFixed(window, 2)),
            Qt::AlignLeft | Qt::AlignTop, s.color);
  }
  if (overlaid) {
    addNote(rects[0], 0.01, 0.04, QStringLiteral("RMS over the last %1 s (shaded)").arg(displayFixed(window, 2)),
            Qt::AlignLeft | Qt::AlignTop, QColor(90, 90, 90));
    placeLegendBelow(plot, 2, legendWidth(plot, data));
  }
  const double amp = study.design.scenario.noise.amplitude * 1e9;
  QString noiseNote = QStringLiteral("measurement noise: uniform in ±%1 nm, seed %2")
                          .arg(displayFixed(amp, 0), QString::number(study.design.scenario.noise.seed));
  if (const QString stage = simulatedStageNote(study, true); !stage.isEmpty())
    rects.back()->axis(QCPAxis::atBottom)->setLabel(QStringLiteral("Time [s], ") + stage);
  addNote(rects.back(), 0.99, 0.96, noiseNote, Qt::AlignRight | Qt::AlignBottom, QColor(90, 90, 90));
  if (!notes.isEmpty())
    addNote(rects.back(), 0.01, 0.96, notes.join(QLatin1Char('\n')), Qt::AlignLeft | Qt::AlignBottom, QColor(150, 30, 30));
  noteFailures(rects.back(), all, data.compact);
}

}  // namespace resetlab::ui
