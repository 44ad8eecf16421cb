// SPDX-License-Identifier: GPL-3.0-or-later
// The report's reset laws (DESIGN §3.17–3.18): for each controller whose reset law is not the
// zero crossing and whose design also holds it with the zero crossing, the resets per second of
// the noise run, the most resets per period of the identification, the tracking and the
// precision of both, and the phase the law changes at the crossover by the amplitude-dependent DF
// of the band; with a plain statement of where the law does not help. Everything from the study.
#include <algorithm>
#include <cmath>
#include <optional>

#include "figures/display_format.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/plot_axes.hpp"
#include "figures/plot_layout.hpp"
#include "figures/plot_style.hpp"
#include "report/report_html.hpp"
#include "report/report_sections.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/reset/band_describing_function.hpp"

namespace resetlab::ui::sections {

using html::esc;

namespace {

// The controller of `study` that is `law` but for its reset law (name and label aside).
const ControllerResult* zeroCrossingTwin(const StudyResult& study, const ControllerResult& law) {
  if (law.spec.resetLaw.isZeroCrossing()) return nullptr;
  for (const ControllerResult& c : study.controllers) {
    if (&c == &law || !c.spec.resetLaw.isZeroCrossing()) continue;
    ControllerSpec s = law.spec;
    s.name = c.spec.name;
    s.label = c.spec.label;
    s.resetLaw = {};
    if (s == c.spec) return &c;
  }
  return nullptr;
}

std::optional<double> resetsPerSecond(const ControllerResult& c, double samplingHz) {
  if (!c.noiseRun || c.noiseRun->diverged || c.noiseRun->y.empty()) return std::nullopt;
  return static_cast<double>(c.noiseRun->resetCount) * samplingHz / static_cast<double>(c.noiseRun->y.size());
}

// The most resets in one period over the identification sweep, and where.
struct MostResets {
  int most = -1;
  double hz = 0.0;
};
MostResets mostResets(const ControllerResult& c) {
  MostResets m;
  if (!c.identification) return m;
  const IdentificationResult& id = *c.identification;
  for (std::size_t i = 0; i < id.omega.size(); ++i)
    if (id.computed[i] && !id.diverged[i] && id.resetsPerPeriod[i] > m.most) {
      m.most = id.resetsPerPeriod[i];
      m.hz = radPerSecToHz(id.omega[i]);
    }
  return m;
}

// ∠C(jω_c) at the amplitude A, degrees: the band's DF (the zero crossing's for no band).
double phaseAt(const ControllerResult& c, double hz, double amplitude) {
  return radToDeg(std::arg(controllerResponseAt(c.controller, hzToRadPerSec(hz), amplitude)));
}

QString relative(double before, double after) {
  return QStringLiteral("%1%2 %").arg(after >= before ? QStringLiteral("+") : QString(),
                                      displayFixed(100.0 * (after / before - 1.0), 1));
}

QString nm(const std::optional<ErrorSummary>& e, bool rms) {
  return e ? displayNanometres(rms ? e->rms : e->max) : QStringLiteral("—");
}

// "lowers X by 12.3 %", or "does not lower X (+0.4 %)": a change under `threshold` is no help.
QString verdict(const QString& what, double before, double after, double threshold = 0.01) {
  const double change = after / before - 1.0;
  if (change < -threshold) return QStringLiteral("lowers %1 by %2 %").arg(what, displayFixed(-100.0 * change, 1));
  return QStringLiteral("<b>does not lower %1</b> (%2)").arg(what, relative(before, after));
}

struct Pair {
  const ControllerResult* law;
  const ControllerResult* zc;
};

}  // namespace

void resetLaws(std::vector<ReportBlock>& out, const ReportData& data, int& figureNumber) {
  const StudyResult& study = *data.study;
  std::vector<Pair> pairs;
  for (const ControllerResult& c : study.controllers) {
    if (!c.ok()) continue;
    const ControllerResult* twin = zeroCrossingTwin(study, c);
    if (twin && twin->ok()) pairs.push_back({&c, twin});
  }
  if (pairs.empty()) return;
  const Design& d = study.design;
  const double amplitude = d.scenario.identification.amplitude;
  out.push_back(html::pageBreak());
  out.push_back(html::heading(QStringLiteral("Reset laws: zero crossing, band and dwell"), 1));
  out.push_back(html::paragraph(
      QStringLiteral("<p>Each controller below is one of the design with a reset law other than the zero crossing "
                     "(DESIGN §3.18), next to the same controller with the zero crossing. A reset band δ resets when "
                     "the trigger enters [−δ, δ] from outside (or jumps across it); a dwell Δ drops a reset asked "
                     "sooner than ⌈Δ f_s⌉ samples after the last. The rig of these runs: %1. The loop metrics of the "
                     "summary are the zero crossing's DF: the DF of a band depends on the amplitude (the resets come "
                     "asin(δ/A) early: the shaped-trigger HOSIDF of §3.13 at φ = −asin(δ/A)), so the phase below is "
                     "taken at A = %2 nm of the error, the scenario's identification amplitude, and the figure draws "
                     "it over A. A dwell shorter than half a period leaves the DF as it is.</p>")
          .arg(esc(describeRig(d.scenario.rig)), displayFixed(amplitude * 1e9, 0))));

  // The phase change at the crossover over the amplitude, one curve per band law.
  bool anyBand = false;
  for (const Pair& p : pairs) anyBand |= p.law->spec.resetLaw.band > 0.0;
  if (anyBand) {
    ReportBlock fig;
    fig.kind = ReportBlock::Kind::Figure;
    fig.aspect = 0.45;
    std::vector<Pair> bands;
    for (const Pair& p : pairs)
      if (p.law->spec.resetLaw.band > 0.0) bands.push_back(p);
    fig.build = [bands, amplitude, keep = data.study](QCustomPlot& plot) {
      (void)keep;  // the controllers the curves read live in the study
      QCPAxisRect* rect = resetPlot(plot, 1).front();
      rect->axis(QCPAxis::atBottom)->setScaleType(QCPAxis::stLogarithmic);
      rect->axis(QCPAxis::atBottom)->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
      rect->axis(QCPAxis::atBottom)->setLabel(QStringLiteral("amplitude A of the error e [nm]"));
      rect->axis(QCPAxis::atLeft)->setLabel(QStringLiteral("∠C_DF(jω_c) − zero crossing's [°]"));
      styleAxis(rect->axis(QCPAxis::atBottom));
      styleAxis(rect->axis(QCPAxis::atLeft));
      double low = 0.0, high = 0.0;
      int index = 0;
      for (const Pair& p : bands) {
        const double hz = p.law->spec.crossoverHz;
        const double zc = phaseAt(*p.zc, hz, amplitude);
        QVector<double> x, y;
        for (int i = 0; i <= 200; ++i) {
          const double a = 1e-9 * std::pow(10.0, 4.0 * i / 200.0);  // 1 nm – 10 µm
          x.push_back(a * 1e9);
          y.push_back(phaseAt(*p.law, hz, a) - zc);
          low = std::min(low, y.back());
          high = std::max(high, y.back());
        }
        QCPGraph* g = plot.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        g->setPen(curvePen(controllerColor(p.law->spec.name, index++)));
        g->setData(x, y);
        g->setName(controllerLabel(*p.law));
      }
      rect->axis(QCPAxis::atBottom)->setRange(1.0, 1e4);
      rect->axis(QCPAxis::atLeft)->setRange(low - 2.0, high + 2.0);
      auto* line = new QCPItemStraightLine(&plot);
      line->point1->setCoords(amplitude * 1e9, 0.0);
      line->point2->setCoords(amplitude * 1e9, 1.0);
      line->setPen(QPen(referenceLineColor(), 1.0, Qt::DashLine));
      placeLegendBelow(plot, 2);
    };
    fig.fileStem = QStringLiteral("reset_law_band_phase");
    fig.html = html::caption(
        QStringLiteral("Figure %1").arg(figureNumber++), QStringLiteral("The band's describing function depends on the amplitude"),
        QStringLiteral("The phase of C_DF at each controller's design crossover with its band, minus the zero crossing's, "
                       "over the amplitude A of the error (the shaped-trigger HOSIDF at φ = −asin(δ/A)); dashed, A = %1 nm "
                       "(the identification amplitude). Below A = δ the trigger never leaves the band and R stays linear.")
            .arg(displayFixed(amplitude * 1e9, 0)));
    out.push_back(std::move(fig));
  }

  for (const Pair& p : pairs) {
    const ControllerResult& law = *p.law;
    const ControllerResult& zc = *p.zc;
    const ResetLaw& r = law.spec.resetLaw;
    out.push_back(html::heading(QStringLiteral("%1: %2").arg(esc(controllerLabel(law)), esc(lawName(r))), 2));
    const std::optional<double> rl = resetsPerSecond(law, d.samplingHz), rz = resetsPerSecond(zc, d.samplingHz);
    const MostResets ml = mostResets(law), mz = mostResets(zc);
    const double hz = law.spec.crossoverHz;
    const double phaseLaw = phaseAt(law, hz, amplitude), phaseZc = phaseAt(zc, hz, amplitude);
    const auto most = [](const MostResets& m) {
      return m.most < 0 ? QStringLiteral("—")
                        : QStringLiteral("%1 (%2 Hz)").arg(QString::number(m.most), displayFixed(m.hz, 1));
    };
    const auto change = [](const std::optional<ErrorSummary>& a, const std::optional<ErrorSummary>& b, bool rms) {
      return a && b ? relative(rms ? a->rms : a->max, rms ? b->rms : b->max) : QStringLiteral("—");
    };
    QString lawText;
    if (r.band > 0.0) lawText += QStringLiteral("δ = %1 nm").arg(displayFixed(r.band * 1e9, 2));
    if (r.dwell > 0.0)
      lawText += QStringLiteral("%1Δ = %2 ms (%3 samples)")
                     .arg(lawText.isEmpty() ? QString() : QStringLiteral(", "), displayFixed(r.dwell * 1e3, 3),
                          QString::number(dwellSamples(r.dwell, d.samplingHz)));
    std::vector<QStringList> rows{
        {QStringLiteral("Quantity"), esc(controllerLabel(zc)) + QStringLiteral(" (zero crossing)"),
         esc(controllerLabel(law)) + QStringLiteral(" (") + lawText + QStringLiteral(")"), QStringLiteral("Change")},
        {QStringLiteral("Resets per second under noise"), rz ? displayFixed(*rz, 0) : QStringLiteral("—"),
         rl ? displayFixed(*rl, 0) : QStringLiteral("—"), rz && rl && *rz > 0 ? relative(*rz, *rl) : QString()},
        {QStringLiteral("Most resets per period, identification"), most(mz), most(ml), QString()},
        {QStringLiteral("Tracking RMS [nm]"), nm(zc.tracking, true), nm(law.tracking, true), change(zc.tracking, law.tracking, true)},
        {QStringLiteral("Tracking max [nm]"), nm(zc.tracking, false), nm(law.tracking, false), change(zc.tracking, law.tracking, false)},
        {QStringLiteral("Precision: noise RMS [nm]"), nm(zc.noise, true), nm(law.noise, true), change(zc.noise, law.noise, true)},
        {QStringLiteral("Precision: noise max [nm]"), nm(zc.noise, false), nm(law.noise, false), change(zc.noise, law.noise, false)},
        {QStringLiteral("∠C_DF at f_c = %1 Hz, A = %2 nm [°]").arg(displayFixed(hz, 0), displayFixed(amplitude * 1e9, 0)),
         displayFixed(phaseZc, 2), displayFixed(phaseLaw, 2),
         QStringLiteral("%1%2°").arg(phaseLaw >= phaseZc ? QStringLiteral("+") : QString(), displayFixed(phaseLaw - phaseZc, 2))}};
    out.push_back(html::paragraph(html::table(rows, 34)));
    QStringList said;
    if (rz && rl && *rz > 0) said << verdict(QStringLiteral("the resets per second under noise"), *rz, *rl, 0.05);
    if (zc.noise && law.noise) said << verdict(QStringLiteral("the precision error (noise RMS)"), zc.noise->rms, law.noise->rms);
    if (zc.noise && law.noise) said << verdict(QStringLiteral("the noise max"), zc.noise->max, law.noise->max);
    if (zc.tracking && law.tracking)
      said << verdict(QStringLiteral("the tracking RMS"), zc.tracking->rms, law.tracking->rms);
    if (mz.most >= 0 && ml.most >= 0)
      said << (ml.most < mz.most ? QStringLiteral("brings the most resets in one period of the identification from %1 to %2")
                                       .arg(QString::number(mz.most), QString::number(ml.most))
                                 : QStringLiteral("<b>does not lower the most resets per period</b> of the identification "
                                                  "(%1 against %2)")
                                       .arg(QString::number(ml.most), QString::number(mz.most)));
    QString phase;
    if (r.band > 0.0)
      phase = QStringLiteral(" In phase at the crossover, at A = %1 nm, the band %2 %3° (its DF resets asin(δ/A) = %4° "
                             "early).")
                  .arg(displayFixed(amplitude * 1e9, 0), phaseLaw >= phaseZc ? QStringLiteral("gains") : QStringLiteral("costs"),
                       displayFixed(std::abs(phaseLaw - phaseZc), 2),
                       displayFixed(radToDeg(bandPhaseLead(r.band, amplitude)), 2));
    else
      phase = QStringLiteral(" The dwell (%1 ms, shorter than the half period %2 ms at f_c) leaves the DF, and so the phase "
                             "at the crossover, as it is.")
                  .arg(displayFixed(r.dwell * 1e3, 3), displayFixed(500.0 / hz, 2));
    out.push_back(html::paragraph(QStringLiteral("<p>Against the zero crossing, the %1 %2.%3</p>")
                                      .arg(esc(lawName(r)), said.join(QStringLiteral("; ")), phase)));
  }
}

}  // namespace resetlab::ui::sections
