// SPDX-License-Identifier: GPL-3.0-or-later
// The stage P(jω) the design is analysed on (DESIGN §3.12): the model, or the measured points with
// the model the time domain runs on (the full-order fit of §3.17 with its error against each point
// on the right axes, or the mass-spring-damper fit), its delay included, and the band the fit is
// weighted towards with each controller's crossover.
#include <cmath>

#include "figures/display_format.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/figures.hpp"
#include "figures/plot_annotations.hpp"
#include "figures/plot_axes.hpp"
#include "figures/plot_curves.hpp"
#include "figures/plot_layout.hpp"
#include "figures/plot_style.hpp"
#include "resetlab/study/controller_responses.hpp"

namespace resetlab::ui {

namespace {

const QColor kDataColor(70, 70, 70);
const QColor kModelColor(46, 139, 60);
const QColor kBandColor(46, 139, 60, 28);
const QColor kFitColor(120, 160, 120);
const QColor kErrorColor(220, 120, 20);

// The measured points as magnitude (dB) and phase (°, unwrapped from the first point), with the
// design's extra delay.
BodeData measuredPoints(const MeasuredFrf& frf, double delay) {
  const FrfInterpolant data(frf);
  BodeData b;
  b.hz.reserve(frf.omega.size());
  for (std::size_t i = 0; i < frf.omega.size(); ++i) {
    b.hz.push_back(radPerSecToHz(frf.omega[i]));
    b.magnitudeDb.push_back(toDb(std::abs(frf.response[i])));
    b.phaseDeg.push_back(radToDeg(data.phase()[i] - frf.omega[i] * delay));
  }
  return b;
}

// The model's error against each data point, P̂/P in dB and degrees, on the right axes (orange).
void drawModelError(const std::vector<QCPAxisRect*>& rects, const MeasuredFrf& frf, const SimulatedStage& stage,
                    double extraDelay) {
  std::vector<double> hz, db, deg;
  double worstDb = 0.0, worstDeg = 0.0;
  for (std::size_t i = 0; i < frf.omega.size(); ++i) {
    const Complex q = stage.at(frf.omega[i]) / (frf.response[i] * delayFactor(frf.omega[i], extraDelay));
    hz.push_back(radPerSecToHz(frf.omega[i]));
    db.push_back(toDb(std::abs(q)));
    deg.push_back(radToDeg(std::arg(q)));
    worstDb = std::max(worstDb, std::abs(db.back()));
    worstDeg = std::max(worstDeg, std::abs(deg.back()));
  }
  const std::vector<double>* values[] = {&db, &deg};
  const double worst[] = {worstDb, worstDeg};
  const QString labels[] = {QStringLiteral("Model error [dB]"), QStringLiteral("Model error [°]")};
  for (int k = 0; k < 2; ++k) {
    QCPAxis* right = rects[static_cast<std::size_t>(k)]->axis(QCPAxis::atRight);
    setupLinearAxis(right, labels[k]);
    right->setVisible(true);
    right->grid()->setVisible(false);
    right->setLabelColor(kErrorColor);
    right->setTickLabelColor(kErrorColor);
    const double span = std::max(1.2 * worst[k], k == 0 ? 0.1 : 1.0);
    right->setRange(-span, span);
    QCPGraph* g = addPoints(rects[static_cast<std::size_t>(k)], hz, *values[k], kErrorColor, QCPScatterStyle::ssDot,
                            QStringLiteral("model error against the data (right axes)"), k == 0, 2.0);
    g->setValueAxis(right);
  }
}

}  // namespace

QString stageModelLabel(const MassSpringDamper& m) {
  return QStringLiteral("m = %1 kg, c = %2 N·s/m, k = %3 N/m")
      .arg(displayFixed(m.mass, 3), displayFixed(m.damping, 2), displayScientific(m.stiffness, 4));
}

QString simulatedStageNote(const StudyResult& study, bool compact) {
  if (study.design.plant.kind != PlantKind::MeasuredFrf || !study.simulated) return {};
  if (const std::shared_ptr<const StateSpace>& full = study.simulated->fullOrder) {
    if (compact) return QStringLiteral("simulated on the order-%1 model (Stage tab)").arg(full->order());
    return QStringLiteral("simulated on the full-order model (order %1) %2 the measured FRF, delay %3 ms, not on the data")
        .arg(QString::number(full->order()),
             study.fullOrderFit ? QStringLiteral("fitted to") : QStringLiteral("the design gives for"),
             displayFixed(study.simulated->delay * 1e3, 3));
  }
  if (compact) return QStringLiteral("simulated on the fitted model (Stage tab)");
  return QStringLiteral("simulated on the model fitted to the measured FRF (%1, delay %2 ms), not on the data")
      .arg(stageModelLabel(study.simulated->model), displayFixed(study.simulated->delay * 1e3, 3));
}

void buildStage(QCustomPlot& plot, const FigureData& data) {
  if (!data.study) return buildFigure(FigureKind::Stage, plot, data);
  const StudyResult& study = *data.study;
  const PlantSpec& spec = study.design.plant;
  const std::vector<QCPAxisRect*> rects = resetPlot(plot, 2);
  const bool measured = spec.kind == PlantKind::MeasuredFrf;
  const double f0 = spec.frf ? std::min(responseStartHz(), radPerSecToHz(spec.frf->omega.front())) : responseStartHz();
  const double f1 = spec.frf ? std::max(responseStopHz(study.design), radPerSecToHz(spec.frf->omega.back()))
                             : responseStopHz(study.design);
  const QString delay = spec.delay > 0.0 ? QStringLiteral(", delay %1 ms").arg(displayFixed(spec.delay * 1e3, 3)) : QString();

  std::vector<BodeCurve> curves;
  const std::vector<double> grid = logspace(f0, f1, 800);
  const bool fullOrder = measured && study.simulated && study.simulated->fullOrder;
  if (fullOrder) {
    const SimulatedStage& stage = *study.simulated;
    curves.push_back({bodeData([&stage](double w) { return stage.at(w); }, grid), curvePen(kModelColor, 1.8),
                      QStringLiteral("full-order model (order %1), for the time domain, delay %2 ms")
                          .arg(QString::number(stage.fullOrder->order()), displayFixed(stage.delay * 1e3, 3)),
                      true});
    if (study.fit) {
      const MassSpringDamperFit& fit = *study.fit;
      curves.push_back({bodeData([&fit, &spec](double w) { return fit.response(w) * delayFactor(w, spec.delay); }, grid),
                        curvePen(kFitColor, 1.2, Qt::DashLine),
                        QStringLiteral("mass-spring-damper fit, for the feedforward: %1").arg(stageModelLabel(fit.model)),
                        true});
    }
  } else if (study.simulated) {
    const PlantResponse model = plantResponse(*study.simulated);
    const QString name = measured ? QStringLiteral("fitted model, for the time domain: %1, delay %2 ms")
                                        .arg(stageModelLabel(study.simulated->model),
                                             displayFixed(study.simulated->delay * 1e3, 3))
                                  : QStringLiteral("model: %1%2").arg(stageModelLabel(spec.model), delay);
    curves.push_back({bodeData([&model](double w) { return model.at(w); }, grid),
                      curvePen(measured ? kModelColor : QColor(45, 45, 45), 1.6, measured ? Qt::DashLine : Qt::SolidLine),
                      name, true});
  }
  drawBode(rects, curves, f0, f1);
  if (spec.frf) {
    const BodeData points = measuredPoints(*spec.frf, measured ? spec.delay : 0.0);
    const QString name = measured ? QStringLiteral("measured FRF, %1 points%2 (the frequency analysis uses these)")
                                        .arg(QString::number(points.hz.size()), delay)
                                  : QStringLiteral("measured FRF the model was taken from, %1 points (not used)")
                                        .arg(QString::number(points.hz.size()));
    const double size = points.hz.size() > 400 ? 2.5 : 4.0;
    addPoints(rects[0], points.hz, points.magnitudeDb, kDataColor, QCPScatterStyle::ssDisc, name, true, size);
    addPoints(rects[1], points.hz, points.phaseDeg, kDataColor, QCPScatterStyle::ssDisc, name, false, size);
    // The phase axis spans the points too (drawBode fitted it to the model only).
    QCPRange range = rects[1]->axis(QCPAxis::atLeft)->range();
    for (double p : points.phaseDeg) {
      if (std::isfinite(p)) range.expand(p);
    }
    rects[1]->axis(QCPAxis::atLeft)->setRange(range);
    QCPRange mag = rects[0]->axis(QCPAxis::atLeft)->range();
    for (double m : points.magnitudeDb) {
      if (std::isfinite(m)) mag.expand(m);
    }
    rects[0]->axis(QCPAxis::atLeft)->setRange(mag);
  }
  if (fullOrder && spec.frf) drawModelError(rects, *spec.frf, *study.simulated, measured ? spec.delay : 0.0);
  if (measured) {
    const auto [lo, hi] = fitBandHz(study.design);
    addBand(rects[0], lo, hi, kBandColor);
    addBand(rects[1], lo, hi, kBandColor);
    QCPItemText* note = addNote(rects[0], 0.01, fullOrder ? 0.97 : 0.03,
            fullOrder && study.fullOrderFit
                ? QStringLiteral("shaded: the fit band %1–%2 Hz; worst model error there %3 dB at %4 Hz, %5° at %6 Hz; "
                                 "over all the data %7 dB, %8°")
                      .arg(displayFixed(lo, 0), displayFixed(hi, 0), displayFixed(study.fullOrderFit->band.magnitudeDb, 2),
                           displayFixed(study.fullOrderFit->band.magnitudeHz, 0),
                           displayFixed(study.fullOrderFit->band.phaseDeg, 2),
                           displayFixed(study.fullOrderFit->band.phaseHz, 0),
                           displayFixed(study.fullOrderFit->all.magnitudeDb, 2),
                           displayFixed(study.fullOrderFit->all.phaseDeg, 2))
            : study.fit && !study.stageError ? QStringLiteral("shaded: the fit band %1–%2 Hz; worst fit error there %3 dB, %4°")
                            .arg(displayFixed(lo, 0), displayFixed(hi, 0), displayFixed(study.fit->worstMagnitudeErrorDb, 2),
                                 displayFixed(study.fit->worstPhaseErrorDeg, 2))
                      : QStringLiteral("no fitted model: %1").arg(QString::fromStdString(study.stageError.value_or(""))),
            fullOrder ? Qt::AlignLeft | Qt::AlignBottom : Qt::AlignLeft | Qt::AlignTop);
    if (fullOrder) wrapWithinRect(note, note->text());
  }
  std::vector<CrossoverMark> crossovers;
  for (const ShownController& s : shownControllers(data))
    if (s.result->ok() && s.result->metrics.crossover)
      crossovers.push_back({radPerSecToHz(*s.result->metrics.crossover), s.color});
  addCrossoverMarkers(rects, crossovers, !data.compact);
  rects[0]->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
  if (!data.compact) placeLegendBelow(plot, 1, legendWidth(plot, data));
}

}  // namespace resetlab::ui
