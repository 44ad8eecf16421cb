// SPDX-License-Identifier: GPL-3.0-or-later
// The reset lead of each Reset PID, Σ_r·(1 + s/ω_d) with Σ_r = 1/(s/(αω_d) + 1) reset with γ (its
// DF and its third harmonic), against the same network without reset (γ = 1) and the PID's
// linear lead (s/ω_d + 1)/(s/ω_t + 1): the paper's Fig. 6.

#include "figures/display_format.hpp"
#include "figures/figure_curves.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/figures.hpp"
#include "figures/plot_annotations.hpp"
#include "figures/plot_axes.hpp"
#include "figures/plot_curves.hpp"
#include "figures/plot_layout.hpp"
#include "figures/plot_style.hpp"
#include "resetlab/study/controller_responses.hpp"

namespace resetlab::ui {

void buildResetElementDf(QCustomPlot& plot, const FigureData& data) {
  if (!data.study) return buildFigure(FigureKind::ResetElementDf, plot, data);
  const std::vector<QCPAxisRect*> rects = resetPlot(plot, 2);
  const std::vector<ShownController> shown = shownControllers(data);
  const double f0 = responseStartHz();
  const double f1 = responseStopHz(data.study->design);
  std::vector<BodePoints> curves;
  std::vector<CrossoverMark> crossovers;
  std::vector<std::pair<CurvePoints, QColor>> harmonics;
  bool anyReset = false;
  for (const ShownController& s : shown) {
    if (!s.result->ok()) continue;
    const std::shared_ptr<const ControllerCurves> points = curvesOf(data, *s.result);
    if (s.result->resetPid) {
      anyReset = true;
      const ResetPidParameters& p = *s.result->resetPid;
      BodePoints df;
      df.magnitude = points->leadDb;
      df.phase = points->leadDeg;
      df.pen = curvePen(s.color);
      df.name = data.compact ? QStringLiteral("%1: reset lead (DF)").arg(s.label)
                             : QStringLiteral("%1: reset lead, DF (γ = %2, α = %3)")
                                   .arg(s.label, displayFixed(p.gamma, 3), displayFixed(p.alpha, 2));
      curves.push_back(std::move(df));
      BodePoints linear;
      linear.magnitude = points->withoutResetDb;
      linear.phase = points->withoutResetDeg;
      linear.pen = curvePen(s.color, 1.3, Qt::DashLine);
      linear.name = (data.compact ? QStringLiteral("%1: without reset (γ = 1)")
                                  : QStringLiteral("%1: same network without reset (γ = 1)"))
                        .arg(s.label);
      curves.push_back(std::move(linear));
      harmonics.emplace_back(points->thirdHarmonicDb, s.color);
    } else if (s.result->pid) {
      const PidParameters& p = *s.result->pid;
      BodePoints c;
      c.magnitude = points->leadDb;
      c.phase = points->leadDeg;
      c.pen = curvePen(s.color);
      c.name = data.compact ? QStringLiteral("%1: linear lead").arg(s.label)
                            : QStringLiteral("%1: linear lead (s/ω_d + 1)/(s/ω_t + 1), ω_t/ω_d = %2")
                                  .arg(s.label, displayFixed(p.tamingCorner / p.derivativeCorner, 2));
      curves.push_back(std::move(c));
    }
    crossovers.push_back({radPerSecToHz(s.result->crossover), s.color});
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
    addCurve(rects[0], h3, pen, QString(), false);
  }
  addLegendEntry(plot, curvePen(Qt::black, 1.1, Qt::DotLine), QCPScatterStyle(),
                 data.compact ? QStringLiteral("dotted: third harmonic |H₃|")
                              : QStringLiteral("dotted: third harmonic |H₃| of the reset lead"));
  fitValueAxis(rects[0], 10.0, 30.0, -40.0);
  addCrossoverMarkers(rects, crossovers);
  addHorizontalLine(rects[1], 0.0, referenceLineColor());
  placeLegendBelow(plot, 2, legendWidth(plot, data));
  noteFailures(rects[0], shown, data.compact);
}

}  // namespace resetlab::ui
