// SPDX-License-Identifier: GPL-3.0-or-later
// The reset lead of each Reset PID, Σ_r·(1 + s/ω_d) with Σ_r = 1/(s/(αω_d) + 1) reset with γ (its
// DF and its third harmonic), against the same network without reset (γ = 1) and the PID's
// linear lead (s/ω_d + 1)/(s/ω_t + 1): the paper's Fig. 6.
#include <algorithm>
#include <cmath>

#include "figures/figure_helpers.hpp"
#include "figures/figures.hpp"

namespace resetlab::ui {

void buildResetElementDf(QCustomPlot& plot, const FigureData& data) {
  if (!data.study) return buildFigure(FigureKind::ResetElementDf, plot, data);
  const std::vector<QCPAxisRect*> rects = resetPlot(plot, 2);
  const std::vector<ShownController> shown = shownControllers(data);
  const double f0 = figureStartHz();
  const double f1 = figureStopHz(data.study->design);
  const std::vector<double> hz = hzGrid(f0, f1, 600);
  std::vector<BodeCurve> curves;
  std::vector<std::pair<double, QColor>> crossovers;
  std::vector<std::pair<std::vector<double>, QColor>> harmonics;
  bool anyReset = false;
  for (const ShownController& s : shown) {
    if (!s.result->ok()) continue;
    if (s.result->resetPid) {
      anyReset = true;
      const ResetPidParameters& p = *s.result->resetPid;
      const ResetElement sigmaR = gfore(p.alpha * p.derivativeCorner, p.gamma);
      const TransferFunction zeroPart = zero(p.derivativeCorner);
      BodeCurve df;
      df.data = bodeData([&](double w) { return describingFunction(sigmaR, w) * zeroPart.at(w); }, hz);
      df.pen = curvePen(s.color);
      df.name = data.compact ? QStringLiteral("%1: reset lead (DF)").arg(s.label)
                             : QStringLiteral("%1: reset lead, DF (γ = %2, α = %3)")
                                   .arg(s.label, formatNumber(p.gamma, 3), formatNumber(p.alpha, 2));
      curves.push_back(std::move(df));
      BodeCurve linear;
      const TransferFunction base = lowPass(p.alpha * p.derivativeCorner) * zeroPart;
      linear.data = bodeData([&](double w) { return base.at(w); }, hz);
      linear.pen = curvePen(s.color, 1.3, Qt::DashLine);
      linear.name = (data.compact ? QStringLiteral("%1: without reset (γ = 1)")
                                  : QStringLiteral("%1: same network without reset (γ = 1)"))
                        .arg(s.label);
      curves.push_back(std::move(linear));
      std::vector<double> h3(hz.size());
      for (std::size_t i = 0; i < hz.size(); ++i) {
        const double w = hzToRadPerSec(hz[i]);
        h3[i] = toDb(std::abs(sidf(sigmaR, w, 3) * zeroPart.at(3.0 * w)));
      }
      harmonics.emplace_back(std::move(h3), s.color);
    } else if (s.result->pid) {
      const PidParameters& p = *s.result->pid;
      const TransferFunction l = lead(p.derivativeCorner, p.tamingCorner);
      BodeCurve c;
      c.data = bodeData([&](double w) { return l.at(w); }, hz);
      c.pen = curvePen(s.color);
      c.name = data.compact ? QStringLiteral("%1: linear lead").arg(s.label)
                            : QStringLiteral("%1: linear lead (s/ω_d + 1)/(s/ω_t + 1), ω_t/ω_d = %2")
                                  .arg(s.label, formatNumber(p.tamingCorner / p.derivativeCorner, 2));
      curves.push_back(std::move(c));
    }
    crossovers.emplace_back(radPerSecToHz(s.result->crossover), s.color);
  }
  if (!anyReset) {
    drawBode(rects, curves, f0, f1);
    showPlotMessage(plot, QStringLiteral("The design has no Reset PID to show"));
    noteFailures(rects[0], shown, data.compact);
    return;
  }
  drawBode(rects, curves, f0, f1, 30.0);
  for (const auto& [h3, color] : harmonics) {
    QPen pen = curvePen(color, 1.1, Qt::DotLine);
    addCurve(rects[0], hz, h3, pen, QString(), false);
  }
  addLegendEntry(plot, curvePen(Qt::black, 1.1, Qt::DotLine), QCPScatterStyle(),
                 data.compact ? QStringLiteral("dotted: third harmonic |H₃|")
                              : QStringLiteral("dotted: third harmonic |H₃| of the reset lead"));
  fitValueAxis(rects[0], 10.0, 30.0, -40.0);
  int row = 0;
  std::vector<double> labelled;
  for (const auto& [fc, color] : crossovers) {
    const bool seen = std::any_of(labelled.begin(), labelled.end(), [f = fc](double x) { return std::abs(x / f - 1.0) < 1e-9; });
    addVerticalMarker(rects[0], fc, color, seen ? QString() : QStringLiteral("f_c %1 Hz").arg(formatNumber(fc, 0)), Qt::DashLine,
                      seen ? 0 : -1 - row++);
    addVerticalMarker(rects[1], fc, color);
    labelled.push_back(fc);
  }
  addHorizontalLine(rects[1], 0.0, referenceLineColor());
  placeLegendBelow(plot, 2, legendWidth(plot, data));
  noteFailures(rects[0], shown, data.compact);
}

}  // namespace resetlab::ui
