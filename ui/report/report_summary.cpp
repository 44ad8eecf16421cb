// SPDX-License-Identifier: GPL-3.0-or-later
// The report's first page: what was computed, from which design, with which result.
#include <algorithm>
#include <cmath>
#include <functional>

#include "figures/display_format.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/metric_display.hpp"
#include "report/report_data.hpp"
#include "report/report_certificates.hpp"
#include "report/report_html.hpp"
#include "report/report_sections.hpp"
#include "resetlab/structures/structure_registry.hpp"
#include "resetlab/study/metric_table.hpp"
#include "resetlab/study/stage_description.hpp"

namespace resetlab::ui::sections {

using html::esc;

namespace {

const QString kGood = QStringLiteral("#1b7a2f");
const QString kBad = QStringLiteral("#b3261e");
const QString kNeutral = QStringLiteral("#6b6b6b");


QString poles(const std::vector<std::complex<double>>& p) {
  QStringList parts;
  for (std::size_t i = 0; i < p.size() && i < 2; ++i) {
    if (i == 1 && std::abs(p[1] - std::conj(p[0])) < 1e-9 * std::abs(p[0])) break;
    const std::complex<double> z = p[i];
    if (std::abs(z.imag()) < 1e-9 * std::max(1.0, std::abs(z)))
      parts << displayFixed(z.real(), 2);
    else
      parts << QStringLiteral("%1 ± %2j").arg(displayFixed(z.real(), 2), displayFixed(std::abs(z.imag()), 1));
  }
  return parts.join(QStringLiteral(", ")) + QStringLiteral(" rad/s");
}

QString provenance(const ReportData& data) {
  const Design& d = data.study->design;
  const MassSpringDamper& m = d.plant.model;
  QString plant = QStringLiteral("mass-spring-damper 1/(m s² + c s + k): m = %1 kg, c = %2 N·s/m, k = %3 N/m (resonance %4 Hz, "
                                 "ζ = %5)")
                      .arg(displayFixed(m.mass, 3), displayFixed(m.damping, 2), displayScientific(m.stiffness, 4),
                           displayFixed(radPerSecToHz(m.naturalFrequency()), 1), displayFixed(m.dampingRatio(), 3));
  if (d.plant.delay > 0.0) plant += QStringLiteral(" with a delay of %1 ms").arg(displayFixed(d.plant.delay * 1e3, 3));
  if (d.plant.kind == PlantKind::MeasuredFrf) {
    QStringList lines;
    for (const std::string& line : describeStage(*data.study)) lines << esc(line);
    plant = lines.join(QStringLiteral("<br/>")) + QStringLiteral("<br/>A user-supplied measurement (see the stage section).");
  } else if (isDefaultStage(d.plant))
    plant += QStringLiteral("<br/><b>A fitted stand-in:</b> the paper names a second-order mass-spring-damper but gives no "
                            "numbers; these were chosen so that the paper's tuning rules return its gains. Results about the "
                            "stage are about this model, not the paper's hardware.");
  else
    plant += QStringLiteral("<br/>A user-supplied model (not the default stand-in of the paper's stage).");
  const ScenarioSpec& s = d.scenario;
  const QString scenario =
      QStringLiteral("triangular reference ±%1 nm, %2 moves, v ≤ %3 µm/s, a ≤ %4 mm/s², j ≤ %5 m/s³, snap ≤ %6 m/s⁴, "
                     "then %10 s at rest (simulated, in no metric: the tracking RMS and max run from the end of the first "
                     "move to the end of the last); %7 feedforward (model mismatch ×%8); noise uniform in ±%9 nm")
          .arg(displayFixed(s.trajectory.amplitude * 1e9, 0), QString::number(s.trajectory.moves),
               displayFixed(s.trajectory.maxVelocity * 1e6, 1), displayFixed(s.trajectory.maxAcceleration * 1e3, 2),
               displayFixed(s.trajectory.maxJerk, 3), displayFixed(s.trajectory.maxSnap, 0),
               QString::fromLatin1(toString(s.feedforward.kind)), displayFixed(s.feedforward.mismatch, 2),
               displayFixed(s.noise.amplitude * 1e9, 0), displayFixed(s.trajectory.settle, 3)) +
      QStringLiteral(" (seed %1, %2 s, metrics over the last %3 s); identification %4 points %5–%6 Hz, %7 nm sine")
          .arg(QString::number(s.noise.seed), displayFixed(s.noise.duration, 2), displayFixed(s.noise.window, 2),
               QString::number(s.identification.points), displayFixed(s.identification.startHz, 0),
               displayFixed(s.identification.stopHz, 0), displayFixed(s.identification.amplitude * 1e9, 0));
  std::vector<QStringList> rows{
      {QStringLiteral("Item"), QStringLiteral("Value")},
      {QStringLiteral("Design"), esc(d.name)},
      {QStringLiteral("Design file"), esc(data.source.origin)},
      {QStringLiteral("SHA-256 of the design text"), QStringLiteral("<span style=\"font-family:'DejaVu Sans Mono'; font-size:7pt\">%1</span>")
                                                          .arg(esc(data.digest))},
      {QStringLiteral("ResetLab version"), QStringLiteral(RESETLAB_VERSION)},
      {QStringLiteral("Generated"), esc(data.date.toString(Qt::ISODate))},
      {QStringLiteral("Sampling rate"), QStringLiteral("%1 kHz (simulations: ZOH plant, Tustin controller)").arg(displayFixed(d.samplingHz / 1e3, 1))},
      {QStringLiteral("Plant"), plant},
      {QStringLiteral("Scenario"), esc(scenario)},
      {QStringLiteral("Gain probes"), QStringLiteral("low frequency %1 Hz (tracking index), high frequency %2 Hz (precision index)")
                                          .arg(displayFixed(d.probes.lowHz, 1), displayFixed(d.probes.highHz, 0))},
  };
  QString t = html::table(rows, 24);
  // Left-align the value column of this two-column table.
  t.replace(QStringLiteral("align=\"right\""), QStringLiteral("align=\"left\""));
  return t;
}

// A table with a row per quantity and a column per controller of the study.
class ControllerTable {
public:
  using Cell = std::function<QString(const ControllerResult&)>;

  ControllerTable(const StudyResult& study, const QString& firstHeader) : study_(study) {
    QStringList header{firstHeader};
    for (const ControllerResult& c : study.controllers) header << esc(controllerLabel(c));
    rows_.push_back(header);
  }
  /// A row of what the design asks for: every controller has it.
  void specRow(const QString& name, const Cell& cell) { add(name, cell, false); }
  /// A row of a computed result: "not computed" for a controller that could not be tuned.
  void resultRow(const QString& name, const Cell& cell) { add(name, cell, true); }
  QString toHtml(int firstColumnPercent) const { return html::table(rows_, firstColumnPercent); }

private:
  void add(const QString& name, const Cell& cell, bool needsResult) {
    QStringList r{name};
    for (const ControllerResult& c : study_.controllers)
      r << (c.ok() || !needsResult ? cell(c) : html::colored(QStringLiteral("not computed"), kBad));
    rows_.push_back(r);
  }

  const StudyResult& study_;
  std::vector<QStringList> rows_;
};

QString parameters(const StudyResult& study) {
  ControllerTable table(study, QStringLiteral("Parameter"));
  const auto info = [](const ControllerResult& c) -> const StructureInfo& { return structureOf(c.spec).info(); };
  table.specRow(QStringLiteral("Name in the design"), [](const ControllerResult& c) { return esc(c.spec.name); });
  table.specRow(QStringLiteral("Structure"), [&](const ControllerResult& c) {
    return esc(QString::fromStdString(info(c).name + " (" + info(c).source + ")"));
  });
  table.specRow(QStringLiteral("Target crossover f_c [Hz]"), [](const ControllerResult& c) { return displayFixed(c.spec.crossoverHz, 1); });
  table.specRow(QStringLiteral("Target phase margin [°]"), [](const ControllerResult& c) { return displayFixed(c.spec.phaseMarginDeg, 1); });
  table.resultRow(QStringLiteral("Gain rule"), [](const ControllerResult& c) { return esc(QString::fromStdString(c.gainRule)); });
  table.resultRow(QStringLiteral("γ (reset factor)"), [](const ControllerResult& c) {
    if (!c.gamma) return QStringLiteral("—");
    return displayFixed(*c.gamma, 4) + (c.solved.count("gamma") ? QStringLiteral(" (solved)") : QStringLiteral(" (fixed)"));
  });
  table.resultRow(QStringLiteral("Kp"), [](const ControllerResult& c) { return displayScientific(c.kp, 4); });
  // What each structure's rule found, one row per value any controller has, in order of appearance.
  std::vector<const TunedValue*> rows;
  for (const ControllerResult& c : study.controllers)
    for (const TunedValue& v : c.tunedValues)
      if (std::none_of(rows.begin(), rows.end(), [&](const TunedValue* r) { return r->key == v.key; })) rows.push_back(&v);
  for (const TunedValue* row : rows) {
    const std::string key = row->key;
    const QString name = QString::fromStdString(row->label + (row->unit.empty() ? "" : " [" + row->unit + "]"));
    table.resultRow(esc(name), [key](const ControllerResult& c) {
      for (const TunedValue& v : c.tunedValues) {
        if (v.key != key) continue;
        if (!v.text.empty()) return esc(QString::fromStdString(v.text));
        return v.unit == "Hz" ? displayFixed(v.value, 1) : displayFixed(v.value, 3);
      }
      return QStringLiteral("—");
    });
  }
  return table.toHtml(30);
}

QString verdictColour(VerdictTone tone) {
  return tone == VerdictTone::Good ? kGood : tone == VerdictTone::Bad ? kBad : kNeutral;
}

// Every metric of the table, a row each, the paper's Table 1 quantities in bold.
QString metrics(const StudyResult& study) {
  ControllerTable table(study, QStringLiteral("Metric"));
  for (const MetricDescriptor& m : metricTable()) {
    const QString heading = esc(metricHeading(m, study.design));
    table.resultRow(m.headline ? QStringLiteral("<b>%1</b>").arg(heading) : heading,
                    [&m, &study](const ControllerResult& c) {
                      const MetricValue v = readMetric(m, c, study);
                      const QString text = esc(displayMetric(m, v));
                      if (v.isVerdict()) return html::colored(text, verdictColour(v.tone));
                      if (v.state == MetricValue::State::Failed) return html::colored(text, kBad);
                      return m.headline ? QStringLiteral("<b>%1</b>").arg(text) : text;
                    });
  }
  return table.toHtml(34);
}

// What each metric is, for the table above.
QString definitions(const StudyResult& study) {
  QStringList items;
  for (const MetricDescriptor& m : metricTable())
    items
        << QStringLiteral("<b>%1</b>: %2").arg(esc(metricLabel(m, study.design)), esc(QString::fromUtf8(m.definition)));
  return QStringLiteral("<p style=\"font-size:7pt; color:#555\">%1</p>").arg(items.join(QStringLiteral(" · ")));
}

}  // namespace


void summary(std::vector<ReportBlock>& out, const ReportData& data) {
  const StudyResult& study = *data.study;
  out.push_back(html::heading(QStringLiteral("ResetLab report"), 0));
  out.push_back(html::paragraph(
      QStringLiteral("<p style=\"font-size:11pt; color:#333\">%1</p><p>PID versus Reset PID controllers: describing-function "
                     "analysis, stability checks and simulated experiments of the sampled loop, as in “No More Differentiator "
                     "in PID” (Palanikumar, Saikumar, HosseinNia).</p>")
          .arg(esc(study.design.name))));
  out.push_back(html::paragraph(provenance(data)));
  out.push_back(html::heading(QStringLiteral("Metrics (in the style of the paper's Table 1)"), 1));
  out.push_back(html::paragraph(
      metrics(study) +
      QStringLiteral(
          "<p style=\"font-size:7.5pt; color:#555\">Frequency-domain metrics from the continuous-time describing "
          "function loop, as in the paper; time-domain errors from the sampled %1 kHz simulation (true error r − y). "
          "RMS and max tracking error from the end of the first move to the end of the last.</p>")
          .arg(displayFixed(study.design.samplingHz / 1e3, 0)) +
      definitions(study)));

  // Stability: the verdicts with their reasons, and what stands in for H_β where it cannot certify.
  QString text;
  QStringList uncertified;
  for (const ControllerResult& c : study.controllers) {
    const QString label = esc(controllerLabel(c));
    if (!c.ok()) {
      text += QStringLiteral("<p><b>%1</b>: %2</p>").arg(label, html::colored(QStringLiteral("could not be computed — ") + esc(*c.error), kBad));
      continue;
    }
    const StabilityReport& s = c.stability;
    QString line = QStringLiteral("<p><b>%1</b>: base linear loop (γ = 1) %2 (rightmost poles %3); H_β <b>%4</b>")
                       .arg(label, s.baseLinearChecked && !s.baseLinearStable ? QStringLiteral("<b>unstable</b>")
                                                                             : QString::fromLatin1(baseLinearVerdict(s)),
                            poles(s.rightmostPoles), esc(QString::fromLatin1(toString(s.hBeta))));
    if (s.betaInterval)
      line += QStringLiteral(" for β ∈ (%1, %2)").arg(displayFixed(s.betaInterval->first, 4), displayFixed(s.betaInterval->second, 4));
    line += QStringLiteral(" — %1.</p>").arg(esc(s.reason));
    text += line;
    const std::string& origin = data.source.origin;
    text += certificateList(study, c, origin.size() > 5 && origin.ends_with(".json") ? origin : std::string());
    // The paragraph below is about base linear loops that are unstable; the certificate list above
    // gives the reason for the others.
    if (c.controller.resetElement.has_value() && s.hBeta != HBetaVerdict::Certified && s.baseLinearChecked &&
        !s.baseLinearStable)
      uncertified << label;
  }
  if (!uncertified.isEmpty()) {
    QStringList evidence;
    for (const ControllerResult& c : study.controllers) {
      if (!c.ok() || !c.controller.resetElement.has_value() || c.stability.hBeta == HBetaVerdict::Certified ||
          !c.stability.baseLinearChecked || c.stability.baseLinearStable)
        continue;
      const SimulationResult* t = runOf(c, SimulationCase::Tracking);
      const SimulationResult* n = runOf(c, SimulationCase::Noise);
      QString e = QStringLiteral("%1: ").arg(esc(controllerLabel(c)));
      if (t)
        e += QStringLiteral("tracking run %1 over %2 s (%3 resets)")
                 .arg(t->diverged ? QStringLiteral("diverged") : QStringLiteral("bounded"), displayFixed(t->t.back(), 3),
                      QString::number(t->resetCount));
      if (n)
        e += QStringLiteral(", noise run %1 over %2 s")
                 .arg(n->diverged ? QStringLiteral("diverged") : QStringLiteral("bounded"), displayFixed(n->t.back(), 3));
      if (c.identification)
        e += QStringLiteral(", %1 of %2 identification runs diverged")
                 .arg(QString::number(divergedIdentificationPoints(c)), QString::number(c.identification->omega.size()));
      evidence << e;
    }
    text += QStringLiteral(
                "<p style=\"background-color:#fff4e5\"><b>H_β cannot certify %1 on this stage.</b> Their base linear loops "
                "(γ = 1) are unstable: with α &lt; 1 the base linear Reset PID is a lag network. The H_β condition requires a "
                "Hurwitz base loop, so it cannot succeed here, although the paper states that it was used for all controllers. "
                "The evidence of stability is the time-domain simulation of the sampled loop — %2. A bounded simulation is "
                "evidence for these inputs, not a proof of stability.</p>")
                .arg(uncertified.join(QStringLiteral(" and ")), evidence.join(QStringLiteral("; ")));
  }
  out.push_back(html::heading(QStringLiteral("Stability"), 1));
  out.push_back(html::paragraph(text));
  out.push_back(html::heading(QStringLiteral("Controllers and tuned parameters"), 1));
  out.push_back(html::paragraph(parameters(study)));
}

}  // namespace resetlab::ui::sections
