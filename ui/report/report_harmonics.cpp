// SPDX-License-Identifier: GPL-3.0-or-later
// The report's section on the closed-loop harmonics (DESIGN §3.11): where the describing function
// holds, read from the resets the sampled loop counts per period, and what that means for the
// paper's conclusions.
#include <algorithm>
#include <cmath>

#include "figures/display_format.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/plot_layout.hpp"
#include "report/report_html.hpp"
#include "report/report_sections.hpp"
#include "resetlab/harmonics/closed_loop_harmonics.hpp"
#include "resetlab/simulation/trajectory.hpp"

namespace resetlab::ui::sections {

using html::esc;

namespace {

// One identified point beside what the DF and the harmonics predict there.
struct SweepPoint {
  double hz = 0.0;
  double dfDb = 0.0;         ///< |S_DF|
  double pseudoDb = 0.0;     ///< |S_∞| (NaN where the harmonics were not computed)
  double firstDb = 0.0;      ///< identified first harmonic |S¹|
  double peakDb = 0.0;       ///< identified peak |y + n|/a
  int counted = 0;           ///< resets per period counted in the run
  int predicted = -1;        ///< resets per period the harmonics predict (−1: unknown)
};

std::vector<SweepPoint> sweepPoints(const ControllerResult& c) {
  std::vector<SweepPoint> out;
  if (!c.identification) return out;
  const IdentificationResult& id = *c.identification;
  for (std::size_t i = 0; i < id.omega.size(); ++i) {
    if (!id.computed[i] || id.diverged[i] || id.resetsPerPeriod[i] < 0) continue;
    SweepPoint p;
    p.hz = radPerSecToHz(id.omega[i]);
    p.dfDb = toDb(std::abs(id.sensitivityDf[i]));
    p.firstDb = toDb(std::abs(id.sensitivity[i]));
    p.peakDb = toDb(id.peak[i]);
    p.counted = id.resetsPerPeriod[i];
    p.pseudoDb = std::numeric_limits<double>::quiet_NaN();
    if (c.harmonics && id.omega[i] >= c.harmonics->omega.front() && id.omega[i] <= c.harmonics->omega.back()) {
      p.pseudoDb = toDb(pseudoSensitivityAt(*c.harmonics, id.omega[i]));
      const auto near = std::lower_bound(c.harmonics->omega.begin(), c.harmonics->omega.end(), id.omega[i]);
      p.predicted = c.harmonics->predictedResetsPerPeriod[static_cast<std::size_t>(
          std::min<std::ptrdiff_t>(near - c.harmonics->omega.begin(), static_cast<std::ptrdiff_t>(c.harmonics->omega.size()) - 1))];
    }
    out.push_back(p);
  }
  return out;
}

QString db(double v) { return std::isfinite(v) ? displayFixed(v, 2) : QStringLiteral("—"); }

// What the sweep says about one reset controller, in numbers.
struct Reading {
  std::vector<DfUnreliableBand> bands;
  double worstFirstAboveDfDb = 0.0;  ///< max of identified |S¹| − |S_DF| inside the bands
  double worstPeakAbovePseudoDb = 0.0;  ///< max of peak − |S_∞| inside the bands
  double reliableFromHz = 0.0;       ///< above the highest band
  double agreementFromHz = 0.0;      ///< twice the crossover, or the band's edge if higher
  double agreementDb = 0.0;          ///< max |peak − |S_∞|| from agreementFromHz up
  int agreementPoints = 0;
  double transitionDb = 0.0;         ///< max |peak − |S_∞|| between the band and agreementFromHz
  int transitionPoints = 0;
};

Reading readingOf(const ControllerResult& c, const std::vector<SweepPoint>& points) {
  Reading r;
  if (c.identification) r.bands = dfUnreliableBands(*c.identification);
  const auto inBand = [&r](double hz) {
    return std::any_of(r.bands.begin(), r.bands.end(), [hz](const DfUnreliableBand& b) { return hz >= b.lowHz && hz <= b.highHz; });
  };
  r.reliableFromHz = r.bands.empty() ? 0.0 : r.bands.back().highHz;
  // Near the crossover the prediction (continuous time, harmonics through the base linear loop)
  // is at its weakest: the agreement is read from twice the crossover up, the rest reported apart.
  r.agreementFromHz = std::max(r.reliableFromHz, 2.0 * c.spec.crossoverHz);
  for (const SweepPoint& p : points) {
    if (inBand(p.hz)) {
      r.worstFirstAboveDfDb = std::max(r.worstFirstAboveDfDb, p.firstDb - p.dfDb);
      if (std::isfinite(p.pseudoDb)) r.worstPeakAbovePseudoDb = std::max(r.worstPeakAbovePseudoDb, p.peakDb - p.pseudoDb);
    } else if (p.hz > r.reliableFromHz && std::isfinite(p.pseudoDb)) {
      const double gap = std::abs(p.peakDb - p.pseudoDb);
      if (p.hz >= r.agreementFromHz) {
        r.agreementDb = std::max(r.agreementDb, gap);
        ++r.agreementPoints;
      } else {
        r.transitionDb = std::max(r.transitionDb, gap);
        ++r.transitionPoints;
      }
    }
  }
  return r;
}

// "Resets per period" or "Switches to gain mode per period" (elementEvents).
QString eventsPerPeriod(const ControllerResult& c) {
  QString text = QString::fromLatin1(elementEvents(c.controller)) + QStringLiteral(" per period");
  text[0] = text[0].toUpper();
  return text;
}

QString bandsTable(const ControllerResult& c, const Reading& r, const std::vector<SweepPoint>& points) {
  std::vector<QStringList> rows{{QStringLiteral("From [Hz]"), QStringLiteral("To [Hz]"),
                                 eventsPerPeriod(c) + QStringLiteral(", counted (max)"),
                                 QStringLiteral("Predicted by the harmonics (max)")}};
  for (const DfUnreliableBand& b : r.bands) {
    int predicted = -1;
    for (const SweepPoint& p : points)
      if (p.hz >= b.lowHz && p.hz <= b.highHz) predicted = std::max(predicted, p.predicted);
    rows.push_back({displayFixed(b.lowHz, 1), displayFixed(b.highHz, 1), QString::number(b.maxResetsPerPeriod),
                    predicted >= 0 ? QString::number(predicted) : QStringLiteral("—")});
  }
  return html::table(rows, 25);
}

// About eight sweep points spread over the sweep, the band edges among them.
QString pointsTable(const ControllerResult& c, const std::vector<SweepPoint>& points) {
  std::vector<QStringList> rows{{QStringLiteral("f [Hz]"), QStringLiteral("|S_DF| [dB]"), QStringLiteral("|S_∞| [dB]"),
                                 QStringLiteral("identified |S¹| [dB]"), QStringLiteral("identified peak [dB]"),
                                 eventsPerPeriod(c).toLower() + QStringLiteral(", counted"), QStringLiteral("predicted")}};
  const std::size_t step = std::max<std::size_t>(1, points.size() / 8);
  for (std::size_t i = 0; i < points.size(); i += step) {
    const SweepPoint& p = points[i];
    rows.push_back({displayFixed(p.hz, 1), db(p.dfDb), db(p.pseudoDb), db(p.firstDb), db(p.peakDb),
                    QString::number(p.counted), p.predicted >= 0 ? QString::number(p.predicted) : QStringLiteral("—")});
  }
  return html::table(rows, 14);
}

QString reading(const ControllerResult& c, const Reading& r) {
  const QString label = esc(controllerLabel(c));
  const QString events = QString::fromLatin1(elementEvents(c.controller));
  if (r.bands.empty())
    return QStringLiteral("<p>%1 %2 twice per period at every identified frequency: the describing function's "
                          "assumption holds over the sweep.</p>")
        .arg(label, events);
  QStringList bands;
  for (const DfUnreliableBand& b : r.bands)
    bands << QStringLiteral("%1–%2 Hz (up to %3)").arg(displayFixed(b.lowHz, 0), displayFixed(b.highHz, 0),
                                                       QString::number(b.maxResetsPerPeriod));
  QString text = QStringLiteral(
                     "<p>%1: the sampled loop %5 more than twice per period over %2. The describing function and every "
                     "HOSIDF assume exactly two %5 per period, so neither describes the loop there: the identified first "
                     "harmonic lies up to %3 dB above the DF, and the peak error |y + n|/a up to %4 dB above the "
                     "pseudo-sensitivity |S_∞|.")
                     .arg(label, bands.join(QStringLiteral(", ")), displayFixed(r.worstFirstAboveDfDb, 1),
                          displayFixed(r.worstPeakAbovePseudoDb, 1), events);
  if (r.transitionPoints > 0)
    text += QStringLiteral(" Above %1 Hz it %5 twice per period; up to %2 Hz, around the crossover, |S_∞| and the "
                           "identified peak still differ by up to %3 dB (%4 sweep frequencies): the prediction is of the "
                           "continuous-time loop, with the harmonics carried around it as through its base linear part, and "
                           "both approximations are at their weakest near the crossover.")
                .arg(displayFixed(r.reliableFromHz, 0), displayFixed(r.agreementFromHz, 0), displayFixed(r.transitionDb, 2),
                     QString::number(r.transitionPoints), events);
  if (r.agreementPoints > 0)
    text += QStringLiteral(" From %1 Hz up, |S_∞| matches the identified peak within %2 dB at the %3 sweep frequencies there.")
                .arg(displayFixed(r.agreementFromHz, 0), displayFixed(r.agreementDb, 2), QString::number(r.agreementPoints));
  return text + QStringLiteral("</p>");
}

// What the counts mean for the comparison of a Reset PID with the PID (the paper's Table 1).
QString conclusions(const StudyResult& study) {
  const ControllerResult* pid = study.find("pid");
  if (!pid || !pid->ok() || !pid->tracking || !pid->noise) return {};
  const TrajectorySpec& t = study.design.scenario.trajectory;
  double moveHz = 0.0;
  try {
    moveHz = 1.0 / planMove(2.0 * t.amplitude, boundsOf(t)).duration();
  } catch (const std::exception&) {
    return {};
  }
  QStringList items;
  for (const ControllerResult& c : study.controllers) {
    if (!c.ok() || !hasElement(c.controller) || !c.tracking || !c.noise || !c.identification) continue;
    const std::vector<DfUnreliableBand> bands = dfUnreliableBands(*c.identification);
    const double lf = c.metrics.lowFrequencyGainDb - pid->metrics.lowFrequencyGainDb;
    const double hf = c.metrics.highFrequencyGainDb - pid->metrics.highFrequencyGainDb;
    const double edge = bands.empty() ? 0.0 : bands.back().highHz;
    QString item = QStringLiteral("<b>%1</b>: its DF gain is %2 dB above the PID's at %3 Hz (the paper's tracking argument) and "
                                  "%4 dB at %5 Hz (its precision argument). ")
                       .arg(esc(controllerLabel(c)), displayFixed(lf, 1), displayFixed(study.design.probes.lowHz, 0),
                            displayFixed(hf, 1), displayFixed(study.design.probes.highHz, 0));
    if (edge > study.design.probes.lowHz)
      item += QStringLiteral("The tracking moves (each about %1 s, so their spectrum lies mostly below %2 Hz) fall where the "
                             "loop %6 more than twice per period (below %3 Hz): there the DF gain does not describe the "
                             "loop, and the simulated tracking RMS is %4 nm against the PID's %5 nm. ")
                  .arg(displayFixed(1.0 / moveHz, 3), displayFixed(moveHz, 0), displayFixed(edge, 0),
                       displayFixed(c.tracking->rms * 1e9, 2), displayFixed(pid->tracking->rms * 1e9, 2),
                       QString::fromLatin1(elementEvents(c.controller)));
    if (study.design.probes.highHz > edge)
      item += QStringLiteral("The precision probe lies where it %3 twice per period, so the DF's high-frequency gain "
                             "holds: the maximum noise error is %1 nm against the PID's %2 nm.")
                  .arg(displayFixed(c.noise->max * 1e9, 2), displayFixed(pid->noise->max * 1e9, 2),
                       QString::fromLatin1(elementEvents(c.controller)));
    items << item;
  }
  if (items.isEmpty()) return {};
  return QStringLiteral("<p><b>What this means for the paper's conclusions (Table 1).</b> %1</p><p>For a designer: the DF "
                        "comparison of high-frequency gains (precision) can be trusted where the loop resets twice per "
                        "period; a low-frequency (tracking) advantage read from the DF must be checked in the sampled loop, "
                        "or the extra resets removed, e.g. with a shaping filter in the reset trigger.</p>")
      .arg(items.join(QStringLiteral("</p><p>")));
}

}  // namespace

void harmonics(std::vector<ReportBlock>& out, const ReportData& data, int& figureNumber) {
  const StudyResult& study = *data.study;
  std::vector<const ControllerResult*> reset;
  for (const ControllerResult& c : study.controllers)
    if (c.ok() && hasElement(c.controller)) reset.push_back(&c);
  if (reset.empty()) return;
  out.push_back(html::pageBreak());
  out.push_back(html::heading(QStringLiteral("Closed-loop harmonics: where the describing function holds"), 1));
  out.push_back(html::paragraph(QStringLiteral(
      "<p>The describing function keeps the first harmonic of the reset and assumes two resets per period. The closed-loop "
      "higher-order sinusoidal-input sensitivity functions add the odd harmonics the reset puts into the loop; their sum "
      "for a sine input is the pseudo-sensitivity |S_∞|, the peak error (van Eijk, Kostić, HosseinNia 2025). Both rest on "
      "the same assumption. The identification runs of the sampled %1 kHz loop count the resets (a HIGS's switches to "
      "gain mode) in every period and measure the peak |y + n|/a: where the count exceeds two, neither prediction "
      "holds.</p>")
                                                .arg(displayFixed(study.design.samplingHz / 1e3, 0))));
  const FigureData& fd = data.figures;
  for (const ControllerResult* c : reset) {
    const std::vector<SweepPoint> points = sweepPoints(*c);
    const Reading r = readingOf(*c, points);
    out.push_back(html::heading(controllerLabel(*c), 2));
    ReportBlock b;
    b.kind = ReportBlock::Kind::Figure;
    b.aspect = 0.55;
    const FigureData subset = onlyControllers(fd, {c->spec.name});
    b.build = [subset](QCustomPlot& plot) {
      QCPAxisRect* rect = resetPlot(plot, 1).front();
      addClosedLoopLegendKey(plot, drawClosedLoopPanel(rect, subset, ClosedLoopPanel::Sensitivity, true, true));
      placeLegendBelow(plot, 2);
    };
    b.fileStem = QStringLiteral("harmonics_%1").arg(QString::fromStdString(c->spec.name));
    QString caption = QStringLiteral("The DF sensitivity (line), the pseudo-sensitivity |S_∞| of the closed-loop harmonics up "
                                     "to order %1 (dashed), the identified first harmonic (circles) and peak |y + n|/a "
                                     "(triangles), and shaded the bands where the loop %2 more than twice per period.")
                          .arg(c->harmonics ? QString::number(c->harmonics->maxOrder) : QStringLiteral("—"),
                               QString::fromLatin1(elementEvents(c->controller)));
    if (c->harmonics) {
      const std::vector<double>& s = c->harmonics->pseudoSensitivity;
      const auto peak = std::max_element(s.begin(), s.end());
      caption += QStringLiteral(" Peak |S_∞| %1 dB at %2 Hz; DF peak |S| %3 dB.")
                     .arg(displayFixed(toDb(*peak), 2),
                          displayFixed(radPerSecToHz(c->harmonics->omega[static_cast<std::size_t>(peak - s.begin())]), 1),
                          displayFixed(c->metrics.peakSensitivityDb, 2));
    }
    b.html = html::caption(QStringLiteral("Figure %1").arg(figureNumber++), QStringLiteral("Harmonics of %1").arg(controllerLabel(*c)),
                           caption);
    out.push_back(std::move(b));
    out.push_back(html::paragraph(reading(*c, r)));
    if (!r.bands.empty()) out.push_back(html::paragraph(bandsTable(*c, r, points)));
    if (!points.empty())
      out.push_back(html::paragraph(QStringLiteral("<div style=\"font-size:7.5pt\">%1</div>").arg(pointsTable(*c, points))));
    else if (c->identificationError)
      out.push_back(html::paragraph(QStringLiteral("<p>The identification could not run: %1.</p>").arg(esc(*c->identificationError))));
  }
  out.push_back(html::paragraph(conclusions(study)));
}

}  // namespace resetlab::ui::sections
