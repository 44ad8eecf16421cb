// SPDX-License-Identifier: GPL-3.0-or-later
// |S_DF| and |T_DF| from the describing function (lines) with the closed-loop identification of the
// sampled loop (markers), as in the paper's Figs. 12 and 13; for the reset controllers also the
// pseudo-sensitivity of the closed-loop harmonics, the identified peaks and the bands where the
// loop resets more than twice per period (DESIGN §3.11).
#include <cmath>
#include <limits>

#include "figures/display_format.hpp"
#include "figures/figure_curves.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/figures.hpp"
#include "figures/plot_annotations.hpp"
#include "figures/plot_axes.hpp"
#include "figures/plot_curves.hpp"
#include "figures/plot_layout.hpp"
#include "figures/plot_style.hpp"
#include "resetlab/harmonics/closed_loop_harmonics.hpp"
#include "resetlab/study/controller_responses.hpp"

namespace resetlab::ui {

namespace {

// Shades the bands of `id` where the loop reset more than twice per period, half a sweep step
// wider on each side (the true edge lies between a point above two and its neighbour), and
// labels each with the controller and its largest count. Returns whether it drew any.
bool drawUnreliableBands(QCPAxisRect* rect, const IdentifiedPoints& id, const ShownController& s, int row, bool compact) {
  const std::vector<DfUnreliableBand> bands = id.unreliableBands();
  if (bands.empty()) return false;
  const double halfStep = id.hz.size() > 1 ? std::sqrt(id.hz[1] / id.hz[0]) : 1.05;
  QColor fill = s.color;
  fill.setAlpha(34);
  // "resets", or a HIGS's "switches to gain mode" (elementEvents).
  const QString events = s.result && hasElement(s.result->controller)
                             ? QString::fromLatin1(elementEvents(s.result->controller, compact))
                             : QStringLiteral("resets");
  for (const DfUnreliableBand& b : bands) {
    const double lo = b.lowHz / halfStep, hi = b.highHz * halfStep;
    addBand(rect, lo, hi, fill);
    const QString text = compact ? QStringLiteral("%1: ≤ %2 %3/period").arg(s.label, QString::number(b.maxResetsPerPeriod), events)
                                 : QStringLiteral("%1: up to %2 %3 per period (%4–%5 Hz): the DF does not hold")
                                       .arg(s.label, QString::number(b.maxResetsPerPeriod), events,
                                            displayFixed(b.lowHz, 0), displayFixed(b.highHz, 0));
    // On a pale ground: in a short plot the stacked labels reach down to the curves.
    if (QCPItemText* label = addVerticalMarker(rect, lo, s.color, text, Qt::NoPen, row))
      label->setBrush(QColor(255, 255, 255, 200));
  }
  return true;
}

}  // namespace

ClosedLoopDrawn drawClosedLoopPanel(QCPAxisRect* rect, const FigureData& data, ClosedLoopPanel which, bool legend,
                                    bool frequencyTitle) {
  const StudyResult& study = *data.study;
  const bool isS = which == ClosedLoopPanel::Sensitivity;
  const double f0 = responseStartHz();
  const double f1 = responseStopHz(study.design);
  setupFrequencyAxis(rect->axis(QCPAxis::atBottom), f0, f1, frequencyTitle);
  setupLinearAxis(rect->axis(QCPAxis::atLeft), isS ? QStringLiteral("|S| [dB]") : QStringLiteral("|T| [dB]"));
  ClosedLoopDrawn drawn;
  int bandRow = 0;
  for (const ShownController& s : shownControllers(data)) {
    if (!s.result->ok()) continue;
    ++drawn.controllers;
    const std::shared_ptr<const ControllerCurves> points = curvesOf(data, *s.result);
    const LoopMetrics& m = s.result->metrics;
    QString name = s.label;
    if (!data.compact) {
      name += QStringLiteral(": peak |S| %1 dB").arg(displayFixed(m.peakSensitivityDb, 2));
      if (m.bandwidth) name += QStringLiteral(", BW %1 Hz").arg(displayFixed(radPerSecToHz(*m.bandwidth), 0));
    }
    addCurve(rect, isS ? points->sensitivityDb : points->complementaryDb, curvePen(s.color), name, legend);
    if (isS) addPointMarker(rect, radPerSecToHz(m.peakSensitivityFrequency), m.peakSensitivityDb, s.color);
    else if (m.bandwidth) addPointMarker(rect, radPerSecToHz(*m.bandwidth), -3.0, s.color);
    if (isS && points->pseudoSensitivityDb) {
      QCPGraph* g = addCurve(rect, points->pseudoSensitivityDb, curvePen(s.color, 1.2, Qt::DashLine),
                             s.label + QStringLiteral(" |S_∞|"), false);
      g->setProperty(kHarmonicsProperty, QString::fromStdString(s.result->spec.name));
      drawn.harmonics = true;
    }

    const auto it = data.identified.find(s.result->spec.name);
    if (it == data.identified.end() || it->second.hz.empty()) continue;
    const IdentifiedPoints& id = it->second;
    const std::vector<Complex>& values = isS ? id.sensitivity : id.complementary;
    std::vector<double> idDb(id.hz.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < id.hz.size() && i < values.size(); ++i) idDb[i] = toDb(std::abs(values[i]));
    addPoints(rect, id.hz, idDb, s.color, QCPScatterStyle::ssCircle, s.label + QStringLiteral(" identified"), false);
    drawn.identified = true;
    if (!isS || !hasElement(s.result->controller)) continue;
    std::vector<double> peakDb(id.peak.size());
    for (std::size_t i = 0; i < id.peak.size(); ++i) peakDb[i] = toDb(id.peak[i]);
    QCPGraph* peaks = addPoints(rect, id.hz, peakDb, s.color, QCPScatterStyle::ssTriangle,
                                s.label + QStringLiteral(" identified peak |y + n|/a"), false, 5.0);
    peaks->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangle, QPen(s.color, 1.0), QBrush(s.color), 5.0));
    drawn.peaks = true;
    if (drawUnreliableBands(rect, id, s, bandRow, data.compact)) {
      drawn.bands = true;
      ++bandRow;
    }
  }
  fitValueAxis(rect, 10.0, 30.0, -60.0);
  if (isS && drawn.identified && data.study) {
    // On a measured stage the sweep runs on the fitted model: said on the axis (the caption says which).
    if (!simulatedStageNote(*data.study).isEmpty())
      rect->axis(QCPAxis::atBottom)->setLabel(QStringLiteral("○ identified on the fitted model"));
  }
  if (drawn.bands) {  // room above the curves for the bands' labels, one line each
    QCPAxis* y = rect->axis(QCPAxis::atLeft);
    y->setRangeUpper(y->range().upper + 4.0 * bandRow + 4.0);
  }
  if (isS) addHorizontalLine(rect, 0.0, referenceLineColor());
  else addHorizontalLine(rect, -3.0, referenceLineColor(), Qt::DotLine);
  return drawn;
}

void addClosedLoopLegendKey(QCustomPlot& plot, const ClosedLoopDrawn& drawn, bool compact) {
  addLegendEntry(plot, curvePen(Qt::black), QCPScatterStyle(), QStringLiteral("lines: describing function"));
  if (drawn.harmonics)
    addLegendEntry(plot, curvePen(Qt::black, 1.2, Qt::DashLine), QCPScatterStyle(),
                   compact ? QStringLiteral("dashed: |S_∞|, harmonics") : QStringLiteral("dashed: pseudo-sensitivity |S_∞| (closed-loop harmonics)"));
  if (drawn.identified)
    addLegendEntry(plot, QPen(Qt::NoPen),
                   QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(Qt::black, 1.3), QBrush(Qt::white), 6),
                   compact ? QStringLiteral("circles: identified") : QStringLiteral("circles: identified (simulated sine sweep)"));
  if (drawn.peaks)
    addLegendEntry(plot, QPen(Qt::NoPen), QCPScatterStyle(QCPScatterStyle::ssTriangle, QPen(Qt::black), QBrush(Qt::black), 5),
                   compact ? QStringLiteral("triangles: identified peak") : QStringLiteral("triangles: identified peak |y + n|/a"));
  if (drawn.bands) {
    // A legend entry for the shading: a wide pale line.
    QPen band(QColor(0, 0, 0, 40), 7.0);
    addLegendEntry(plot, band, QCPScatterStyle(),
                   compact ? QStringLiteral("shaded: > 2 resets/period") : QStringLiteral("shaded: more than two resets per period"));
  }
}

QString closedLoopKeyText(const ClosedLoopDrawn& drawn) {
  QStringList lines{drawn.harmonics ? QStringLiteral("lines: DF;  dashed: |S_∞|") : QStringLiteral("lines: DF")};
  if (drawn.identified) lines << (drawn.peaks ? QStringLiteral("○ identified;  ▲ peak |y + n|/a") : QStringLiteral("○ identified"));
  if (drawn.bands) lines << QStringLiteral("shaded: > 2 resets per period");
  return lines.join(QLatin1Char('\n'));
}

QString harmonicsReadout(const ClosedLoopHarmonics& h, double hz) {
  if (h.omega.empty()) return {};
  const double w = hzToRadPerSec(hz);
  std::size_t best = 0;
  for (std::size_t i = 1; i < h.omega.size(); ++i)
    if (std::abs(std::log(h.omega[i] / w)) < std::abs(std::log(h.omega[best] / w))) best = i;
  static const char16_t* superscripts[] = {u"⁰", u"¹", u"²", u"³", u"⁴", u"⁵", u"⁶", u"⁷", u"⁸", u"⁹"};
  const auto order = [](int n) {
    QString s;
    for (QChar c : QString::number(n)) s += QString::fromUtf16(superscripts[c.digitValue()]);
    return s;
  };
  QStringList parts;
  for (int n = 1; n <= std::min(h.maxOrder, 9); n += 2)
    parts << QStringLiteral("|S%1| %2 dB").arg(order(n), displayFixed(toDb(std::abs(h.sensitivity(best, n))), 1));
  return QStringLiteral("at %1 Hz: %2; σ₂ %3; %4 resets per period predicted")
      .arg(displayScientific(radPerSecToHz(h.omega[best]), 3), parts.join(QStringLiteral(", ")),
           displayScientific(h.sigma2[best], 2), QString::number(h.predictedResetsPerPeriod[best]));
}

void buildSensitivity(QCustomPlot& plot, const FigureData& data) {
  if (!data.study) return buildFigure(FigureKind::Sensitivity, plot, data);
  const std::vector<QCPAxisRect*> rects = resetPlot(plot, 2);
  ClosedLoopDrawn drawn = drawClosedLoopPanel(rects[0], data, ClosedLoopPanel::Sensitivity, true, false);
  drawn.identified = drawClosedLoopPanel(rects[1], data, ClosedLoopPanel::Complementary, false, true).identified ||
                     drawn.identified;
  if (data.compact) {
    // Short of room: the controllers in the legend (bottom right of S), what the marks mean in a
    // note where T leaves the panel empty (bottom left), the bands' counts above the curves.
    addNote(rects[1], 0.01, 0.97, closedLoopKeyText(drawn) + QStringLiteral("\ndotted: −3 dB; dots: bandwidth"),
            Qt::AlignLeft | Qt::AlignBottom);
    rects[0]->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);
  } else {
    addClosedLoopLegendKey(plot, drawn);
    addNote(rects[1], 0.01, 0.97, QStringLiteral("dotted: −3 dB; dots: bandwidth"), Qt::AlignLeft | Qt::AlignBottom);
    placeLegendBelow(plot, 2, legendWidth(plot, data));
  }
  addNote(rects[0], 0.01, 0.97, QStringLiteral("dots: peak |S|"), Qt::AlignLeft | Qt::AlignBottom);
  if (drawn.controllers == 0) showPlotMessage(plot, QStringLiteral("No controller of the design could be computed"));
  noteFailures(rects[0], shownControllers(data), data.compact);
}

}  // namespace resetlab::ui
