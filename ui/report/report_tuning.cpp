// SPDX-License-Identifier: GPL-3.0-or-later
// The report's section on the automatic tuner (DESIGN §3.15): the search it ran, the tuned
// controller beside the starting one (the paper's, for the paper's design), the constraints at the
// result and the Pareto front of tracking against precision. The run is resetlab::autotune, the
// search of `resetlab tune`.
#include <QStringList>
#include <algorithm>
#include <cmath>
#include <exception>

#include "figures/display_format.hpp"
#include "figures/figure_helpers.hpp"
#include "figures/pareto_figure.hpp"
#include "figures/tuning_text.hpp"
#include "report/report_html.hpp"
#include "report/report_sections.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/study/metric_table.hpp"
#include "resetlab/study/stage_description.hpp"

namespace resetlab::ui {

using html::esc;

std::optional<ReportTuning> computeReportTuning(const Design& design, const ReportOptions& options,
                                                const ReportInputs& inputs) {
  const std::optional<TuningSettings>& settings = options.tuning ? options.tuning : design.tuning;
  if (!settings) return std::nullopt;
  ReportTuning out;
  AutotuneOptions run;
  run.cancel = inputs.cancel;
  if (inputs.progress)
    run.progress = [&inputs](const AutotuneProgress& p) {
      inputs.progress({ReportProgress::Part::Tuning, p.evaluations, p.budget});
    };
  try {
    out.result = std::make_shared<const AutotuneResult>(autotune(design, *settings, run));
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

namespace sections {

namespace {

const QString kDash = QStringLiteral("—");

QString number(const std::optional<double>& v, int decimals, const QString& unit = {}) {
  return v ? displayFixed(*v, decimals) + unit : QStringLiteral("none");
}

std::vector<TuningVariable> variablesOf(const AutotuneResult& r) {
  std::vector<TuningVariable> out;
  for (const TuningVariableRange& v : r.problem.variables) out.push_back(v.variable);
  return out;
}

// "−12.3 %" from `before` to `after`; a dash where it means nothing.
QString change(double before, double after) {
  if (!(std::abs(before) > 0.0)) return kDash;
  return displayFixed(100.0 * (after - before) / std::abs(before), 1) + QStringLiteral(" %");
}

// True if the tuned controller of `design` starts as the paper's controller of that name.
bool startsAsPaper(const Design& design, const std::string& name) {
  const Design paper = paperDesign();
  const ControllerSpec* ours = design.find(name);
  const ControllerSpec* theirs = paper.find(name);
  return ours && theirs && *ours == *theirs && design.plant == paper.plant && design.scenario == paper.scenario;
}

QString settingsText(const AutotuneResult& r) {
  const TuningSettings& s = r.problem.settings;
  QString objective;
  const QString precision = s.precision == PrecisionMeasure::Rms ? QStringLiteral("RMS") : QStringLiteral("max");
  switch (s.objective) {
    case TuningObjective::Tracking: objective = QStringLiteral("the RMS tracking error"); break;
    case TuningObjective::Precision: objective = QStringLiteral("the %1 error under measurement noise").arg(precision); break;
    case TuningObjective::Weighted:
      objective = QStringLiteral("J = %1·tracking + %2·precision (%3 under noise), each divided by its value at %4")
                      .arg(displayFixed(s.trackingWeight, 2), displayFixed(1.0 - s.trackingWeight, 2), precision,
                           esc(r.scale.source));
      break;
  }
  QStringList constraints;
  for (const TuningConstraint& c : s.constraints) constraints << esc(toString(c));
  return QStringLiteral("<p>Objective: %1. Constraints: %2. Seed %3, budget %4 evaluations; %5 evaluated in %6 s. "
                        "Search: %7 (a sample of %8 points, then %9 local searches in %10 rounds, %11 evaluations). "
                        "Every candidate was tuned, analysed and simulated on the sampled loop by the study pipeline, "
                        "as <tt>resetlab tune</tt> does with the same settings.</p>")
      .arg(objective, constraints.join(QStringLiteral(", ")), QString::number(s.seed), QString::number(s.budget),
           QString::number(r.evaluations.size()), displayFixed(r.search.seconds, 2), esc(r.search.method),
           QString::number(r.search.sampleSize), QString::number(r.search.localSearches),
           QString::number(r.search.rounds), QString::number(r.search.localEvaluations));
}

QString variablesTable(const AutotuneResult& r) {
  std::vector<QStringList> rows{{QStringLiteral("Variable"), QStringLiteral("Low"), QStringLiteral("High"),
                                 QStringLiteral("Start"), QStringLiteral("Tuned")}};
  const TuningEvaluation& best = r.bestEvaluation();
  for (std::size_t i = 0; i < r.problem.variables.size(); ++i) {
    const TuningVariableRange& v = r.problem.variables[i];
    const QString unit = QString::fromStdString(unitOf(v.variable));
    rows.push_back({variableSymbol(v.variable) + (unit.isEmpty() ? QString() : QStringLiteral(" [%1]").arg(unit)),
                    displayScientific(v.low, 4), displayScientific(v.high, 4), displayScientific(v.start, 4),
                    r.found ? displayScientific(best.values[i], 4) : kDash});
  }
  return html::table(rows, 28);
}

QString metricsTable(const AutotuneResult& r, const QString& startName) {
  const CandidateMetrics& a = r.start().metrics;
  const CandidateMetrics& b = r.bestEvaluation().metrics;
  std::vector<QStringList> rows{{QStringLiteral("Quantity"), startName, QStringLiteral("Tuned"), QStringLiteral("Change")}};
  const auto add = [&](const QString& q, const QString& x, const QString& y, const QString& d = kDash) {
    rows.push_back({q, x, y, d});
  };
  add(QStringLiteral("Kp"), displayScientific(a.kp, 4), displayScientific(b.kp, 4), change(a.kp, b.kp));
  if (a.gamma || b.gamma) add(QStringLiteral("γ"), number(a.gamma, 4), number(b.gamma, 4));
  add(QStringLiteral("Phase margin [°]"), number(a.phaseMarginDeg, 2), number(b.phaseMarginDeg, 2));
  add(QStringLiteral("Gain margin [dB]"), number(a.gainMarginDb, 2), number(b.gainMarginDb, 2));
  add(QStringLiteral("Bandwidth [Hz]"), number(a.bandwidthHz, 1), number(b.bandwidthHz, 1));
  add(QStringLiteral("Peak |S_DF| [dB]"), displayFixed(a.peakSensitivityDb, 2), displayFixed(b.peakSensitivityDb, 2));
  if (a.peakPseudoSensitivityDb || b.peakPseudoSensitivityDb)
    add(QStringLiteral("Peak |S_∞| [dB]"), number(a.peakPseudoSensitivityDb, 2), number(b.peakPseudoSensitivityDb, 2));
  add(QStringLiteral("Base linear loop"), a.baseLinearStable ? QStringLiteral("stable") : QStringLiteral("unstable"),
      b.baseLinearStable ? QStringLiteral("stable") : QStringLiteral("unstable"));
  add(QStringLiteral("H_β"), esc(std::string(toString(a.hBeta))), esc(std::string(toString(b.hBeta))));
  add(QStringLiteral("Tracking RMS [nm]"), displayNanometres(a.tracking.rms), displayNanometres(b.tracking.rms),
      change(a.tracking.rms, b.tracking.rms));
  add(QStringLiteral("Tracking max [nm]"), displayNanometres(a.tracking.max), displayNanometres(b.tracking.max),
      change(a.tracking.max, b.tracking.max));
  add(QStringLiteral("Precision RMS [nm]"), displayNanometres(a.precision.rms), displayNanometres(b.precision.rms),
      change(a.precision.rms, b.precision.rms));
  add(QStringLiteral("Precision max [nm]"), displayNanometres(a.precision.max), displayNanometres(b.precision.max),
      change(a.precision.max, b.precision.max));
  const std::optional<double>& ja = r.start().objective;
  const std::optional<double>& jb = r.bestEvaluation().objective;
  add(QStringLiteral("Objective J"), number(ja, 4), number(jb, 4));
  return html::table(rows, 34);
}

QString constraintsTable(const AutotuneResult& r) {
  std::vector<QStringList> rows{{QStringLiteral("Constraint"), QStringLiteral("At the tuned design"), QStringLiteral("Holds")}};
  for (const ConstraintValue& c : r.bestEvaluation().constraints) {
    const char* unit = metricOf(c.constraint.quantity).unit;
    const QString value = !c.value ? QStringLiteral("none")
                          : isCondition(c.constraint.quantity)
                              ? (*c.value > 0.5 ? QStringLiteral("holds") : QStringLiteral("does not hold"))
                              : displayFixed(*c.value, 2) + (*unit ? QStringLiteral(" ") + QString::fromUtf8(unit) : QString());
    rows.push_back({esc(toString(c.constraint)), value,
                    html::colored(c.holds ? QStringLiteral("yes") : QStringLiteral("no"),
                                  c.holds ? QStringLiteral("#1b7a2f") : QStringLiteral("#b3261e"))});
  }
  return html::table(rows, 40);
}

// Up to `count` designs of the front, evenly spread, with their errors and variables.
QString frontTable(const AutotuneResult& r, std::size_t count) {
  std::vector<QStringList> rows{{QStringLiteral("Tracking RMS [nm]"), QStringLiteral("Precision RMS [nm]"),
                                 QStringLiteral("J"), QStringLiteral("Design")}};
  const std::size_t n = r.pareto.size();
  const std::size_t shown = std::min(n, count);
  const std::vector<TuningVariable> vars = variablesOf(r);
  for (std::size_t k = 0; k < shown; ++k) {
    const std::size_t i = r.pareto[shown > 1 ? k * (n - 1) / (shown - 1) : 0];
    const TuningEvaluation& e = r.evaluations[i];
    rows.push_back({displayNanometres(e.metrics.tracking.rms), displayNanometres(e.metrics.precision.rms),
                    number(e.objective, 3), esc(variableValues(vars, e.values))});
  }
  QString out = html::table(rows, std::vector<int>{18, 18, 12, 52});
  if (shown < n)
    out += QStringLiteral("<p style=\"font-size:7.5pt; color:#555\">%1 of the %2 designs of the front, evenly spread.</p>")
               .arg(QString::number(shown), QString::number(n));
  return out;
}

}  // namespace

void tuning(std::vector<ReportBlock>& out, const ReportData& data, int& figureNumber) {
  const ReportTuning& t = *data.tuning;
  out.push_back(html::pageBreak());
  if (!t.result) {
    out.push_back(html::heading(QStringLiteral("Automatic tuning"), 1));
    out.push_back(html::paragraph(QStringLiteral("<p>The tuner could not run: %1.</p>").arg(esc(t.error))));
    return;
  }
  const AutotuneResult& r = *t.result;
  const ControllerSpec& start = r.problem.start;
  const QString name = controllerLabel(start);
  const QString label = esc(name);
  out.push_back(html::heading(QStringLiteral("Automatic tuning of %1").arg(name), 1));
  out.push_back(html::paragraph(settingsText(r) + variablesTable(r)));
  const bool paper = startsAsPaper(data.source.design, start.name);
  const QString startName = paper ? QStringLiteral("The paper's %1").arg(label) : QStringLiteral("Starting design");
  out.push_back(html::heading(QStringLiteral("The tuned design against %1").arg(paper ? QStringLiteral("the paper's")
                                                                                      : QStringLiteral("the start")),
                              2));
  QString verdict;
  if (r.found)
    verdict = QStringLiteral("<p>The tuned %1 has %2 (the start has J = 1 by construction). Its parameters: %3.</p>")
                  .arg(label, esc(objectiveText(r.bestEvaluation())),
                       esc(variableValues(variablesOf(r), r.bestEvaluation().values)));
  else
    verdict = QStringLiteral("<p>No candidate satisfied every constraint in %1 evaluations; the best one fails %2. The "
                             "design is unchanged and the table shows that candidate.</p>")
                  .arg(QString::number(r.evaluations.size()), esc(describeFailedConstraints(r.bestEvaluation())));
  out.push_back(html::paragraph(verdict + metricsTable(r, startName)));
  out.push_back(html::paragraph(constraintsTable(r)));

  ReportBlock fig;
  fig.kind = ReportBlock::Kind::Figure;
  fig.aspect = 0.62;
  fig.widthFraction = 0.85;
  const std::shared_ptr<const AutotuneResult> result = t.result;
  fig.build = [result](QCustomPlot& plot) { buildParetoFront(plot, *result); };
  fig.fileStem = QStringLiteral("tuning_pareto_front");
  const auto feasible = std::count_if(r.evaluations.begin(), r.evaluations.end(), [](const TuningEvaluation& e) { return e.feasible; });
  fig.html = html::caption(
      QStringLiteral("Figure %1").arg(figureNumber++), QStringLiteral("Tracking against precision: the Pareto front"),
      QStringLiteral("RMS tracking error against the RMS error under measurement noise of the %1 feasible candidates "
                     "(grey) of %2 evaluated; the %3 that no other beats in both are joined as the Pareto front. Square: "
                     "the starting design; star: the tuned design (lowest objective).")
          .arg(QString::number(feasible), QString::number(r.evaluations.size()), QString::number(r.pareto.size())));
  out.push_back(std::move(fig));
  if (!r.pareto.empty()) out.push_back(html::paragraph(frontTable(r, 8)));
}

}  // namespace sections

}  // namespace resetlab::ui
