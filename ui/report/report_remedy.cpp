// SPDX-License-Identifier: GPL-3.0-or-later
// The report's before-and-after of a shaping filter in the reset trigger (DESIGN §3.13): for a
// controller with a filter whose design also holds it without one, the resets counted per period,
// the identified |S| against the DF, the tracking and the precision of both, and what the filter
// costs, all read from the study.
#include <algorithm>
#include <cmath>
#include <optional>

#include "figures/display_format.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/plot_layout.hpp"
#include "report/report_html.hpp"
#include "report/report_sections.hpp"

namespace resetlab::ui::sections {

using html::esc;

namespace {

// The controller of `study` that is `shaped` but for its shaping filter (name and label aside).
const ControllerResult* unshapedTwin(const StudyResult& study, const ControllerResult& shaped) {
  if (!shaped.spec.shapingFilter) return nullptr;
  for (const ControllerResult& c : study.controllers) {
    if (&c == &shaped || c.spec.shapingFilter) continue;
    ControllerSpec s = shaped.spec;
    s.name = c.spec.name;
    s.label = c.spec.label;
    s.shapingFilter.reset();
    if (s == c.spec) return &c;
  }
  return nullptr;
}

// What the identification sweep counted for one controller.
struct Counts {
  std::vector<double> hz;
  std::vector<int> count;  ///< most resets in one measured period
  int most = 0;
  double mostHz = 0.0;
  /// The lowest sweep frequency from which every point up resets at most twice per period (none
  /// when the last point resets more often).
  std::optional<double> twiceFromHz;
};

Counts countsOf(const ControllerResult& c) {
  Counts out;
  if (!c.identification) return out;
  const IdentificationResult& id = *c.identification;
  for (std::size_t i = 0; i < id.omega.size(); ++i) {
    if (!id.computed[i] || id.diverged[i] || id.resetsPerPeriod[i] < 0) continue;
    out.hz.push_back(radPerSecToHz(id.omega[i]));
    out.count.push_back(id.resetsPerPeriod[i]);
    if (id.resetsPerPeriod[i] > out.most) {
      out.most = id.resetsPerPeriod[i];
      out.mostHz = out.hz.back();
    }
  }
  for (std::size_t i = out.hz.size(); i-- > 0;) {
    if (out.count[i] > 2) break;
    out.twiceFromHz = out.hz[i];
  }
  return out;
}

// The largest |identified S¹| − |S_DF| of the sweep (dB): how far the DF misses the loop.
double worstDfGapDb(const ControllerResult& c) {
  double worst = 0.0;
  if (!c.identification) return worst;
  const IdentificationResult& id = *c.identification;
  for (std::size_t i = 0; i < id.omega.size(); ++i)
    if (id.computed[i] && !id.diverged[i] && std::isfinite(std::abs(id.sensitivity[i])))
      worst = std::max(worst, toDb(std::abs(id.sensitivity[i])) - toDb(std::abs(id.sensitivityDf[i])));
  return worst;
}

QString runError(const std::optional<ErrorSummary>& e, bool rms) {
  return e ? displayNanometres(rms ? e->rms : e->max) : QStringLiteral("—");
}

QString change(const std::optional<ErrorSummary>& before, const std::optional<ErrorSummary>& after, bool rms) {
  if (!before || !after) return QStringLiteral("—");
  const double b = rms ? before->rms : before->max, a = rms ? after->rms : after->max;
  return QStringLiteral("%1%2 %").arg(a >= b ? QStringLiteral("+") : QString(), displayFixed(100.0 * (a / b - 1.0), 1));
}

QString twiceFrom(const Counts& c) {
  if (!c.twiceFromHz) return QStringLiteral("nowhere at the top of the sweep");
  if (!c.hz.empty() && *c.twiceFromHz <= c.hz.front()) return QStringLiteral("the whole sweep");
  return QStringLiteral("from %1 Hz up").arg(displayFixed(*c.twiceFromHz, 0));
}

QString crossover(const ControllerResult& c) {
  return c.metrics.crossover ? displayFixed(radPerSecToHz(*c.metrics.crossover), 1) : QStringLiteral("none");
}

QString comparisonTable(const ControllerResult& before, const ControllerResult& after, const Counts& cb, const Counts& ca) {
  const auto gamma = [](const ControllerResult& c) { return c.gamma ? displayFixed(*c.gamma, 4) : QStringLiteral("—"); };
  const auto pm = [](const ControllerResult& c) {
    return c.metrics.phaseMarginDeg ? displayFixed(*c.metrics.phaseMarginDeg, 1) : QStringLiteral("—");
  };
  const auto gm = [](const ControllerResult& c) {
    return c.metrics.gainMarginDb ? displayFixed(*c.metrics.gainMarginDb, 1) : QStringLiteral("none");
  };
  std::vector<QStringList> rows{
      {QStringLiteral("Quantity"), esc(controllerLabel(before)), esc(controllerLabel(after)), QStringLiteral("Change")},
      {QStringLiteral("Most resets in one period (at f)"),
       QStringLiteral("%1 (%2 Hz)").arg(QString::number(cb.most), displayFixed(cb.mostHz, 1)),
       QStringLiteral("%1 (%2 Hz)").arg(QString::number(ca.most), displayFixed(ca.mostHz, 1)), QString()},
      {QStringLiteral("Two resets per period over"), twiceFrom(cb), twiceFrom(ca), QString()},
      {QStringLiteral("Largest |S¹| − |S_DF| identified [dB]"), displayFixed(worstDfGapDb(before), 2),
       displayFixed(worstDfGapDb(after), 2), QString()},
      {QStringLiteral("γ (tuned for the phase margin)"), gamma(before), gamma(after), QString()},
      {QStringLiteral("Kp"), displayScientific(before.kp, 3), displayScientific(after.kp, 3), QString()},
      {QStringLiteral("First 0 dB crossing of L_DF [Hz]"), crossover(before), crossover(after), QString()},
      {QStringLiteral("PM there [°]"), pm(before), pm(after), QString()},
      {QStringLiteral("GM [dB]"), gm(before), gm(after), QString()},
      {QStringLiteral("DF peak |S| [dB]"), displayFixed(before.metrics.peakSensitivityDb, 2),
       displayFixed(after.metrics.peakSensitivityDb, 2), QString()},
      {QStringLiteral("Tracking RMS [nm]"), runError(before.tracking, true), runError(after.tracking, true),
       change(before.tracking, after.tracking, true)},
      {QStringLiteral("Tracking max [nm]"), runError(before.tracking, false), runError(after.tracking, false),
       change(before.tracking, after.tracking, false)},
      {QStringLiteral("Precision: noise RMS [nm]"), runError(before.noise, true), runError(after.noise, true),
       change(before.noise, after.noise, true)},
      {QStringLiteral("Precision: noise max [nm]"), runError(before.noise, false), runError(after.noise, false),
       change(before.noise, after.noise, false)},
      {QStringLiteral("Base linear loop"),
       QString::fromLatin1(baseLinearVerdict(before.stability)), QString::fromLatin1(baseLinearVerdict(after.stability)),
       QString()}};
  return html::table(rows, 30);
}

// The counts of both at the sweep frequencies where the one without the filter resets more than
// twice per period (every other one when there are many).
QString countsTable(const Counts& cb, const Counts& ca, const QString& before, const QString& after) {
  std::vector<QStringList> rows{{QStringLiteral("f [Hz]"), before, after}};
  std::vector<std::size_t> above;
  for (std::size_t i = 0; i < cb.hz.size(); ++i)
    if (cb.count[i] > 2) above.push_back(i);
  const std::size_t step = std::max<std::size_t>(1, above.size() / 10);
  for (std::size_t k = 0; k < above.size(); k += step) {
    const std::size_t i = above[k];
    const auto j = std::find(ca.hz.begin(), ca.hz.end(), cb.hz[i]);
    rows.push_back({displayFixed(cb.hz[i], 1), QString::number(cb.count[i]),
                    j == ca.hz.end() ? QStringLiteral("—") : QString::number(ca.count[static_cast<std::size_t>(j - ca.hz.begin())])});
  }
  return rows.size() > 1 ? html::table(rows, 16) : QString();
}

// What the filter does and costs, in the study's numbers.
QString reading(const ControllerResult& before, const ControllerResult& after, const Counts& cb, const Counts& ca) {
  const QString b = esc(controllerLabel(before)), a = esc(controllerLabel(after));
  QString text = QStringLiteral("<p>The filter moves the reset instants: %1 resets when C_s·e crosses zero instead of e. ")
                     .arg(a);
  if (cb.most <= 2) {
    text += QStringLiteral("%1 already resets twice per period over the sweep, so there is nothing for it to remove.").arg(b);
  } else {
    text += QStringLiteral("The most resets in one period fall from %1 (%2, at %3 Hz) to %4 (at %5 Hz); %2 resets twice per "
                           "period over %6, %7 over %8.")
                .arg(QString::number(cb.most), b, displayFixed(cb.mostHz, 1), QString::number(ca.most),
                     displayFixed(ca.mostHz, 1), twiceFrom(cb), a, twiceFrom(ca));
  }
  if (ca.most > 2 && !before.stability.baseLinearStable && !before.stability.rightmostPoles.empty() && !ca.hz.empty()) {
    const std::complex<double> p = before.stability.rightmostPoles.front();
    const double sigma = p.real();
    const double low = ca.hz.front();
    const double edge = ca.twiceFromHz.value_or(ca.hz.back());
    text += QStringLiteral(" Below that it cannot reach two: the base linear loop (γ = 1) of %1 is unstable, rightmost poles "
                           "%2 ± %3j rad/s, so between two resets half a period apart its flow grows by e^{σ/(2f)}, ×%4 at %5 Hz "
                           "and ×%6 at %7 Hz. A filter moves the reset instants; it does not change that flow.")
                .arg(b, displayFixed(sigma, 1), displayFixed(std::abs(p.imag()), 1),
                     displayFixed(std::exp(sigma / (2.0 * low)), 1), displayFixed(low, 0),
                     displayFixed(std::exp(sigma / (2.0 * edge)), 2), displayFixed(edge, 0));
  }
  text += QStringLiteral("</p><p><b>What it costs.</b> ");
  QStringList cost;
  if (before.tracking && after.tracking)
    cost << QStringLiteral("tracking RMS %1 → %2 nm (%3)")
                .arg(runError(before.tracking, true), runError(after.tracking, true),
                     change(before.tracking, after.tracking, true));
  if (before.noise && after.noise)
    cost << QStringLiteral("noise RMS %1 → %2 nm (%3), noise max %4 → %5 nm (%6)")
                .arg(runError(before.noise, true), runError(after.noise, true), change(before.noise, after.noise, true),
                     runError(before.noise, false), runError(after.noise, false),
                     change(before.noise, after.noise, false));
  cost << QStringLiteral("DF peak |S| %1 → %2 dB").arg(displayFixed(before.metrics.peakSensitivityDb, 2),
                                                       displayFixed(after.metrics.peakSensitivityDb, 2));
  if (before.gamma && after.gamma)
    cost << QStringLiteral("γ %1 → %2 to keep the phase margin at the design crossover, since the filter's phase shifts the "
                           "reset instants")
                .arg(displayFixed(*before.gamma, 3), displayFixed(*after.gamma, 3));
  const double designHz = after.spec.crossoverHz;
  if (after.metrics.crossover && std::abs(radPerSecToHz(*after.metrics.crossover) / designHz - 1.0) > 0.05)
    cost << QStringLiteral("Kp %1 → %2 for |L_DF| = 1 at %3 Hz, but the loop's |L_DF| now falls through 1 first at %4 Hz, "
                           "below the resonance, and rises again: the first crossing's phase margin reads %5° and the gain "
                           "margin %6, so the DF loop shape, not only the count, has changed")
                .arg(displayScientific(before.kp, 3), displayScientific(after.kp, 3), displayFixed(designHz, 0),
                     displayFixed(radPerSecToHz(*after.metrics.crossover), 1),
                     after.metrics.phaseMarginDeg ? displayFixed(*after.metrics.phaseMarginDeg, 1) : QStringLiteral("—"),
                     after.metrics.gainMarginDb ? displayFixed(*after.metrics.gainMarginDb, 1) + QStringLiteral(" dB")
                                                : QStringLiteral("none"));
  text += cost.join(QStringLiteral("; ")) +
          QStringLiteral(". The filter adds %1 states to the controller the rig runs.</p>")
              .arg(QString::number(after.spec.shapingFilter ? after.spec.shapingFilter->order() : 0));
  return text;
}

}  // namespace

void shapedTrigger(std::vector<ReportBlock>& out, const ReportData& data, int& figureNumber) {
  const StudyResult& study = *data.study;
  bool first = true;
  for (const ControllerResult& after : study.controllers) {
    if (!after.ok()) continue;
    const ControllerResult* twin = unshapedTwin(study, after);
    if (!twin || !twin->ok()) continue;
    const ControllerResult& before = *twin;
    if (first) {
      out.push_back(html::pageBreak());
      out.push_back(html::heading(QStringLiteral("A shaping filter in the reset trigger: before and after"), 1));
      out.push_back(html::paragraph(QStringLiteral(
          "<p>A shaping filter C_s in the reset trigger (DESIGN §3.13) is the field's remedy for the extra resets per period "
          "that spoil the describing function's prediction. Each pair below is one controller of the design with and "
          "without its filter, everything else equal; both are re-tuned to the same phase margin.</p>")));
      first = false;
    }
    const Counts cb = countsOf(before), ca = countsOf(after);
    out.push_back(html::heading(QStringLiteral("%1 against %2").arg(controllerLabel(after), controllerLabel(before)), 2));
    ReportBlock fig;
    fig.kind = ReportBlock::Kind::Figure;
    fig.aspect = 0.85;
    const FigureData pair = onlyControllers(data.figures, {before.spec.name, after.spec.name});
    fig.build = [pair](QCustomPlot& plot) {
      const std::vector<QCPAxisRect*> rects = resetPlot(plot, 2);
      drawResetCountPanel(rects[0], pair, true, false);
      addClosedLoopLegendKey(plot, drawClosedLoopPanel(rects[1], pair, ClosedLoopPanel::Sensitivity, false, true));
      placeLegendBelow(plot, 3);
    };
    fig.fileStem = QStringLiteral("shaped_trigger_%1").arg(QString::fromStdString(after.spec.name));
    fig.html = html::caption(
        QStringLiteral("Figure %1").arg(figureNumber++), QStringLiteral("The reset trigger with and without its filter"),
        QStringLiteral("Top: the most resets counted in one period of the identification sweep (a %1 nm sensor sine), "
                       "dashed the two the describing function assumes. Bottom: |S_DF| (lines), |S_∞| (dashed), the "
                       "identified first harmonic (circles) and peak (triangles), shaded where the loop resets more than "
                       "twice per period.")
            .arg(displayFixed(study.design.scenario.identification.amplitude * 1e9, 0)));
    out.push_back(std::move(fig));
    out.push_back(html::paragraph(reading(before, after, cb, ca)));
    out.push_back(html::paragraph(comparisonTable(before, after, cb, ca)));
    if (const QString counts = countsTable(cb, ca, esc(controllerLabel(before)), esc(controllerLabel(after))); !counts.isEmpty())
      out.push_back(html::paragraph(QStringLiteral("<p>Resets per period where %1 resets more than twice:</p>%2")
                                        .arg(esc(controllerLabel(before)), counts)));
  }
}

}  // namespace resetlab::ui::sections
