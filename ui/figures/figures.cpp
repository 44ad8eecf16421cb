// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/figures.hpp"
#include "figures/candidate_overlay.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/plot_annotations.hpp"
#include "figures/plot_layout.hpp"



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

QString figureHelp(FigureKind kind) {
  switch (kind) {
    case FigureKind::OpenLoopBode:
      return QStringLiteral("<b>Open-loop describing function</b><br>L_DF(jω) = C_DF(jω)·P(jω): the controller with its "
                            "reset element replaced by the first harmonic H₁, times the stage. Crossover ω_c where |L_DF| = 1; "
                            "phase margin PM = 180° + ∠L_DF(jω_c).<br><i>Paper: Figs. 7a, 7b (loop shaping at 150 and 200 Hz).</i>");
    case FigureKind::Sensitivity:
      return QStringLiteral("<b>Sensitivity and complementary sensitivity</b><br>S = 1/(1 + L_DF): from disturbance and "
                            "noise to error; T = L_DF/(1 + L_DF): from reference to output. Circles: identified on the sampled "
                            "loop; dashed: |S_∞| of the closed-loop harmonics; shaded: more than two resets per period, where "
                            "the DF does not hold.<br><i>Paper: Figs. 12 and 13; DESIGN §3.11.</i>");
    case FigureKind::Tracking:
      return QStringLiteral("<b>Tracking error</b><br>e = r − y of the sampled loop on the triangular reference, with "
                            "feedforward; e_RMS = √(mean e²) from the end of the first move to the end of the last.<br>"
                            "<i>Paper: Fig. 9 and Table 1.</i>");
    case FigureKind::Noise:
      return QStringLiteral("<b>Error under measurement noise</b><br>e = r − y with r = 0 and white sensor noise; max and RMS "
                            "over the last window: the precision the controller's high-frequency gain allows.<br>"
                            "<i>Paper: Fig. 10 and Table 1.</i>");
    case FigureKind::ResetElementDf:
      return QStringLiteral("<b>Reset lead versus linear lead</b><br>The describing function of the Reset PID's reset "
                            "lead (H₁ of the GFORE with the lead filter) against the linear lead it replaces: the same phase "
                            "at the crossover without the gain rising above it.<br><i>Paper: Fig. 6b; the GFORE's DF, "
                            "DESIGN §3.4.</i>");
    case FigureKind::Stage:
      return QStringLiteral("<b>The stage</b><br>P(jω) = e^{−jωτ}/(ms² + cs + k): the model, or a measured FRF with the "
                            "mass-spring-damper fitted to it for the time domain.<br><i>Paper: Fig. 8b; DESIGN §3.12.</i>");
  }
  return {};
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
  drawHighlights(plot, data.highlights, figureFileStem(kind));
}

}  // namespace resetlab::ui
