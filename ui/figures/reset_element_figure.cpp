// SPDX-License-Identifier: GPL-3.0-or-later
// The lead of each controller, the block its structure names (ControllerResult::lead): a reset
// lead — the Reset PID's Σ_r·(1 + s/ω_d) with Σ_r = 1/(s/(αω_d) + 1) reset with γ, a CgLp — as its
// DF and its third harmonic against the same block without reset (A_ρ = I), or a linear lead
// such as the PID's (s/ω_d + 1)/(s/ω_t + 1): the paper's Fig. 6.

#include <QStringList>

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
    const ControllerResult& c = *s.result;
    if (c.lead.reset) {
      anyReset = true;
      QStringList values;
      if (c.gamma) values << QStringLiteral("γ = %1").arg(displayFixed(*c.gamma, 3));
      if (const std::optional<double> alpha = c.spec.parameters.number("alpha"))
        values << QStringLiteral("α = %1").arg(displayFixed(*alpha, 2));
      BodePoints df;
      df.magnitude = points->leadDb;
      df.phase = points->leadDeg;
      df.pen = curvePen(s.color);
      df.name = data.compact || values.isEmpty()
                    ? QStringLiteral("%1: reset lead (DF)").arg(s.label)
                    : QStringLiteral("%1: reset lead, DF (%2)").arg(s.label, values.join(QStringLiteral(", ")));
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
    } else if (c.lead.linear) {
      BodePoints lead;
      lead.magnitude = points->leadDb;
      lead.phase = points->leadDeg;
      lead.pen = curvePen(s.color);
      const TransferFunction& l = *c.lead.linear;
      // A lead (s/ω_d + 1)/(s/ω_t + 1): its ratio ω_t/ω_d is the ratio of its coefficients.
      const bool firstOrder = l.num.size() == 2 && l.den.size() == 2 && l.num[0] > 0.0 && l.den[0] > 0.0;
      lead.name = data.compact || !firstOrder
                      ? QStringLiteral("%1: linear lead").arg(s.label)
                      : QStringLiteral("%1: linear lead (s/ω_d + 1)/(s/ω_t + 1), ω_t/ω_d = %2")
                            .arg(s.label, displayFixed((l.num[0] / l.num[1]) / (l.den[0] / l.den[1]), 2));
      curves.push_back(std::move(lead));
    }
    crossovers.push_back({radPerSecToHz(s.result->crossover), s.color});
  }
  if (!anyReset) {
    drawBode(rects, curves, f0, f1);
    showPlotMessage(plot, QStringLiteral("No shown controller has a reset element"));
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
