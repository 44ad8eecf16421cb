// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/report_certificates.hpp"

#include "figures/display_format.hpp"
#include "report/report_html.hpp"
#include "resetlab/stability/certificates.hpp"

namespace resetlab::ui::sections {

using html::esc;

QString certificateList(const ControllerResult& c, const std::string& designFile) {
  const std::vector<CertificateRecord> records = certificateRecords(c.controller, c.stability);
  if (records.empty()) return {};
  QString list = QStringLiteral("<ul style=\"margin-top:0\">");
  bool certified = false;
  std::string constraint;
  for (const CertificateRecord& r : records) {
    const bool holds = r.verdict == toString(HBetaVerdict::Certified);
    certified = certified || (r.applies && holds);
    if (r.applies && constraint.empty()) constraint = r.tuneConstraint;
    QString verdict = r.applies ? html::colored(esc(r.verdict), holds ? QStringLiteral("#1b7a2f") : QStringLiteral("#b3261e"))
                                : QStringLiteral("does not apply");
    if (r.applies && r.margin) verdict += QStringLiteral(", margin %1").arg(displayFixed(*r.margin, 4));
    list += QStringLiteral("<li>%1: %2 — %3</li>").arg(esc(r.name), verdict, esc(r.reason));
  }
  list += QStringLiteral("</ul>");
  if (!certified && !constraint.empty()) {
    list += QStringLiteral("<p style=\"margin-left:1em\">A certified design of this structure: <code>%1</code>. It trades tracking and "
                           "precision for the certificate: compare its errors with these.</p>")
                .arg(esc(certificateTuneCommand(designFile, c.spec.name, constraint)));
  }
  return list;
}

}  // namespace resetlab::ui::sections
