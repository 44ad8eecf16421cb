// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's Figs. 2–6: the GFORE against the lag filter, its cutoff shift, the tamed
// differentiator of the PID and the reset lead that replaces it. Every number in a caption is
// computed here from the core's describing functions.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include "figures/display_format.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/figures.hpp"
#include "figures/paper_figures_internal.hpp"
#include "figures/plot_annotations.hpp"
#include "figures/plot_axes.hpp"
#include "figures/plot_curves.hpp"
#include "figures/plot_layout.hpp"
#include "figures/plot_style.hpp"
#include "resetlab/study/paper_controllers.hpp"
#include "resetlab/lti/loop_metrics.hpp"
#include "resetlab/reset/reset_element.hpp"
#include "resetlab/study/paper_claims.hpp"

namespace resetlab::ui::paper {

namespace {

constexpr double kTheoryStartHz = 1.0;
constexpr double kTheoryStopHz = 1.0e5;

// GFORE high-frequency phase from the DF, evaluated far above the corner (ω = 10⁶ ω_r), degrees.
double gforeHighFrequencyPhaseDeg(double gamma) {
  return radToDeg(std::arg(describingFunction(gfore(1.0, gamma), 1.0e6)));
}

// The closed form −90° + atan(4(1 − γ)/(π(1 + γ))) of DESIGN §3.4.
double gforeHighFrequencyPhaseClosedFormDeg(double gamma) {
  return -90.0 + radToDeg(std::atan(4.0 * (1.0 - gamma) / (std::numbers::pi * (1.0 + gamma))));
}

double phaseDeg(Complex z) { return radToDeg(std::arg(z)); }
double db(Complex z) { return toDb(std::abs(z)); }

void styleGammaAxis(QCPAxisRect* rect, const QString& valueTitle) {
  setupLinearAxis(rect->axis(QCPAxis::atBottom), QStringLiteral("Reset factor γ [–]"));
  setupLinearAxis(rect->axis(QCPAxis::atLeft), valueTitle);
  auto ticker = QSharedPointer<QCPAxisTickerFixed>::create();
  ticker->setTickStep(0.25);
  rect->axis(QCPAxis::atBottom)->setTicker(ticker);
  rect->axis(QCPAxis::atBottom)->setRange(-1.0, 1.0);
}

PaperFigure fig2() {
  std::vector<double> gLine, cfLine, gDf, df;
  for (int i = -98; i <= 98; ++i) {
    gLine.push_back(i / 100.0);
    cfLine.push_back(gforeHighFrequencyPhaseClosedFormDeg(i / 100.0));
  }
  double maxDev = 0.0;
  bool monotonic = true;
  for (int i = -9; i <= 9; ++i) {
    const double g = i / 10.0;
    gDf.push_back(g);
    df.push_back(gforeHighFrequencyPhaseDeg(g));
    maxDev = std::max(maxDev, std::abs(df.back() - gforeHighFrequencyPhaseClosedFormDeg(g)));
    if (df.size() > 1 && !(df.back() < df[df.size() - 2])) monotonic = false;
  }
  const double marked[] = {-0.5, 0.0, 0.5, 0.8};
  QStringList markedText;
  for (double g : marked)
    markedText << QStringLiteral("%1° at γ = %2").arg(displayFixed(gforeHighFrequencyPhaseDeg(g), 2), displayFixed(g, 1));
  const Complex clegg = describingFunction(cleggIntegrator(0.0), 1.0);
  const double cleggPhase = phaseDeg(clegg);

  PaperFigure f;
  f.id = QStringLiteral("Fig. 2");
  f.fileStem = QStringLiteral("paper_fig02_gfore_phase");
  f.title = QStringLiteral("High-frequency phase of the GFORE versus γ");
  f.aspect = 0.55;
  f.claims.push_back(claim(f.id, QStringLiteral("The more nonlinear the element (γ further from 1), the larger the phase benefit."),
                           QStringLiteral("the GFORE's high-frequency DF phase rises %1 from %2° at γ = 0.9 to %3° at γ = −0.9 "
                                          "(%4); it matches −90° + atan(4(1−γ)/(π(1+γ))) within %5°.")
                               .arg(monotonic ? QStringLiteral("monotonically") : QStringLiteral("(not monotonically)"),
                                    displayFixed(df.back(), 2), displayFixed(df.front(), 2), markedText.join(QStringLiteral(", ")),
                                    displayScientific(maxDev, 2)),
                           monotonic ? ClaimVerdict::Reproduced : ClaimVerdict::NotReproduced));
  f.claims.push_back(claim(f.id, QStringLiteral("The Clegg integrator has a phase lag of about −38°, 52° more than a linear integrator."),
                           QStringLiteral("the Clegg integrator's DF phase is %1°, i.e. %2° above the linear integrator's −90°; "
                                          "|H₁|·ω = %3.")
                               .arg(displayFixed(cleggPhase, 2), displayFixed(cleggPhase + 90.0, 2),
                                    displayFixed(std::abs(clegg), 5)),
                           std::abs(cleggPhase + 38.0) < 0.5 ? ClaimVerdict::Reproduced : ClaimVerdict::NotReproduced));
  f.caption = caption(QStringLiteral("the phase lag of a GFORE shrinks as γ moves away from 1 (more reset, more phase)."),
                      QStringLiteral("the DF phase at ω = 10⁶ ω_r (markers) against the closed form (line), largest "
                                     "difference %1°. %2; the Clegg integrator (γ = 0) has %3°.")
                          .arg(displayScientific(maxDev, 2), markedText.join(QStringLiteral(", ")), displayFixed(cleggPhase, 2)));
  f.build = [=](QCustomPlot& plot) {
    QCPAxisRect* rect = resetPlot(plot, 1).front();
    styleGammaAxis(rect, QStringLiteral("Phase at high frequency [°]"));
    setupPhaseAxis(rect->axis(QCPAxis::atLeft), QStringLiteral("Phase at high frequency [°]"), 15.0);
    rect->axis(QCPAxis::atLeft)->setRange(-95.0, 0.0);
    addCurve(rect, gLine, cfLine, curvePen(QColor(45, 45, 45), 1.4),
             QStringLiteral("closed form −90° + atan(4(1−γ)/(π(1+γ)))"));
    addPoints(rect, gDf, df, QColor(31, 95, 191), QCPScatterStyle::ssCircle, QStringLiteral("DF of the GFORE at ω = 10⁶ ω_r"));
    addHorizontalLine(rect, -90.0, referenceLineColor(), Qt::DashLine);
    addNote(rect, 0.99, 0.97, QStringLiteral("−90°: linear first-order lag (γ = 1)"), Qt::AlignRight | Qt::AlignBottom,
            QColor(90, 90, 90));
    for (double g : marked)
      addPointMarker(rect, g, gforeHighFrequencyPhaseDeg(g), QColor(224, 82, 28),
                     QStringLiteral("%1°").arg(displayFixed(gforeHighFrequencyPhaseDeg(g), 2)), Qt::AlignLeft | Qt::AlignBottom);
    rect->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
  };
  return f;
}

PaperFigure fig3() {
  const double cornerHz = 100.0;
  const double wr = hzToRadPerSec(cornerHz);
  const double gammas[] = {-0.5, 0.0, 0.5};
  const std::vector<double> hz = logspace(kTheoryStartHz, kTheoryStopHz, 600);
  std::vector<BodeCurve> curves;
  for (int i = 0; i < 3; ++i) {
    const ResetElement e = gfore(wr, gammas[i]);
    BodeCurve c;
    c.data = bodeData([&](double w) { return describingFunction(e, w); }, hz);
    c.pen = curvePen(familyColor(i, 3));
    c.name = QStringLiteral("GFORE DF, γ = %1").arg(displayFixed(gammas[i], 1));
    curves.push_back(std::move(c));
  }
  const TransferFunction lag = lowPass(wr);
  BodeCurve linear;
  linear.data = bodeData([&](double w) { return lag.at(w); }, hz);
  linear.pen = curvePen(QColor(20, 20, 20), 1.4, Qt::DashLine);
  linear.name = QStringLiteral("linear lag filter 1/(s/ω_r + 1)");
  curves.push_back(linear);
  const ResetElement g0 = gfore(wr, 0.0);
  auto dMag = [&](double f) { return db(describingFunction(g0, hzToRadPerSec(f))) - db(lag.at(hzToRadPerSec(f))); };
  auto dPhase = [&](double f) {
    return phaseDeg(describingFunction(g0, hzToRadPerSec(f))) - phaseDeg(lag.at(hzToRadPerSec(f)));
  };
  const double hfPhase = phaseDeg(describingFunction(g0, hzToRadPerSec(kTheoryStopHz)));
  const double hfLinPhase = phaseDeg(lag.at(hzToRadPerSec(kTheoryStopHz)));
  const double hfGain = dMag(kTheoryStopHz);

  PaperFigure f;
  f.id = QStringLiteral("Fig. 3");
  f.fileStem = QStringLiteral("paper_fig03_gfore_vs_lag");
  f.title = QStringLiteral("GFORE describing function versus the linear lag filter (100 Hz corner)");
  f.claims.push_back(claim(f.id, QStringLiteral("For γ = 0 the GFORE behaves like the lag filter up to the 100 Hz corner."),
                           QStringLiteral("for γ = 0 the DF differs from the lag filter by %1 dB and %2° at 10 Hz, and by %3 dB and "
                                          "%4° at the 100 Hz corner: the gain is close, the phase already differs at the corner.")
                               .arg(displayFixed(dMag(10.0), 2), displayFixed(dPhase(10.0), 2), displayFixed(dMag(cornerHz), 2),
                                    displayFixed(dPhase(cornerHz), 1)),
                           ClaimVerdict::Partly));
  f.claims.push_back(claim(f.id, QStringLiteral("At high frequency the GFORE (γ = 0) lags only 38°, against 90° for the lag filter."),
                           QStringLiteral("at %1 kHz the γ = 0 DF phase is %2°, the lag filter's %3°.")
                               .arg(displayFixed(kTheoryStopHz / 1e3, 0), displayFixed(hfPhase, 2), displayFixed(hfLinPhase, 2)),
                           std::abs(hfPhase + 38.0) < 1.0 ? ClaimVerdict::Reproduced : ClaimVerdict::NotReproduced));
  f.claims.push_back(claim(f.id, QStringLiteral("The gains of GFORE and lag filter are almost similar."),
                           QStringLiteral("above the corner the γ = 0 DF gain is %1 dB higher than the lag filter's "
                                          "(20·log₁₀√(1 + 16/π²)); the slopes are the same (−20 dB/decade).")
                               .arg(displayFixed(hfGain, 2)),
                           ClaimVerdict::Partly));
  f.caption = caption(QStringLiteral("up to the 100 Hz corner the GFORE with γ = 0 behaves like the lag filter; above it, it lags "
                                     "only 38° instead of 90° with almost the same gain; γ = ±0.5 shown for comparison."),
                      QStringLiteral("at 10 Hz the γ = 0 DF is within %1 dB and %2° of the lag filter, at the corner within %3 dB "
                                     "but %4° apart; at %5 kHz it lags %6° and its gain is %7 dB above the lag filter's.")
                          .arg(displayFixed(std::abs(dMag(10.0)), 2), displayFixed(std::abs(dPhase(10.0)), 2),
                               displayFixed(std::abs(dMag(cornerHz)), 2), displayFixed(std::abs(dPhase(cornerHz)), 1),
                               displayFixed(kTheoryStopHz / 1e3, 0), displayFixed(-hfPhase, 2), displayFixed(hfGain, 2)));
  f.build = [=](QCustomPlot& plot) {
    const std::vector<QCPAxisRect*> rects = resetPlot(plot, 2);
    drawBode(rects, curves, kTheoryStartHz, kTheoryStopHz, 15.0);
    rects[1]->axis(QCPAxis::atLeft)->setRange(-95.0, 5.0);
    addVerticalMarker(rects[0], cornerHz, referenceLineColor(), QStringLiteral("corner %1 Hz").arg(displayFixed(cornerHz, 0)),
                      Qt::DashLine, -1);
    addVerticalMarker(rects[1], cornerHz, referenceLineColor());
    addHorizontalLine(rects[1], -90.0, referenceLineColor(), Qt::DotLine);
    placeLegendBelow(plot, 2);
  };
  return f;
}

PaperFigure fig4(const FigureData& data, const PaperClaims& claims) {
  std::vector<double> g, ratio;
  for (int i = -90; i <= 100; i += 2) {
    g.push_back(i / 100.0);
    ratio.push_back(gforeCutoffRatio(i / 100.0));
  }
  struct Marked {
    QString label;
    ResetPidCutoff cutoff;
    QColor color;
  };
  std::vector<Marked> marks;
  for (const ResetPidCutoff& c : claims.cutoffs)
    marks.push_back({controllerLabel(*computed(data, c.controller.c_str())), c, controllerColor(c.controller, 0)});
  QStringList markText;
  for (const Marked& m : marks) {
    const double r = m.cutoff.cutoffRatio;
    markText << QStringLiteral("%1 (γ = %2): %3, so α = 1/%3 = %4 would put the DF's −3 dB point at ω_d; the design uses α = %5")
                    .arg(m.label, displayFixed(m.cutoff.gamma, 3), displayFixed(r, 3), displayFixed(1.0 / r, 3),
                         displayFixed(m.cutoff.alpha, 2));
  }
  PaperFigure f;
  f.id = QStringLiteral("Fig. 4");
  f.fileStem = QStringLiteral("paper_fig04_cutoff_ratio");
  f.title = QStringLiteral("Cutoff ratio of the GFORE versus γ");
  f.aspect = 0.55;
  const QString values = QStringLiteral("cutoff ratio %1 at γ = −0.5, %2 at γ = 0, %3 at γ = 0.5, %4 at γ = 1")
                             .arg(displayFixed(gforeCutoffRatio(-0.5), 3), displayFixed(gforeCutoffRatio(0.0), 3),
                                  displayFixed(gforeCutoffRatio(0.5), 3), displayFixed(gforeCutoffRatio(1.0), 3));
  f.claims.push_back(claim(f.id, QStringLiteral("The cutoff frequency of the GFORE varies with γ (the paper calls the ratio β)."),
                           values + QStringLiteral("."), ClaimVerdict::Reproduced));
  f.caption = caption(QStringLiteral("the ratio of the GFORE's cutoff frequency to the lag filter's (named β in the paper; "
                                     "called cutoff ratio here, β is the H_β multiplier) varies with γ, which α compensates."),
                      QStringLiteral("the −3 dB frequency of the DF magnitude divided by ω_r: %1. %2.")
                          .arg(values, markText.isEmpty() ? QStringLiteral("No Reset PID in the design to mark")
                                                          : markText.join(QStringLiteral("; "))));
  f.build = [=](QCustomPlot& plot) {
    QCPAxisRect* rect = resetPlot(plot, 1).front();
    styleGammaAxis(rect, QStringLiteral("Cutoff ratio ω(−3 dB) / ω_r [–]"));
    addCurve(rect, g, ratio, curvePen(QColor(45, 45, 45), 1.6), QStringLiteral("−3 dB frequency of the GFORE DF / ω_r"));
    fitValueAxis(rect, 0.5, 1.0, 0.0);
    rect->axis(QCPAxis::atLeft)->setRangeLower(0.0);
    addHorizontalLine(rect, 1.0, referenceLineColor(), Qt::DashLine);
    bool first = true;
    for (const Marked& m : marks) {
      addPointMarker(rect, m.cutoff.gamma, m.cutoff.cutoffRatio, m.color,
                     QStringLiteral("%1: %2").arg(m.label, displayFixed(m.cutoff.cutoffRatio, 3)),
                     first ? (Qt::AlignRight | Qt::AlignTop) : (Qt::AlignLeft | Qt::AlignBottom));
      first = false;
    }
    rect->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
  };
  return f;
}

// The PID's lead corners, or a 5.83 ratio around 150 Hz if the design has no PID.
struct LeadCorners {
  double wd = 0.0, wt = 0.0, wc = 0.0;
  bool fromDesign = false;
};

LeadCorners pidLead(const FigureData& data) {
  LeadCorners l;
  const ControllerResult* pid = computed(data, "pid");
  if (const std::optional<PidParameters> p = pid ? pidParametersOf(*pid) : std::nullopt) {
    l.wd = p->derivativeCorner;
    l.wt = p->tamingCorner;
    l.wc = pid->crossover;
    l.fromDesign = true;
  }
  return l;
}

PaperFigure fig5a(const FigureData& data, const PaperClaims& claims) {
  const LeadCorners l = pidLead(data);
  PaperFigure f;
  f.id = QStringLiteral("Fig. 5a");
  f.fileStem = QStringLiteral("paper_fig05a_tamed_differentiator");
  f.title = QStringLiteral("The tamed differentiator (lead) of the PID");
  if (!l.fromDesign || !claims.pidLead) {
    f.caption = QStringLiteral("The design has no computed controller named \"pid\"; the PID's lead cannot be drawn.");
    f.build = [](QCustomPlot& plot) { resetPlot(plot, 1);
      showPlotMessage(plot, QStringLiteral("No PID in the design")); };
    return f;
  }
  const TransferFunction tamed = lead(l.wd, l.wt);
  const TransferFunction untamed = zero(l.wd);
  const std::vector<double> hz = logspace(kTheoryStartHz, kTheoryStopHz, 600);
  std::vector<BodeCurve> curves;
  curves.push_back({bodeData([&](double w) { return tamed.at(w); }, hz), curvePen(controllerColor("pid", 0)),
                    QStringLiteral("tamed differentiator (s/ω_d + 1)/(s/ω_t + 1)"), true});
  curves.push_back({bodeData([&](double w) { return untamed.at(w); }, hz), curvePen(controllerColor("pid", 0), 1.2, Qt::DashLine),
                    QStringLiteral("untamed differentiator s/ω_d + 1"), true});
  const double wMax = claims.pidLead->omega;
  const double maxPhase = claims.pidLead->phaseDeg;
  const double untamedHf = phaseDeg(untamed.at(hzToRadPerSec(kTheoryStopHz)));
  const double fd = radPerSecToHz(l.wd), ft = radPerSecToHz(l.wt), fc = radPerSecToHz(l.wc);
  f.claims.push_back(claim(f.id, QStringLiteral("Without the taming pole the differentiator's maximum phase lead would be 90°."),
                           QStringLiteral("the untamed s/ω_d + 1 reaches %1° at %2 kHz and tends to 90°.")
                               .arg(displayFixed(untamedHf, 2), displayFixed(kTheoryStopHz / 1e3, 0)),
                           ClaimVerdict::Reproduced));
  f.claims.push_back(claim(f.id, QStringLiteral("Placing zero and pole symmetrically around ω_c puts the maximum phase at ω_c."),
                           QStringLiteral("with the PID's f_d = %1 Hz and f_t = %2 Hz the maximum phase, %3°, is at %4 Hz; f_c = %5 Hz.")
                               .arg(displayFixed(fd, 2), displayFixed(ft, 1), displayFixed(maxPhase, 2),
                                    displayFixed(radPerSecToHz(wMax), 2), displayFixed(fc, 2)),
                           std::abs(radPerSecToHz(wMax) / fc - 1.0) < 1e-3 ? ClaimVerdict::Reproduced : ClaimVerdict::NotReproduced));
  f.caption = caption(QStringLiteral("Bode plot of the tamed differentiator of a PID; the taming pole limits the lead, which peaks "
                                     "at ω_c when zero and pole are placed symmetrically around it."),
                      QStringLiteral("the PID of this design has f_d = %1 Hz, f_t = %2 Hz (ω_t/ω_d = %3); its lead peaks at %4° at "
                                     "%5 Hz (f_c = %6 Hz); without the taming pole the phase tends to 90° (%7° at %8 kHz).")
                          .arg(displayFixed(fd, 2), displayFixed(ft, 1), displayFixed(l.wt / l.wd, 3), displayFixed(maxPhase, 2),
                               displayFixed(radPerSecToHz(wMax), 2), displayFixed(fc, 2), displayFixed(untamedHf, 2),
                               displayFixed(kTheoryStopHz / 1e3, 0)));
  f.build = [=](QCustomPlot& plot) {
    const std::vector<QCPAxisRect*> rects = resetPlot(plot, 2);
    drawBode(rects, curves, kTheoryStartHz, kTheoryStopHz, 15.0);
    rects[1]->axis(QCPAxis::atLeft)->setRange(-5.0, 95.0);
    for (QCPAxisRect* r : rects) {
      addVerticalMarker(r, fd, referenceLineColor(), r == rects[0] ? QStringLiteral("f_d") : QString(), Qt::DotLine);
      addVerticalMarker(r, ft, referenceLineColor(), r == rects[0] ? QStringLiteral("f_t") : QString(), Qt::DotLine);
    }
    addPointMarker(rects[1], radPerSecToHz(wMax), maxPhase, QColor(224, 82, 28),
                   QStringLiteral("max %1° at %2 Hz").arg(displayFixed(maxPhase, 1), displayFixed(radPerSecToHz(wMax), 0)),
                   Qt::AlignLeft | Qt::AlignBottom);
    placeLegendBelow(plot, 2);
  };
  return f;
}

PaperFigure fig5b(const FigureData& data) {
  const LeadCorners l = pidLead(data);
  const double wc = l.fromDesign ? l.wc : hzToRadPerSec(150.0);
  const double ratios[] = {2.0, 5.0, 10.0, 20.0, 50.0};
  const std::vector<double> hz = logspace(kTheoryStartHz, kTheoryStopHz, 600);
  std::vector<BodeCurve> curves;
  QStringList rows;
  std::vector<double> maxPhase, hfGain, lfGain;
  for (int i = 0; i < 5; ++i) {
    const double r = ratios[i];
    const TransferFunction g = lead(wc / std::sqrt(r), wc * std::sqrt(r));
    const double norm = 1.0 / std::abs(g.at(wc));
    curves.push_back({bodeData([&](double w) { return norm * g.at(w); }, hz), curvePen(familyColor(i, 5)),
                      QStringLiteral("ω_t/ω_d = %1").arg(displayFixed(r, 0)), true});
    maxPhase.push_back(phaseDeg(g.at(wc)));
    hfGain.push_back(db(norm * g.at(hzToRadPerSec(kTheoryStopHz) * 100.0)));
    lfGain.push_back(db(norm * g.at(hzToRadPerSec(kTheoryStartHz) / 100.0)));
    rows << QStringLiteral("%1: %2°, %3 dB, %4 dB")
                .arg(displayFixed(r, 0), displayFixed(maxPhase.back(), 1), displayFixed(hfGain.back(), 1),
                     displayFixed(lfGain.back(), 1));
  }
  bool increasing = true;
  for (std::size_t i = 1; i < maxPhase.size(); ++i)
    increasing = increasing && maxPhase[i] > maxPhase[i - 1] && hfGain[i] > hfGain[i - 1] && lfGain[i] < lfGain[i - 1];
  PaperFigure f;
  f.id = QStringLiteral("Fig. 5b");
  f.fileStem = QStringLiteral("paper_fig05b_lead_ratio");
  f.title = QStringLiteral("Lead filters of increasing ω_t/ω_d, centred on f_c and normalised to 0 dB there");
  f.claims.push_back(claim(f.id, QStringLiteral("A larger ω_t/ω_d gives more phase but also more high-frequency gain and less "
                                                "low-frequency gain (the linear trade-off)."),
                           QStringLiteral("ω_t/ω_d: maximum phase, high- and low-frequency gain relative to f_c — %1.")
                               .arg(rows.join(QStringLiteral("; "))),
                           increasing ? ClaimVerdict::Reproduced : ClaimVerdict::NotReproduced));
  f.caption = caption(QStringLiteral("increasing ω_t/ω_d increases the maximum phase and the high-frequency gain (precision "
                                     "suffers) and lowers the low-frequency gain (tracking suffers)."),
                      QStringLiteral("leads centred on f_c = %1 Hz and scaled to 0 dB there; ratio: phase at f_c, gain far above "
                                     "and far below — %2. Phase and high-frequency gain rise together, the low-frequency gain falls.")
                          .arg(displayFixed(radPerSecToHz(wc), 1), rows.join(QStringLiteral("; "))));
  const double fc = radPerSecToHz(wc);
  f.build = [=](QCustomPlot& plot) {
    const std::vector<QCPAxisRect*> rects = resetPlot(plot, 2);
    drawBode(rects, curves, kTheoryStartHz, kTheoryStopHz, 15.0);
    rects[1]->axis(QCPAxis::atLeft)->setRange(-5.0, 80.0);
    addVerticalMarker(rects[0], fc, referenceLineColor(), QStringLiteral("f_c"));
    addVerticalMarker(rects[1], fc, referenceLineColor());
    placeLegendBelow(plot, 2);
  };
  return f;
}

PaperFigure fig6a(const FigureData& data) {
  const LeadCorners l = pidLead(data);
  PaperFigure f;
  f.id = QStringLiteral("Fig. 6a");
  f.fileStem = QStringLiteral("paper_fig06a_reset_tamed_differentiator");
  f.title = QStringLiteral("Reset tamed differentiator: only the taming pole is reset (γ = 0)");
  if (!l.fromDesign) {
    f.caption = QStringLiteral("The design has no computed controller named \"pid\"; its lead corners are needed here.");
    f.build = [](QCustomPlot& plot) { resetPlot(plot, 1);
      showPlotMessage(plot, QStringLiteral("No PID in the design")); };
    return f;
  }
  const ResetElement sigmaR = gfore(l.wt, 0.0);
  const TransferFunction sigmaNr = zero(l.wd);
  const TransferFunction linear = lead(l.wd, l.wt);
  const std::vector<double> hz = logspace(kTheoryStartHz, kTheoryStopHz, 600);
  std::vector<BodeCurve> curves;
  curves.push_back({bodeData([&](double w) { return describingFunction(sigmaR, w) * sigmaNr.at(w); }, hz),
                    curvePen(familyColor(1, 3)), QStringLiteral("reset tamed differentiator, DF (γ = 0)"), true});
  curves.push_back({bodeData([&](double w) { return linear.at(w); }, hz), curvePen(controllerColor("pid", 0), 1.3, Qt::DashLine),
                    QStringLiteral("linear tamed differentiator (γ = 1)"), true});
  const double wHf = 1e4 * l.wt;
  const double hfPhase = phaseDeg(describingFunction(sigmaR, wHf) * sigmaNr.at(wHf));
  const double phaseGainAtWc = phaseDeg(describingFunction(sigmaR, l.wc) * sigmaNr.at(l.wc)) - phaseDeg(linear.at(l.wc));
  const double hfGainDiff = db(describingFunction(sigmaR, wHf) * sigmaNr.at(wHf)) - db(linear.at(wHf));
  f.claims.push_back(claim(f.id, QStringLiteral("With reset, the phase above ω_t does not return to zero; with γ = 0 it is 52°."),
                           QStringLiteral("far above f_t (at 10⁴·f_t) the DF phase is %1° (90° − 38.15°), the linear lead's ≈ 0°; "
                                          "the gain there is %2 dB above the linear lead's.")
                               .arg(displayFixed(hfPhase, 2), displayFixed(hfGainDiff, 2)),
                           std::abs(hfPhase - 52.0) < 1.0 ? ClaimVerdict::Reproduced : ClaimVerdict::NotReproduced));
  f.claims.push_back(claim(f.id, QStringLiteral("Around the bandwidth the reset adds very little phase compared with the linear lead."),
                           QStringLiteral("at f_c = %1 Hz the reset adds %2° to the linear lead's %3°.")
                               .arg(displayFixed(radPerSecToHz(l.wc), 1), displayFixed(phaseGainAtWc, 2),
                                    displayFixed(phaseDeg(linear.at(l.wc)), 2)),
                           std::abs(phaseGainAtWc) < 10.0 ? ClaimVerdict::Reproduced : ClaimVerdict::NotReproduced));
  f.caption = caption(QStringLiteral("the DF of the tamed differentiator with its taming pole reset keeps a positive phase above ω_t "
                                     "(52° for γ = 0) for a similar gain, but adds little phase near the bandwidth."),
                      QStringLiteral("with the PID's corners (f_d = %1 Hz, f_t = %2 Hz) the reset version has %3° far above f_t and "
                                     "%4 dB more gain there; at f_c it adds %5°.")
                          .arg(displayFixed(radPerSecToHz(l.wd), 2), displayFixed(radPerSecToHz(l.wt), 1), displayFixed(hfPhase, 2),
                               displayFixed(hfGainDiff, 2), displayFixed(phaseGainAtWc, 2)));
  const double fd = radPerSecToHz(l.wd), ft = radPerSecToHz(l.wt);
  f.build = [=](QCustomPlot& plot) {
    const std::vector<QCPAxisRect*> rects = resetPlot(plot, 2);
    drawBode(rects, curves, kTheoryStartHz, kTheoryStopHz, 15.0);
    rects[1]->axis(QCPAxis::atLeft)->setRange(-5.0, 65.0);
    for (QCPAxisRect* r : rects) {
      addVerticalMarker(r, fd, referenceLineColor(), r == rects[0] ? QStringLiteral("f_d") : QString(), Qt::DotLine);
      addVerticalMarker(r, ft, referenceLineColor(), r == rects[0] ? QStringLiteral("f_t") : QString(), Qt::DotLine);
    }
    addHorizontalLine(rects[1], std::atan(4.0 / std::numbers::pi) * 180.0 / std::numbers::pi, QColor(33, 144, 141), Qt::DotLine);
    placeLegendBelow(plot, 2);
  };
  return f;
}

PaperFigure fig6b(const FigureData& data) {
  const LeadCorners l = pidLead(data);
  const ControllerResult* a = computed(data, "reset_a");
  PaperFigure f;
  f.id = QStringLiteral("Fig. 6b");
  f.fileStem = QStringLiteral("paper_fig06b_reset_lead_vs_lead");
  f.title = QStringLiteral("Reset lead (ω_t = ω_d, corner αω_d) versus the PID's linear lead");
  const std::optional<ResetPidParameters> tuned = a ? resetPidParametersOf(*a) : std::nullopt;
  if (!l.fromDesign || !tuned) {
    f.caption = QStringLiteral("The design needs computed controllers \"pid\" and \"reset_a\" for this figure.");
    f.build = [](QCustomPlot& plot) {
      resetPlot(plot, 1);
      showPlotMessage(plot, QStringLiteral("No PID or Reset PID A in the design"));
    };
    return f;
  }
  const ResetPidParameters p = tuned.value_or(ResetPidParameters{});
  const ResetElement sigmaR = gfore(p.alpha * p.derivativeCorner, p.gamma);
  const ResetElement sigmaR1 = gfore(p.derivativeCorner, p.gamma);
  const TransferFunction z = zero(p.derivativeCorner);
  const TransferFunction linear = lead(l.wd, l.wt);
  auto resetLead = [&](double w) { return describingFunction(sigmaR, w) * z.at(w); };
  auto resetLead1 = [&](double w) { return describingFunction(sigmaR1, w) * z.at(w); };
  const std::vector<double> hz = logspace(kTheoryStartHz, kTheoryStopHz, 600);
  const QColor blue = controllerColor("reset_a", 1);
  std::vector<BodeCurve> curves;
  curves.push_back({bodeData(resetLead, hz), curvePen(blue),
                    QStringLiteral("reset lead, DF: corner αω_d, α = %1, γ = %2").arg(displayFixed(p.alpha, 2), displayFixed(p.gamma, 3)),
                    true});
  curves.push_back({bodeData(resetLead1, hz), curvePen(blue, 1.2, Qt::DotLine),
                    QStringLiteral("reset lead, DF: ω_t = ω_d exactly (α = 1)"), true});
  curves.push_back({bodeData([&](double w) { return linear.at(w); }, hz), curvePen(controllerColor("pid", 0), 1.4, Qt::DashLine),
                    QStringLiteral("PID's linear lead, ω_t/ω_d = %1").arg(displayFixed(l.wt / l.wd, 2)), true});
  const double wc = a->crossover;
  const double phaseReset = phaseDeg(resetLead(wc));
  const double phaseLinear = phaseDeg(linear.at(wc));
  const double wHf = hzToRadPerSec(kTheoryStopHz) * 100.0;
  const double wLf = hzToRadPerSec(kTheoryStartHz) / 100.0;
  const double riseReset = db(resetLead(wHf)) - db(resetLead(wLf));
  const double riseReset1 = db(resetLead1(wHf)) - db(resetLead1(wLf));
  const double riseLinear = db(linear.at(wHf)) - db(linear.at(wLf));
  double minPhase1 = 1e9;
  for (double fHz : hz) minPhase1 = std::min(minPhase1, phaseDeg(resetLead1(hzToRadPerSec(fHz))));
  f.claims.push_back(claim(f.id, QStringLiteral("With ω_t = ω_d the whole lead comes from reset: a 0 dB gain line with a positive phase."),
                           QStringLiteral("with ω_t = ω_d and γ = %1 the DF phase is positive everywhere (≥ %2°) but the gain is not "
                                          "flat: it rises %3 dB from low to high frequency.")
                               .arg(displayFixed(p.gamma, 3), displayFixed(minPhase1, 2), displayFixed(riseReset1, 2)),
                           ClaimVerdict::Partly));
  f.claims.push_back(claim(f.id, QStringLiteral("Reset gives the same phase lead as the linear lead with favourable gain behaviour."),
                           QStringLiteral("at f_c = %1 Hz the reset lead (α = %2) gives %3°, the PID's lead %4°; from low to high "
                                          "frequency the reset lead's gain rises %5 dB, the linear lead's %6 dB.")
                               .arg(displayFixed(radPerSecToHz(wc), 1), displayFixed(p.alpha, 2), displayFixed(phaseReset, 2),
                                    displayFixed(phaseLinear, 2), displayFixed(riseReset, 2), displayFixed(riseLinear, 2)),
                           std::abs(phaseReset - phaseLinear) < 1.0 && riseReset < riseLinear ? ClaimVerdict::Reproduced
                                                                                             : ClaimVerdict::NotReproduced));
  f.caption = caption(QStringLiteral("moving ω_t onto ω_d leaves only the reset's phase lead, a 0 dB gain line with positive phase; "
                                     "with the corner corrected by α the reset lead gives the PID's phase lead with a better gain "
                                     "shape."),
                      QStringLiteral("Reset PID A's lead gives %1° at f_c against the PID lead's %2°, with a low-to-high-frequency "
                                     "gain rise of %3 dB against %4 dB. With ω_t = ω_d exactly the DF phase stays positive, but the "
                                     "gain rises %5 dB rather than staying at 0 dB.")
                          .arg(displayFixed(phaseReset, 2), displayFixed(phaseLinear, 2), displayFixed(riseReset, 2),
                               displayFixed(riseLinear, 2), displayFixed(riseReset1, 2)));
  const double fc = radPerSecToHz(wc);
  f.build = [=](QCustomPlot& plot) {
    const std::vector<QCPAxisRect*> rects = resetPlot(plot, 2);
    drawBode(rects, curves, kTheoryStartHz, kTheoryStopHz, 15.0);
    rects[1]->axis(QCPAxis::atLeft)->setRange(-5.0, 80.0);
    addVerticalMarker(rects[0], fc, blue, QStringLiteral("f_c"));
    addVerticalMarker(rects[1], fc, blue);
    addPointMarker(rects[1], fc, phaseReset, blue);
    placeLegendBelow(plot, 2);
  };
  return f;
}

}  // namespace

std::vector<PaperFigure> theoryFigures(const FigureData& data, const PaperClaims& claims) {
  std::vector<PaperFigure> v;
  v.push_back(fig2());
  v.push_back(fig3());
  v.push_back(fig4(data, claims));
  v.push_back(fig5a(data, claims));
  v.push_back(fig5b(data));
  v.push_back(fig6a(data));
  v.push_back(fig6b(data));
  return v;
}

}  // namespace resetlab::ui::paper
