// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/figures.hpp"
#include "figures/candidate_overlay.hpp"
#include "figures/plot_annotations.hpp"
#include "figures/plot_layout.hpp"

#include <array>


namespace resetlab::ui {

QString figureTitle(FigureKind kind) {
  switch (kind) {
    case FigureKind::OpenLoopBode: return QStringLiteral("Open-loop describing function L(jω)");
    case FigureKind::Sensitivity: return QStringLiteral("Sensitivity S and complementary sensitivity T");
    case FigureKind::Tracking: return QStringLiteral("Tracking error on the triangular reference");
    case FigureKind::Noise: return QStringLiteral("Steady-state error under measurement noise");
    case FigureKind::ResetElementDf: return QStringLiteral("Reset lead versus linear lead");
    case FigureKind::Stage: return QStringLiteral("The stage P(jω)");
  }
  return {};
}

QString figureFileStem(FigureKind kind) {
  switch (kind) {
    case FigureKind::OpenLoopBode: return QStringLiteral("open_loop_bode");
    case FigureKind::Sensitivity: return QStringLiteral("sensitivity");
    case FigureKind::Tracking: return QStringLiteral("tracking");
    case FigureKind::Noise: return QStringLiteral("noise");
    case FigureKind::ResetElementDf: return QStringLiteral("reset_element_df");
    case FigureKind::Stage: return QStringLiteral("stage");
  }
  return {};
}

QColor controllerColor(const std::string& name, int index) {
  static const QColor pid(45, 45, 45);       // PID: dark grey
  static const QColor resetA(31, 95, 191);   // Reset PID A: blue
  static const QColor resetB(224, 82, 28);   // Reset PID B: red-orange
  if (name == "pid") return pid;
  if (name == "reset_a") return resetA;
  if (name == "reset_b") return resetB;
  // Any other controller takes a colour none of the paper's three has, so that a design that
  // mixes them with new structures never draws two controllers alike; the fourth controller of a
  // design is green.
  static const std::array<QColor, 4> palette = {QColor(46, 139, 60), QColor(142, 68, 173), QColor(140, 86, 75),
                                                QColor(23, 150, 170)};
  const int n = static_cast<int>(palette.size());
  return palette[static_cast<std::size_t>((((index - 3) % n) + n) % n)];
}

void buildFigure(FigureKind kind, QCustomPlot& plot, const FigureData& data) {
  if (!data.study) {
    resetPlot(plot, 1);
    showPlotMessage(plot, QStringLiteral("No design has been analysed yet"));
    return;
  }
  switch (kind) {
    case FigureKind::OpenLoopBode: buildOpenLoopBode(plot, data); break;
    case FigureKind::Sensitivity: buildSensitivity(plot, data); break;
    case FigureKind::Tracking: buildTracking(plot, data); break;
    case FigureKind::Noise: buildNoise(plot, data); break;
    case FigureKind::ResetElementDf: buildResetElementDf(plot, data); break;
    case FigureKind::Stage: buildStage(plot, data); break;
  }
  drawCandidateOverlay(kind, plot, data);
}

}  // namespace resetlab::ui
