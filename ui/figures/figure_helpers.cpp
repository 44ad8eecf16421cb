// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/figure_helpers.hpp"
#include "figures/plot_annotations.hpp"
#include "figures/plot_axes.hpp"
#include "figures/plot_curves.hpp"
#include "figures/plot_style.hpp"

#include <algorithm>
#include <cmath>

#include "resetlab/lti/loop_metrics.hpp"

namespace resetlab::ui {

bool FigureData::isShown(const std::string& name) const {
  return shown.empty() || std::find(shown.begin(), shown.end(), name) != shown.end();
}

void IdentifiedPoints::insert(const IdentificationPoint& point) {
  if (point.diverged || !std::isfinite(point.sensitivity.real()) || !std::isfinite(point.complementary.real())) return;
  const double f = radPerSecToHz(point.omega);
  const auto at = std::lower_bound(hz.begin(), hz.end(), f) - hz.begin();
  hz.insert(hz.begin() + at, f);
  sensitivity.insert(sensitivity.begin() + at, point.sensitivity);
  complementary.insert(complementary.begin() + at, point.complementary);
  peak.insert(peak.begin() + at, point.peak);
  resetsPerPeriod.insert(resetsPerPeriod.begin() + at, point.resetsPerPeriod);
}

std::vector<DfUnreliableBand> IdentifiedPoints::unreliableBands() const { return dfUnreliableBands(hz, resetsPerPeriod); }

FigureData onlyControllers(const FigureData& data, std::vector<std::string> names) {
  FigureData out;
  out.study = data.study;
  for (const std::string& n : names) {
    if (auto it = data.identified.find(n); it != data.identified.end()) out.identified.insert(*it);
    if (auto it = data.curves.find(n); it != data.curves.end()) out.curves.insert(*it);
  }
  out.shown = std::move(names);
  return out;
}

std::map<std::string, IdentifiedPoints> identifiedPoints(const StudyResult& study) {
  std::map<std::string, IdentifiedPoints> out;
  for (const ControllerResult& c : study.controllers) {
    if (!c.identification) continue;
    const IdentificationResult& id = *c.identification;
    IdentifiedPoints& p = out[c.spec.name];
    for (std::size_t k = 0; k < id.omega.size(); ++k) {
      if (!id.computed[k] || id.diverged[k]) continue;
      p.hz.push_back(radPerSecToHz(id.omega[k]));
      p.sensitivity.push_back(id.sensitivity[k]);
      p.complementary.push_back(id.complementary[k]);
      p.peak.push_back(id.peak[k]);
      p.resetsPerPeriod.push_back(id.resetsPerPeriod[k]);
    }
  }
  return out;
}

const SimulationResult* runOf(const ControllerResult& controller, SimulationCase which) {
  const std::shared_ptr<const SimulationResult>& run =
      which == SimulationCase::Tracking ? controller.trackingRun : controller.noiseRun;
  return run && !run->t.empty() ? run.get() : nullptr;
}

int drawHighlights(QCustomPlot& plot, const std::vector<TourHighlight>& highlights, const QString& fileStem) {
  static const QColor tint(255, 196, 0, 60);
  static const QColor edge(191, 128, 0);
  int drawn = 0;
  for (const TourHighlight& h : highlights) {
    if (QString::fromStdString(h.figure) != fileStem) continue;
    const QList<QCPAxisRect*> rects = plot.axisRects();
    for (int i = 0; i < rects.size(); ++i) {
      addBand(rects[i], h.from, h.to, tint);
      if (i == 0) addVerticalMarker(rects[i], h.from, edge, QString::fromStdString(h.label), Qt::DotLine, -1 - drawn);
      else addVerticalMarker(rects[i], h.from, edge, QString(), Qt::DotLine);
      addVerticalMarker(rects[i], h.to, edge, QString(), Qt::DotLine);
    }
    ++drawn;
  }
  return drawn;
}

QString controllerLabel(const ControllerSpec& c) { return QString::fromStdString(c.labelOrName()); }

QString controllerLabel(const ControllerResult& c) { return controllerLabel(c.spec); }

std::vector<ShownController> shownControllers(const FigureData& data) {
  std::vector<ShownController> out;
  if (!data.study) return out;
  const auto& all = data.study->controllers;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (!data.isShown(all[i].spec.name)) continue;
    out.push_back({&all[i], controllerColor(all[i].spec.name, static_cast<int>(i)), controllerLabel(all[i])});
  }
  return out;
}

BodeData bodeData(const std::function<Complex(double omega)>& response, const std::vector<double>& hz) {
  std::vector<Complex> values(hz.size());
  for (std::size_t i = 0; i < hz.size(); ++i) values[i] = response(hzToRadPerSec(hz[i]));
  return bodeData(hz, values);
}

BodeData bodeData(const std::vector<double>& hz, const std::vector<Complex>& values) {
  BodeData b;
  b.hz = hz;
  const std::vector<double> phase = unwrappedPhase(values);
  b.magnitudeDb.resize(hz.size());
  b.phaseDeg.resize(hz.size());
  for (std::size_t i = 0; i < hz.size(); ++i) {
    b.magnitudeDb[i] = toDb(std::abs(values[i]));
    b.phaseDeg[i] = radToDeg(phase[i]);
  }
  return b;
}

double legendWidth(const QCustomPlot& plot, const FigureData& data) {
  return data.compact && plot.width() > 0 ? plot.width() - 16.0 : kReportPlotWidth;
}


void noteFailures(QCPAxisRect* rect, const std::vector<ShownController>& shown, bool compact) {
  QStringList lines;
  for (const ShownController& s : shown) {
    if (s.result->ok()) continue;
    // The window gives the reason once, in the notes under the metrics table, where it fits.
    lines << (compact ? QStringLiteral("%1: not computed").arg(s.label)
                      : QStringLiteral("%1 could not be computed: %2").arg(s.label, QString::fromStdString(*s.result->error)));
  }
  if (lines.isEmpty()) return;
  // Compact: top right, clear of the window's legends (bottom left or top right of the rect below).
  QCPItemText* note = compact ? addNote(rect, 0.99, 0.02, lines.join(QLatin1Char('\n')), Qt::AlignRight | Qt::AlignTop,
                                        QColor(150, 30, 30))
                              : addNote(rect, 0.01, 0.98, lines.join(QLatin1Char('\n')), Qt::AlignLeft | Qt::AlignBottom,
                                        QColor(150, 30, 30));
  note->setPen(QPen(QColor(150, 30, 30), 1));
  wrapWithinRect(note, lines.join(QLatin1Char('\n')));
}

void drawBode(const std::vector<QCPAxisRect*>& rects, const std::vector<BodeCurve>& curves, double fromHz,
              double toHz, double phaseStepDeg) {
  std::vector<BodePoints> points;
  for (const BodeCurve& c : curves)
    points.push_back({curvePoints(c.data.hz, c.data.magnitudeDb), curvePoints(c.data.hz, c.data.phaseDeg), c.pen, c.name, c.legend});
  drawBode(rects, points, fromHz, toHz, phaseStepDeg);
}

void drawBode(const std::vector<QCPAxisRect*>& rects, const std::vector<BodePoints>& curves, double fromHz,
              double toHz, double phaseStepDeg) {
  QCPAxisRect* mag = rects.at(0);
  QCPAxisRect* phase = rects.at(1);
  setupFrequencyAxis(mag->axis(QCPAxis::atBottom), fromHz, toHz, false);
  setupFrequencyAxis(phase->axis(QCPAxis::atBottom), fromHz, toHz, true);
  setupLinearAxis(mag->axis(QCPAxis::atLeft), QStringLiteral("Magnitude [dB]"));
  setupPhaseAxis(phase->axis(QCPAxis::atLeft), QStringLiteral("Phase [°]"), phaseStepDeg);
  for (const BodePoints& c : curves) {
    addCurve(mag, c.magnitude, c.pen, c.name, c.legend);
    addCurve(phase, c.phase, c.pen, c.name, false);
  }
  fitValueAxis(mag, 20.0, 40.0, -200.0);
  fitValueAxis(phase, phaseStepDeg, 2.0 * phaseStepDeg);
}

}  // namespace resetlab::ui
