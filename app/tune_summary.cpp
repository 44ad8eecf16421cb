// SPDX-License-Identifier: GPL-3.0-or-later
// The summary `resetlab tune` prints: what was searched, what was found, and the trade-off.
#include "tune_summary.hpp"

#include "resetlab/base/format.hpp"
#include "resetlab/study/metric_table.hpp"
#include "text_table.hpp"

namespace resetlab::app {

namespace {

std::string withUnit(const TuningVariable& v) {
  const std::string unit = unitOf(v);
  return symbolOf(v) + (unit.empty() ? "" : " (" + unit + ")");
}

std::string opt(const std::optional<double>& v, int decimals) { return v ? formatFixed(*v, decimals) : "none"; }

std::string objectiveText(const AutotuneResult& r) {
  const TuningSettings& s = r.problem.settings;
  const std::string prec = std::string("precision ") + (s.precision == PrecisionMeasure::Rms ? "RMS" : "max");
  const std::string t0 = formatNanometres(r.scale.tracking) + " nm", p0 = formatNanometres(r.scale.precision) + " nm";
  switch (s.objective) {
    case TuningObjective::Tracking: return "tracking RMS / " + t0;
    case TuningObjective::Precision: return prec + " / " + p0;
    case TuningObjective::Weighted: break;
  }
  return formatNumber(s.trackingWeight, 3) + "·tracking RMS/" + t0 + " + " + formatNumber(1.0 - s.trackingWeight, 3) +
         "·" + prec + "/" + p0;
}

}  // namespace

std::string describeCandidate(const AutotuneResult& r, std::size_t index) {
  const TuningEvaluation& e = r.evaluations.at(index);
  std::string out;
  for (std::size_t i = 0; i < r.problem.variables.size(); ++i) {
    const TuningVariable& v = r.problem.variables[i].variable;
    const std::string unit = unitOf(v);
    out += (out.empty() ? "" : ", ") + symbolOf(v) + " = " + formatNumber(e.values[i], 5) +
           (unit.empty() ? "" : " " + unit);
  }
  return "(" + out + ")";
}

void printTuneSummary(const AutotuneResult& r, const std::string& output, const std::string& pareto, std::ostream& out) {
  const TuningProblem& p = r.problem;
  const TuningSettings& s = p.settings;
  out << "Tuning " << p.start.name << " (" << p.start.label << ") of \"" << r.tuned.name << "\"\n";
  out << "Objective (" << toString(s.objective) << "): " << objectiveText(r) << ", normalised by " << r.scale.source
      << "\n";
  out << "Search: " << r.evaluations.size() << " evaluations of budget " << s.budget << ", seed " << s.seed << ", "
      << formatFixed(r.search.seconds, 2) << " s: " << r.search.method << " (sample of " << r.search.sampleSize << ", "
      << r.search.localSearches << " searches in " << r.search.rounds << " rounds, " << r.search.localEvaluations
      << " evaluations)\n\n";

  const TuningEvaluation& start = r.start();
  const TuningEvaluation& best = r.bestEvaluation();
  TextTable vars;
  vars.addRow({"Variable", "Start", r.found ? "Tuned" : "Best found", "Bounds"});
  vars.addRule();
  for (std::size_t i = 0; i < p.variables.size(); ++i) {
    const TuningVariableRange& v = p.variables[i];
    vars.addRow({withUnit(v.variable), formatNumber(v.start, 5), formatNumber(best.values[i], 5),
                 "[" + formatNumber(v.low, 4) + ", " + formatNumber(v.high, 4) + "]"});
  }
  vars.print(out);
  out << "\n";

  TextTable m;
  m.addRow({"", "Start", r.found ? "Tuned" : "Best found"});
  m.addRule();
  const auto row = [&](const std::string& name, auto cell) { m.addRow({name, cell(start), cell(best)}); };
  const auto ifComputed = [](const TuningEvaluation& e, const std::string& text) { return e.metrics.computed ? text : "—"; };
  row("Objective J", [](const TuningEvaluation& e) { return e.objective ? formatFixed(*e.objective, 4) : "—"; });
  row("RMS tracking error (nm)",
      [&](const TuningEvaluation& e) { return ifComputed(e, formatNanometres(e.metrics.tracking.rms)); });
  row("Max tracking error (nm)",
      [&](const TuningEvaluation& e) { return ifComputed(e, formatNanometres(e.metrics.tracking.max)); });
  row("RMS error, noise (nm)",
      [&](const TuningEvaluation& e) { return ifComputed(e, formatNanometres(e.metrics.precision.rms)); });
  row("Max error, noise (nm)",
      [&](const TuningEvaluation& e) { return ifComputed(e, formatNanometres(e.metrics.precision.max)); });
  row("Kp", [](const TuningEvaluation& e) { return e.metrics.tuned ? formatNumber(e.metrics.kp, 4) : "—"; });
  row("γ", [](const TuningEvaluation& e) { return opt(e.metrics.gamma, 4); });
  row("Phase margin (°)", [](const TuningEvaluation& e) { return opt(e.metrics.phaseMarginDeg, 2); });
  row("Peak |S| (dB)", [](const TuningEvaluation& e) { return e.metrics.tuned ? formatFixed(e.metrics.peakSensitivityDb, 2) : "—"; });
  if (p.needsPseudoSensitivity())
    row("Peak |S_∞| (dB)", [](const TuningEvaluation& e) { return opt(e.metrics.peakPseudoSensitivityDb, 2); });
  m.print(out);

  out << "\nConstraints at the " << (r.found ? "tuned design" : "best candidate") << ":";
  for (const ConstraintValue& c : best.constraints) {
    const std::string unit = metricOf(c.constraint.quantity).unit;
    out << "\n  " << toString(c.constraint) << "  " << (c.holds ? "holds" : "FAILS");
    if (c.value && !isCondition(c.constraint.quantity)) out << " (" << formatNumber(*c.value, 5) << (unit.empty() ? "" : " " + unit) << ")";
  }
  out << "\n";
  if (!r.pareto.empty()) {
    out << "\nPareto front of the feasible candidates (" << r.pareto.size() << " designs):\n";
    TextTable f;
    f.addRow({"RMS tracking (nm)", "RMS noise (nm)", "Values"});
    f.addRule();
    const std::size_t shown = std::min<std::size_t>(r.pareto.size(), 12);
    for (std::size_t k = 0; k < shown; ++k) {
      const std::size_t i = r.pareto[k * (r.pareto.size() - 1) / std::max<std::size_t>(shown - 1, 1)];
      f.addRow({formatNanometres(r.evaluations[i].metrics.tracking.rms),
                formatNanometres(r.evaluations[i].metrics.precision.rms), describeCandidate(r, i)});
    }
    f.print(out);
    if (shown < r.pareto.size()) out << "(" << shown << " of " << r.pareto.size() << " shown, evenly spread)\n";
  }
  if (!pareto.empty() && r.found) out << "Wrote the Pareto front to " << pareto << "\n";
  if (!output.empty()) out << "Wrote the tuned design to " << output << "\n";
}

}  // namespace resetlab::app
