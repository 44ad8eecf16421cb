// SPDX-License-Identifier: GPL-3.0-or-later
// resetlab analyze [DESIGN] [--json]: tuned gains, metrics, stability and time-domain results.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/harmonics/reset_count.hpp"
#include "resetlab/stability/certificates.hpp"
#include "resetlab/study/analysis_json.hpp"
#include "resetlab/study/metric_table.hpp"
#include "resetlab/study/stage_description.hpp"
#include "text_table.hpp"

namespace resetlab::app {

namespace {

void printHuman(const StudyResult& study, const std::string& designFile, std::ostream& out) {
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
  for (const MetricDescriptor& m : metricTable()) {
    std::vector<std::string> r{metricHeading(m, d)};
    for (const ControllerResult& c : study.controllers) r.push_back(metricText(m, readMetric(m, c, study)));
    t.addRow(r);
  }
  t.print(out);

  out << "\nStability and notes:\n";
  for (const ControllerResult& c : study.controllers) {
    if (!c.ok()) {
      out << "  " << c.spec.name << ": cannot be computed: " << *c.error << "\n";
      continue;
    }
    out << "  " << c.spec.name << ": " << c.stability.reason << "\n";
    const std::vector<CertificateRecord> records = certificateRecords(c.controller, c.stability);
    for (const CertificateRecord& r : records) {
      if (!r.applies) continue;
      out << "    " << r.name << ": " << r.verdict;
      if (r.margin) out << ", margin " << formatNumber(*r.margin, 3);
      out << "\n";
    }
    const std::string constraint = uncertifiedTuneConstraint(records);
    if (c.controller.resetElement && !constraint.empty())
      out << "    a certified design of this structure: " << certificateTuneCommand(designFile, c.spec.name, constraint) << "\n";
    if (c.timeDomainError) out << "  " << *c.timeDomainError << "\n";
    if (c.identificationError) out << "  " << *c.identificationError << "\n";
    if (c.identification && hasElement(c.controller)) {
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
      else printHuman(study, o->design, std::cout);
      // Exit 3 when any controller cannot be computed or its simulation diverged (all are still printed).
      bool anyFailed = study.stageError.has_value();  // a measured stage without a model to simulate
      for (const ControllerResult& c : study.controllers) anyFailed = anyFailed || !c.ok() || c.timeDomainError;
      return anyFailed ? kExitCannotCompute : kExitOk;
    };
  });
}

}  // namespace resetlab::app
