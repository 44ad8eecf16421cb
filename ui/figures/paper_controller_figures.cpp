// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's Figs. 7a/b (Reset PID A and B against the PID, from the describing function) and
// Fig. 8b (the stage).
#include <cmath>
#include <filesystem>

#include "figures/display_format.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/figures.hpp"
#include "figures/paper_figures_internal.hpp"
#include "figures/plot_annotations.hpp"
#include "figures/plot_axes.hpp"
#include "figures/plot_layout.hpp"
#include "figures/plot_style.hpp"
#include "resetlab/study/paper_controllers.hpp"
#include "resetlab/study/controller_responses.hpp"
#include "resetlab/study/stage_description.hpp"

namespace resetlab::ui::paper {

namespace {

BodeCurve controllerCurve(const Controller& c, const std::vector<double>& hz, const QPen& pen, const QString& name) {
  return {bodeData([&](double w) { return controllerResponse(c, w); }, hz), pen, name, true};
}

double gainDb(const Controller& c, double omega) { return toDb(std::abs(controllerResponse(c, omega))); }

// Marks the probe gains of each controller on the magnitude panel.
void markProbes(QCPAxisRect* mag, const std::vector<std::pair<const Controller*, QColor>>& controllers, double lowHz,
                double highHz) {
  int i = 0;
  for (const auto& [c, color] : controllers) {
    const double lf = gainDb(*c, hzToRadPerSec(lowHz));
    const double hf = gainDb(*c, hzToRadPerSec(highHz));
    const Qt::Alignment side = i == 0 ? (Qt::AlignLeft | Qt::AlignTop) : (Qt::AlignLeft | Qt::AlignBottom);
    addPointMarker(mag, lowHz, lf, color, QStringLiteral("%1 dB").arg(displayFixed(lf, 1)), side);
    addPointMarker(mag, highHz, hf, color, QStringLiteral("%1 dB").arg(displayFixed(hf, 1)),
                   i == 0 ? (Qt::AlignRight | Qt::AlignBottom) : (Qt::AlignRight | Qt::AlignTop));
    ++i;
  }
  addVerticalMarker(mag, lowHz, referenceLineColor(), QStringLiteral("LF probe %1 Hz").arg(displayFixed(lowHz, 0)), Qt::DotLine, 0);
  addVerticalMarker(mag, highHz, referenceLineColor(), QStringLiteral("HF probe %1 Hz").arg(displayFixed(highHz, 0)), Qt::DotLine,
                    2);
}

// Figs. 7a/b: the Bode plot of two controllers, their gains marked at the two probes. Returns the
// magnitude and phase rects for the figure's own crossover markers.
std::vector<QCPAxisRect*> drawControllerComparison(QCustomPlot& plot, const std::vector<BodeCurve>& curves, double stopHz,
                                                   const std::vector<std::pair<const Controller*, QColor>>& probed,
                                                   double lowHz, double highHz) {
  const std::vector<QCPAxisRect*> rects = resetPlot(plot, 2);
  drawBode(rects, curves, responseStartHz(), stopHz);
  setupLinearAxis(rects[0]->axis(QCPAxis::atLeft), QStringLiteral("Controller gain [dB]"));
  markProbes(rects[0], probed, lowHz, highHz);
  return rects;
}

PaperFigure fig7a(const FigureData& data) {
  PaperFigure f;
  f.id = QStringLiteral("Fig. 7a");
  f.fileStem = QStringLiteral("paper_fig07a_reset_a_vs_pid");
  f.title = QStringLiteral("Reset PID A versus PID with the same bandwidth and phase margin (controller DF)");
  const ControllerResult* pid = computed(data, "pid");
  const ControllerResult* a = computed(data, "reset_a");
  if (!pid || !a) return notAvailable(f, QStringLiteral("the design needs computed controllers \"pid\" and \"reset_a\""));
  const Design& design = data.study->design;
  const double lowHz = design.probes.lowHz, highHz = design.probes.highHz;
  const double dLf = a->metrics.lowFrequencyGainDb - pid->metrics.lowFrequencyGainDb;
  const double dHf = a->metrics.highFrequencyGainDb - pid->metrics.highFrequencyGainDb;
  const double pmA = a->metrics.phaseMarginDeg.value_or(kNaN), pmP = pid->metrics.phaseMarginDeg.value_or(kNaN);
  const double fcA = radPerSecToHz(a->metrics.crossover.value_or(kNaN));
  const double fcP = radPerSecToHz(pid->metrics.crossover.value_or(kNaN));
  f.claims.push_back(claim(f.id, QStringLiteral("Reset PID A has a lower high-frequency gain than the PID (better precision)."),
                           QStringLiteral("at the %1 Hz probe A's gain is %2 dB, the PID's %3 dB (%4 dB).")
                               .arg(displayFixed(highHz, 0), displayFixed(a->metrics.highFrequencyGainDb, 2),
                                    displayFixed(pid->metrics.highFrequencyGainDb, 2), displayFixed(dHf, 2)),
                           dHf < 0.0 ? ClaimVerdict::Reproduced : ClaimVerdict::NotReproduced));
  f.claims.push_back(claim(f.id, QStringLiteral("Reset PID A has a higher low-frequency gain than the PID (better tracking)."),
                           QStringLiteral("at the %1 Hz probe A's gain is %2 dB, the PID's %3 dB (+%4 dB).")
                               .arg(displayFixed(lowHz, 0), displayFixed(a->metrics.lowFrequencyGainDb, 2),
                                    displayFixed(pid->metrics.lowFrequencyGainDb, 2), displayFixed(dLf, 2)),
                           dLf > 0.0 ? ClaimVerdict::Reproduced : ClaimVerdict::NotReproduced));
  f.claims.push_back(claim(f.id, QStringLiteral("…without affecting the phase margin (same bandwidth and phase margin)."),
                           QStringLiteral("crossover %1 Hz and PM %2° for A, %3 Hz and %4° for the PID (describing function).")
                               .arg(displayFixed(fcA, 1), displayFixed(pmA, 2), displayFixed(fcP, 1), displayFixed(pmP, 2)),
                           std::abs(pmA - pmP) < 0.5 && std::abs(fcA / fcP - 1.0) < 0.01 ? ClaimVerdict::Reproduced
                                                                                       : ClaimVerdict::NotReproduced));
  f.caption = caption(QStringLiteral("Reset PID A, tuned for the PID's bandwidth and phase margin, has more gain at low "
                                     "frequency and less at high frequency: better tracking and precision at the same robustness."),
                      QStringLiteral("both controllers cross over at %1 Hz with PM %2° (A) and %3° (PID); A's gain is %4 dB "
                                     "higher at %5 Hz and %6 dB lower at %7 Hz. Kp = %8 (A), %9 (PID).")
                          .arg(displayFixed(fcA, 1), displayFixed(pmA, 1), displayFixed(pmP, 1), displayFixed(dLf, 2),
                               displayFixed(lowHz, 0), displayFixed(-dHf, 2), displayFixed(highHz, 0), displayScientific(a->kp, 4),
                               displayScientific(pid->kp, 4)));
  const std::vector<double> hz = logspace(responseStartHz(), responseStopHz(design), 600);
  const QColor cp = controllerColor("pid", 0), ca = controllerColor("reset_a", 1);
  std::vector<BodeCurve> curves{controllerCurve(pid->controller, hz, curvePen(cp), controllerLabel(*pid)),
                                controllerCurve(a->controller, hz, curvePen(ca), controllerLabel(*a) + QStringLiteral(" (DF)"))};
  const Controller cPid = pid->controller, cA = a->controller;
  const double stop = responseStopHz(design);
  f.build = [=](QCustomPlot& plot) {
    const std::vector<QCPAxisRect*> rects = drawControllerComparison(plot, curves, stop, {{&cPid, cp}, {&cA, ca}}, lowHz, highHz);
    for (QCPAxisRect* r : rects) addVerticalMarker(r, fcA, ca, r == rects[1] ? QStringLiteral("f_c") : QString());
    placeLegendBelow(plot, 2);
  };
  return f;
}

PaperFigure fig7b(const FigureData& data, const PaperClaims& claims) {
  PaperFigure f;
  f.id = QStringLiteral("Fig. 7b");
  f.fileStem = QStringLiteral("paper_fig07b_reset_b_vs_pid");
  f.title = QStringLiteral("Reset PID B versus PID with the same precision: Kp raised until the high-frequency gains match");
  const ControllerResult* pid = computed(data, "pid");
  const ControllerResult* a = computed(data, "reset_a");
  if (!pid || !a || !resetPidParametersOf(*a))
    return notAvailable(f, QStringLiteral("the design needs computed controllers \"pid\" and \"reset_a\""));
  if (!claims.theoreticalB)
    return notAvailable(f, QStringLiteral("the theoretical rule cannot be applied to this design: %1")
                               .arg(QString::fromStdString(claims.theoreticalBError.value_or("no result"))));
  const Design& design = data.study->design;
  // The paper's theoretical rule: Reset PID A with Kp raised to the PID's gain at the HF probe.
  const ResetPidParameters& pTheory = claims.theoreticalB->parameters;
  const Controller theory = makeResetPid(pTheory);
  const LoopMetrics& mTheory = claims.theoreticalB->metrics;
  const ControllerResult* b = computed(data, "reset_b");
  const double fc = radPerSecToHz(a->crossover);
  const double fcr = radPerSecToHz(mTheory.crossover.value_or(kNaN));
  const double pmTheory = mTheory.phaseMarginDeg.value_or(kNaN);
  const double dLf = mTheory.lowFrequencyGainDb - a->metrics.lowFrequencyGainDb;
  f.claims.push_back(claim(f.id, QStringLiteral("Raising Kp until the high-frequency gain equals the PID's raises the bandwidth "
                                                "from ω_c to ω_cr."),
                           QStringLiteral("Kp × %1 (%2 → %3) moves the crossover from %4 Hz to %5 Hz (+%6 %).")
                               .arg(displayFixed(claims.theoreticalB->kpFactor, 3), displayScientific(a->kp, 3),
                                    displayScientific(pTheory.kp, 3), displayFixed(fc, 1), displayFixed(fcr, 1),
                                    displayFixed(100.0 * (fcr / fc - 1.0), 1)),
                           fcr > fc ? ClaimVerdict::Reproduced : ClaimVerdict::NotReproduced));
  f.claims.push_back(claim(f.id, QStringLiteral("…for the same phase margin."),
                           QStringLiteral("the phase margin at the new crossover is %1° (target %2°): raising Kp moves the crossover "
                                          "to where the loop has a different phase.")
                               .arg(displayFixed(pmTheory, 2), displayFixed(a->spec.phaseMarginDeg, 1)),
                           std::abs(pmTheory - a->spec.phaseMarginDeg) < 2.0
                               ? ClaimVerdict::Reproduced
                               : (std::abs(pmTheory - a->spec.phaseMarginDeg) < 10.0 ? ClaimVerdict::Partly
                                                                                    : ClaimVerdict::NotReproduced)));
  f.claims.push_back(claim(f.id, QStringLiteral("Controller B has a higher low-frequency gain than Controller A."),
                           QStringLiteral("+%1 dB at the %2 Hz probe.").arg(displayFixed(dLf, 2), displayFixed(design.probes.lowHz, 0)),
                           dLf > 0.0 ? ClaimVerdict::Reproduced : ClaimVerdict::NotReproduced));
  QString experiment;
  if (b) {
    const double dHfB = b->metrics.highFrequencyGainDb - pid->metrics.highFrequencyGainDb;
    experiment = QStringLiteral(" The paper's experimental B is instead tuned at f_c = %1 Hz with γ re-solved for 45° "
                                "(Kp = %2, dashed); its HF gain is %3 dB from the PID's.")
                     .arg(displayFixed(b->spec.crossoverHz, 0), displayScientific(b->kp, 3), displayFixed(dHfB, 2));
  }
  f.caption = caption(QStringLiteral("raising the gain of Reset PID A until its high-frequency gain equals the PID's increases "
                                     "the bandwidth from ω_c to ω_cr for the same phase margin and precision (Controller B)."),
                      QStringLiteral("the rule (resetlab::matchHighFrequencyGain at %1 Hz) gives Kp = %2 and moves the "
                                     "crossover from %3 Hz to %4 Hz, where the phase margin is %5°, not the %6° of A.%7")
                          .arg(displayFixed(design.probes.highHz, 0), displayScientific(pTheory.kp, 3), displayFixed(fc, 1),
                               displayFixed(fcr, 1), displayFixed(pmTheory, 1), displayFixed(a->spec.phaseMarginDeg, 0),
                               experiment));
  const std::vector<double> hz = logspace(responseStartHz(), responseStopHz(design), 600);
  const QColor cp = controllerColor("pid", 0), cb = controllerColor("reset_b", 2);
  std::vector<BodeCurve> curves{controllerCurve(pid->controller, hz, curvePen(cp), controllerLabel(*pid)),
                                controllerCurve(theory, hz, curvePen(cb),
                                                QStringLiteral("B by the theoretical rule (DF), Kp = %1").arg(displayScientific(pTheory.kp, 3)))};
  if (b)
    curves.push_back(controllerCurve(b->controller, hz, curvePen(cb, 1.2, Qt::DashLine),
                                     QStringLiteral("%1 as tuned for the experiment (DF), f_c = %2 Hz")
                                         .arg(controllerLabel(*b), displayFixed(b->spec.crossoverHz, 0))));
  const Controller cPid = pid->controller;
  const double lowHz = design.probes.lowHz, highHz = design.probes.highHz;
  const double stop = responseStopHz(design);
  f.build = [=](QCustomPlot& plot) {
    const std::vector<QCPAxisRect*> rects =
        drawControllerComparison(plot, curves, stop, {{&cPid, cp}, {&theory, cb}}, lowHz, highHz);
    for (QCPAxisRect* r : rects) {
      addVerticalMarker(r, fc, cp, r == rects[1] ? QStringLiteral("ω_c: %1 Hz").arg(displayFixed(fc, 0)) : QString(), Qt::DashLine, 0);
      addVerticalMarker(r, fcr, cb, r == rects[1] ? QStringLiteral("ω_cr: %1 Hz").arg(displayFixed(fcr, 0)) : QString(),
                        Qt::DashLine, 1);
    }
    placeLegendBelow(plot, 2);
  };
  return f;
}

PaperFigure fig8b(const FigureData& data) {
  PaperFigure f;
  f.id = QStringLiteral("Fig. 8b");
  f.fileStem = QStringLiteral("paper_fig08b_stage");
  const StudyResult& study = *data.study;
  const PlantSpec& spec = study.design.plant;
  const QString paperClaim = QStringLiteral("The measured FRF of the Lorentz stage behaves as a second-order mass-spring-damper.");
  if (spec.kind == PlantKind::MeasuredFrf) {
    // The design's own measurement in place of the paper's: its points and the model fitted to them.
    f.title = QStringLiteral("Frequency response of the stage: the design's measured FRF and the fitted model");
    const QString file = QString::fromStdString(std::filesystem::path(spec.frfFile).filename().string());
    QString computedText;
    if (study.fit) {
      const MassSpringDamperFit& fit = *study.fit;
      computedText = QStringLiteral("the paper's FRF is not available; on this design's measured FRF (%1) a mass-spring-damper "
                                    "(%2, delay %3 ms) fits within %4 dB and %5° over %6–%7 Hz.")
                         .arg(file, stageModelLabel(fit.model), displayFixed(fit.delay * 1e3, 3),
                              displayFixed(fit.worstMagnitudeErrorDb, 2), displayFixed(fit.worstPhaseErrorDeg, 2),
                              displayFixed(fit.fitBandLowHz, 0), displayFixed(fit.fitBandHighHz, 0));
    } else {
      computedText = QStringLiteral("the paper's FRF is not available; this design's measured FRF (%1) could not be fitted: %2")
                         .arg(file, QString::fromStdString(study.stageError.value_or("")));
    }
    f.claims.push_back(claim(f.id, paperClaim, computedText, ClaimVerdict::NotAvailable));
    f.caption = caption(QStringLiteral("the measured frequency response of the stage and the identified second-order "
                                       "mass-spring-damper model."),
                        QStringLiteral("drawn from this design's measured FRF, not the paper's: ") + computedText +
                            QStringLiteral(" The frequency analysis uses the points; the time domain the fitted model."));
    const FigureData shown = data;
    f.build = [shown](QCustomPlot& plot) { buildStage(plot, shown); };
    return f;
  }
  f.title = QStringLiteral("Frequency response of the stage model (fitted stand-in)");
  const MassSpringDamper& m = spec.model;
  const double fn = radPerSecToHz(m.naturalFrequency());
  const double zeta = m.dampingRatio();
  const PlantResponse p = study.plant;
  const double stop = responseStopHz(study.design);
  const std::vector<double> hz = logspace(responseStartHz(), stop, 800);
  std::vector<BodeCurve> curves{{bodeData([&](double w) { return p.at(w); }, hz), curvePen(QColor(45, 45, 45)),
                                 spec.delay > 0.0 ? QStringLiteral("model e^(−sτ)/(m s² + c s + k)")
                                                  : QStringLiteral("model 1/(m s² + c s + k)"),
                                 true}};
  const double peakDb = toDb(std::abs(p.at(m.naturalFrequency())));
  const bool standIn = isDefaultStage(spec);
  f.claims.push_back(claim(f.id, paperClaim,
                           QStringLiteral("the measured FRF is not available; ResetLab uses %1 (m = %2 kg, c = %3 N·s/m, "
                                          "k = %4 N/m: resonance %5 Hz, ζ = %6)%7.")
                               .arg(standIn ? QStringLiteral("a fitted stand-in") : QStringLiteral("the design's model"),
                                    displayFixed(m.mass, 3), displayFixed(m.damping, 2), displayScientific(m.stiffness, 4),
                                    displayFixed(fn, 1), displayFixed(zeta, 3),
                                    standIn ? QStringLiteral(" chosen so that the paper's tuning rules return its gains")
                                            : QString()),
                           ClaimVerdict::NotAvailable));
  f.caption = caption(QStringLiteral("the measured frequency response of the stage and the identified second-order "
                                     "mass-spring-damper model."),
                      QStringLiteral("the paper's measured FRF and model parameters are not available, so only the model is "
                                     "shown: %7 with m = %1 kg, c = %2 N·s/m, k = %3 N/m (resonance %4 Hz, "
                                     "ζ = %5, peak %6 dB)%8.")
                          .arg(displayFixed(m.mass, 3), displayFixed(m.damping, 2), displayScientific(m.stiffness, 4),
                               displayFixed(fn, 1), displayFixed(zeta, 3), displayFixed(peakDb, 1),
                               standIn ? QStringLiteral("a fitted stand-in") : QStringLiteral("the design's model"),
                               standIn ? QStringLiteral(", chosen so that the paper's tuning rules return its Kp values")
                                       : QString()));
  f.build = [=](QCustomPlot& plot) {
    const std::vector<QCPAxisRect*> rects = resetPlot(plot, 2);
    drawBode(rects, curves, responseStartHz(), stop);
    setupLinearAxis(rects[0]->axis(QCPAxis::atLeft), QStringLiteral("|P| [dB re 1 m/N]"));
    for (QCPAxisRect* r : rects) addVerticalMarker(r, fn, QColor(224, 82, 28));
    addPointMarker(rects[0], fn, peakDb, QColor(224, 82, 28),
                   QStringLiteral("resonance %1 Hz, ζ = %2").arg(displayFixed(fn, 1), displayFixed(zeta, 3)),
                   Qt::AlignLeft | Qt::AlignVCenter);
    addNote(rects[0], 0.01, 0.97,
            standIn ? QStringLiteral("fitted stand-in: the paper's measured FRF is not available")
                    : QStringLiteral("the design's model: the paper's measured FRF is not available"),
            Qt::AlignLeft | Qt::AlignBottom, QColor(150, 30, 30));
    placeLegendBelow(plot, 1);
  };
  return f;
}

}  // namespace

std::vector<PaperFigure> controllerFigures(const FigureData& data, const PaperClaims& claims) {
  return {fig7a(data), fig7b(data, claims), fig8b(data)};
}

}  // namespace resetlab::ui::paper
