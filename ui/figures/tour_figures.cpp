// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/tour_figures.hpp"

#include <algorithm>
#include <cmath>

#include "figures/figure_helpers.hpp"
#include "figures/figures.hpp"
#include "figures/paper_figures.hpp"
#include "figures/plot_annotations.hpp"
#include "figures/plot_axes.hpp"
#include "figures/plot_curves.hpp"
#include "figures/plot_style.hpp"
#include "resetlab/simulation/simulation.hpp"

namespace resetlab::ui {

namespace {

constexpr FigureKind kAllFigures[] = {FigureKind::OpenLoopBode, FigureKind::Sensitivity, FigureKind::Tracking,
                                      FigureKind::Noise, FigureKind::ResetElementDf, FigureKind::Stage};

std::optional<FigureKind> figureKindOf(const std::string& stem) {
  for (FigureKind k : kAllFigures)
    if (figureFileStem(k).toStdString() == stem) return k;
  return std::nullopt;
}

}  // namespace

bool isPlotGridFigure(const std::string& stem) {
  const std::optional<FigureKind> k = figureKindOf(stem);
  return k && std::find(std::begin(kPlotGridFigures), std::end(kPlotGridFigures), *k) != std::end(kPlotGridFigures);
}

QString tourFigureTitle(const std::string& stem, const FigureData& data) {
  if (const std::optional<FigureKind> k = figureKindOf(stem)) return figureTitle(*k);
  if (stem == "reset_signal") return QStringLiteral("A sine through the reset element and its linear twin");
  if (data.study)
    for (const PaperFigure& f : paperFigures(data))
      if (f.fileStem.toStdString() == stem) return QStringLiteral("The paper's %1: %2").arg(f.id, f.title);
  return QString::fromStdString(stem);
}

void buildResetSignal(QCustomPlot& plot, const FigureData& data) {
  const std::vector<QCPAxisRect*> rects = resetPlot(plot, 1);
  QCPAxisRect* rect = rects.front();
  const ShownController* shown = nullptr;
  const std::vector<ShownController> all = shownControllers(data);
  for (const ShownController& s : all)
    if (s.result->ok() && s.result->controller.resetElement) {
      shown = &s;
      break;
    }
  if (!shown) {
    showPlotMessage(plot, QStringLiteral("No shown controller has a reset element"));
    return;
  }
  const ControllerResult& c = *shown->result;
  const ResetElement& reset = *c.controller.resetElement;
  const double fs = data.study->design.samplingHz;
  const double hz = c.spec.crossoverHz;
  const auto n = static_cast<std::size_t>(std::lround(3.0 * fs / hz));  // three periods
  std::vector<double> t(n), e(n);
  for (std::size_t k = 0; k < n; ++k) {
    t[k] = static_cast<double>(k) / fs * 1e3;  // ms
    e[k] = std::sin(hzToRadPerSec(hz) * static_cast<double>(k) / fs);
  }
  ResetElement linear = reset;
  linear.aRho = Eigen::MatrixXd::Identity(reset.order(), reset.order());
  const ResetElementResponse withReset = simulateResetElement(reset, fs, e);
  const ResetElementResponse twin = simulateResetElement(linear, fs, e);
  setupLinearAxis(rect->axis(QCPAxis::atBottom), QStringLiteral("Time [ms]"));
  setupLinearAxis(rect->axis(QCPAxis::atLeft), QStringLiteral("Signal [−]"));
  addCurve(rect, t, e, curvePen(referenceLineColor(), 1.2, Qt::DashLine), QStringLiteral("input e: a sine at %1 Hz").arg(hz, 0, 'f', 0));
  addCurve(rect, t, twin.output, curvePen(QColor(120, 120, 120), 1.6), QStringLiteral("linear twin (γ = 1)"));
  const QString gamma = c.gamma ? QStringLiteral(" (γ = %1)").arg(*c.gamma, 0, 'f', 2) : QString();
  addCurve(rect, t, withReset.output, curvePen(shown->color, 1.8), QStringLiteral("reset element of %1%2").arg(shown->label, gamma));
  std::vector<double> resetT, resetY;
  for (std::size_t k = 0; k < n; ++k)
    if (withReset.reset[k]) {
      resetT.push_back(t[k]);
      resetY.push_back(withReset.output[k]);
    }
  addPoints(rect, resetT, resetY, shown->color, QCPScatterStyle::ssDisc, QStringLiteral("reset instants (e = 0)"), true, 7.0);
  rect->axis(QCPAxis::atBottom)->setRange(0.0, t.back());
  fitValueAxis(rect, 0.5, 1.0);
  addHorizontalLine(rect, 0.0, referenceLineColor());
  drawHighlights(plot, data.highlights, QStringLiteral("reset_signal"));
}

void buildTourFigure(const std::string& stem, QCustomPlot& plot, const FigureData& data) {
  if (!data.study) {
    resetPlot(plot, 1);
    showPlotMessage(plot, QStringLiteral("No design has been analysed yet"));
    return;
  }
  if (const std::optional<FigureKind> k = figureKindOf(stem)) {
    buildFigure(*k, plot, data);
    return;
  }
  if (stem == "reset_signal") {
    buildResetSignal(plot, data);
    return;
  }
  for (const PaperFigure& f : paperFigures(data)) {
    if (f.fileStem.toStdString() != stem) continue;
    f.build(plot);
    drawHighlights(plot, data.highlights, f.fileStem);
    return;
  }
  resetPlot(plot, 1);
  showPlotMessage(plot, QStringLiteral("No figure named %1").arg(QString::fromStdString(stem)));
}

}  // namespace resetlab::ui
