// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/report_certificates.hpp"

#include <cmath>

#include "figures/display_format.hpp"
#include "figures/figure_helpers.hpp"
#include "report/report_html.hpp"
#include "resetlab/stability/certificates.hpp"

namespace resetlab::ui::sections {

using html::esc;

namespace {

bool hasErrors(const ControllerResult& c) { return c.ok() && c.tracking && c.noise; }

// The study's certified controller of the same structure as `c`, with both runs: of several, the
// one whose crossover is nearest `c`'s. Null when the study holds none.
const ControllerResult* certifiedCounterpart(const StudyResult& study, const ControllerResult& c) {
  const ControllerResult* best = nullptr;
  for (const ControllerResult& o : study.controllers) {
    if (&o == &c || o.spec.kind != c.spec.kind || !hasErrors(o)) continue;
    if (!anyCertificateHolds(certificateRecords(o.controller, o.stability))) continue;
    if (!best || std::abs(o.spec.crossoverHz - c.spec.crossoverHz) < std::abs(best->spec.crossoverHz - c.spec.crossoverHz))
      best = &o;
  }
  return best;
}

QString nm(double metres) { return displayNanometres(metres) + QStringLiteral(" nm"); }

// "+12.3 %": the certified value against the uncertified one.
QString change(double certified, double uncertified) {
  if (!(uncertified > 0.0)) return QStringLiteral("n/a");
  const double percent = 100.0 * (certified - uncertified) / uncertified;
  return (percent >= 0.0 ? QStringLiteral("+") : QString()) + displayFixed(percent, 1) + QStringLiteral(" %");
}

// The paragraph on an uncertified `c`: the command that tunes it under `constraint`, and the
// tracking and noise RMS of the study's certified controller of the same structure against c's,
// or that running the command finds them.
QString certificateCost(const StudyResult& study, const ControllerResult& c, const std::string& constraint,
                        const std::string& designFile) {
  const QString command = esc(certificateTuneCommand(designFile, c.spec.name, constraint));
  const ControllerResult* certified = hasErrors(c) ? certifiedCounterpart(study, c) : nullptr;
  if (!certified)
    return QStringLiteral("<p style=\"margin-left:1em\">A certified design of this structure: <code>%1</code>. It trades "
                          "tracking and precision for the certificate; what that costs is found by running it and "
                          "comparing its errors with these.</p>")
        .arg(command);
  return QStringLiteral("<p style=\"margin-left:1em\">What the certificate costs: <b>%1</b>, of the same structure, is "
                        "certified. Its tracking RMS is %2 against %3 here (%4), its precision (noise RMS) %5 against "
                        "%6 (%7). A certified design tuned from this one: <code>%8</code>.</p>")
      .arg(esc(controllerLabel(*certified)), nm(certified->tracking->rms), nm(c.tracking->rms),
           change(certified->tracking->rms, c.tracking->rms), nm(certified->noise->rms), nm(c.noise->rms),
           change(certified->noise->rms, c.noise->rms), command);
}

}  // namespace

QString certificateList(const StudyResult& study, const ControllerResult& c, const std::string& designFile) {
  const std::vector<CertificateRecord> records = certificateRecords(c.controller, c.stability);
  if (records.empty()) return {};
  QString list = QStringLiteral("<ul style=\"margin-top:0\">");
  for (const CertificateRecord& r : records) {
    const bool holds = r.verdict == toString(HBetaVerdict::Certified);
    QString verdict = r.applies ? html::colored(esc(r.verdict), holds ? QStringLiteral("#1b7a2f") : QStringLiteral("#b3261e"))
                                : QStringLiteral("does not apply");
    if (r.applies && r.margin) verdict += QStringLiteral(", margin %1").arg(displayFixed(*r.margin, 4));
    list += QStringLiteral("<li>%1: %2 — %3</li>").arg(esc(r.name), verdict, esc(r.reason));
  }
  list += QStringLiteral("</ul>");
  const std::string constraint = uncertifiedTuneConstraint(records);
  if (!constraint.empty()) list += certificateCost(study, c, constraint, designFile);
  return list;
}

}  // namespace resetlab::ui::sections
