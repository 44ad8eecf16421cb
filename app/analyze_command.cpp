// SPDX-License-Identifier: GPL-3.0-or-later
// resetlab analyze [DESIGN] [--json]: tuned gains, metrics, stability and time-domain results.
#include <algorithm>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "resetlab/harmonics/reset_count.hpp"
#include "resetlab/study/analysis_json.hpp"
#include "resetlab/harmonics/closed_loop_harmonics.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/study/stage_description.hpp"
#include "text_table.hpp"

namespace resetlab::app {

namespace {

std::string hzOf(const std::optional<double>& omega) {
  return omega ? formatFixed(radPerSecToHz(*omega), 1) : "none";
}

std::string opt(const std::optional<double>& v, int decimals, const char* none = "none") {
  return v ? formatFixed(*v, decimals) : none;
}

std::string nm(const std::optional<ErrorSummary>& e, bool rms) {
  if (!e) return "—";
  return formatFixed((rms ? e->rms : e->max) * 1e9, 2);
}

void printHuman(const StudyResult& study, std::ostream& out) {
  const Design& d = study.design;
  out << "ResetLab " RESETLAB_VERSION " — " << d.name << "\n";
  for (const std::string& line : describeStage(study)) out << line << "\n";
  out << "Sampling " << formatNumber(d.samplingHz / 1000.0, 4) << " kHz; gains probed at " << formatNumber(d.probes.lowHz, 4)
      << " Hz and " << formatNumber(d.probes.highHz, 4) << " Hz\n\n";

  TextTable t;
  std::vector<std::string> header{""};
  for (const ControllerResult& c : study.controllers) header.push_back(c.spec.label);
  t.addRow(header);
  t.addRule();
  auto row = [&](const std::string& name, auto cell) {
    std::vector<std::string> r{name};
    for (const ControllerResult& c : study.controllers) r.push_back(c.ok() ? cell(c) : std::string("error"));
    t.addRow(r);
  };
  row("Kp", [](const ControllerResult& c) { return formatNumber(c.kp, 4); });
  row("γ", [](const ControllerResult& c) { return c.gamma ? formatFixed(*c.gamma, 4) : std::string("—"); });
  row("Crossover (Hz)", [](const ControllerResult& c) { return hzOf(c.metrics.crossover); });
  row("Phase margin (°)", [](const ControllerResult& c) { return opt(c.metrics.phaseMarginDeg, 2); });
  row("Gain margin (dB)", [](const ControllerResult& c) { return opt(c.metrics.gainMarginDb, 2); });
  row("Bandwidth, |T| = −3 dB (Hz)", [](const ControllerResult& c) { return hzOf(c.metrics.bandwidth); });
  row("Peak |S| (dB)", [](const ControllerResult& c) { return formatFixed(c.metrics.peakSensitivityDb, 2); });
  row("|C| at " + formatNumber(study.design.probes.lowHz, 4) + " Hz (dB)",
      [](const ControllerResult& c) { return formatFixed(c.metrics.lowFrequencyGainDb, 2); });
  row("|C| at " + formatNumber(study.design.probes.highHz, 4) + " Hz (dB)",
      [](const ControllerResult& c) { return formatFixed(c.metrics.highFrequencyGainDb, 2); });
  row("RMS tracking error (nm)", [](const ControllerResult& c) { return nm(c.tracking, true); });
  row("Max tracking error (nm)", [](const ControllerResult& c) { return nm(c.tracking, false); });
  row("RMS error, noise (nm)", [](const ControllerResult& c) { return nm(c.noise, true); });
  row("Max error, noise (nm)", [](const ControllerResult& c) { return nm(c.noise, false); });
  row("Peak |S_∞| (dB), harmonics", [](const ControllerResult& c) {
    if (!c.harmonics) return std::string("—");
    const std::vector<double>& s = c.harmonics->pseudoSensitivity;
    return formatFixed(toDb(*std::max_element(s.begin(), s.end())), 2);
  });
  row("Max resets per period (sweep)", [](const ControllerResult& c) {
    const std::optional<int> most =
        c.identification && c.controller.resetElement ? mostResetsPerPeriod(c.identification->resetsPerPeriod) : std::nullopt;
    return most ? std::to_string(*most) : std::string("—");
  });
  row("Base linear loop", [](const ControllerResult& c) { return std::string(c.stability.baseLinearStable ? "stable" : "unstable"); });
  row("H_β", [](const ControllerResult& c) { return std::string(toString(c.stability.hBeta)); });
  t.print(out);

  out << "\nStability and notes:\n";
  for (const ControllerResult& c : study.controllers) {
    if (!c.ok()) {
      out << "  " << c.spec.name << ": cannot be computed: " << *c.error << "\n";
      continue;
    }
    out << "  " << c.spec.name << ": " << c.stability.reason << "\n";
    if (c.timeDomainError) out << "  " << *c.timeDomainError << "\n";
    if (c.identificationError) out << "  " << *c.identificationError << "\n";
    if (c.identification && c.controller.resetElement) {
      for (const DfUnreliableBand& b : dfUnreliableBands(*c.identification))
        out << "  " << c.spec.name << ": the sampled loop resets up to " << b.maxResetsPerPeriod
            << " times per period from " << formatNumber(b.lowHz, 3) << " to " << formatNumber(b.highHz, 3)
            << " Hz; the describing function (two resets per period) does not hold there\n";
    }
  }
  if (study.stageError) out << "\n" << *study.stageError << "\n";
  if (isDefaultStage(d.plant))
    out << "\nThe stage is a fitted stand-in for the paper's (unpublished) model; see the report.\n";
}

}  // namespace

void addAnalyzeCommand(CLI::App& app, Action& action) {
  struct Options {
    std::string design;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("analyze", "Tune every controller of the design and print gains, loop metrics, "
                                                "stability verdicts and time-domain errors");
  cmd->add_option("design", o->design, "Design file (default: the built-in paper design)");
  cmd->add_flag("--json", o->json, "Print the resetlab.analysis/1 JSON document instead of a table");
  cmd->callback([o, &action] {
    action = [o] {
      const std::shared_ptr<const StudyResult> result = runStudy(designFromArgument(o->design), analyzeRequest());
      const StudyResult& study = *result;
      if (study.inputsError && !study.stageError) throw InputError(*study.inputsError);
      if (o->json) std::cout << analysisJson(study);
      else printHuman(study, std::cout);
      // Exit 3 when any controller cannot be computed or its simulation diverged (all are still printed).
      bool anyFailed = study.stageError.has_value();  // a measured stage without a model to simulate
      for (const ControllerResult& c : study.controllers) anyFailed = anyFailed || !c.ok() || c.timeDomainError;
      return anyFailed ? kExitCannotCompute : kExitOk;
    };
  });
}

}  // namespace resetlab::app
