// SPDX-License-Identifier: GPL-3.0-or-later
/// @file certificates.cpp
/// The table of certificates.hpp: the H_β β-interval test (one reset state, DESIGN §3.7) and the
/// H_β LMI (any number of reset states, §3.19), and the circle criterion for a HIGS (§3.19).
#include "resetlab/stability/certificates.hpp"

#include <cmath>

#include "resetlab/stability/circle_criterion.hpp"

namespace resetlab {

namespace {

int resetStates(const Controller& c) { return c.resetElement ? c.resetElement->resetStateCount() : 0; }

CertificateRecord betaInterval(const Controller& c, const StabilityReport& s) {
  CertificateRecord r;
  r.applies = resetStates(c) == 1;
  r.tuneConstraint = "h_beta";
  if (!r.applies) {
    r.verdict = toString(HBetaVerdict::NotChecked);
    r.reason = c.higs ? "a HIGS never resets (its output is continuous)"
               : resetStates(c) == 0 ? "the element never resets (A_ρ = I)"
                                   : "it covers one reset state; this element has " + std::to_string(resetStates(c));
    return r;
  }
  r.verdict = toString(s.hBeta);
  if (s.betaInterval) r.margin = s.betaInterval->second - s.betaInterval->first;  // the width of the β interval
  r.reason = s.reason;
  return r;
}

CertificateRecord lmi(const Controller& c, const StabilityReport& s) {
  CertificateRecord r;
  r.applies = resetStates(c) >= 1;
  r.tuneConstraint = "h_beta";
  if (!r.applies) {
    r.verdict = toString(HBetaVerdict::NotChecked);
    r.reason = c.higs ? "a HIGS never resets (its output is continuous)" : "the element never resets (A_ρ = I)";
    return r;
  }
  if (s.lmi) {
    r.verdict = toString(s.lmi->verdict);
    r.margin = s.lmi->margin;
    r.reason = s.lmi->reason;
  } else {  // one reset state that the β interval refuted (or could not set up): the same test
    r.verdict = toString(s.hBeta);
    r.reason = "for one reset state the LMI is the β-interval test: " + s.reason;
  }
  return r;
}

// The HIGS's output lies in the sector [0, k_h]: the circle criterion (circle_criterion.hpp), with
// min Re(1 + k_h G(jω)) as its margin. The tuner has no constraint for it.
CertificateRecord circle(const Controller& c, const StabilityReport& s) {
  CertificateRecord r;
  r.applies = c.higs.has_value() && s.circleCriterion.has_value();
  if (!r.applies) {
    r.verdict = toString(CircleVerdict::NotChecked);
    r.reason = c.higs ? "it was not evaluated for this loop" : "it covers a HIGS; this element is a reset element";
    return r;
  }
  const CircleCriterionReport& cc = *s.circleCriterion;
  r.verdict = toString(cc.verdict);
  if (std::isfinite(cc.margin)) r.margin = cc.margin;
  r.reason = cc.reason;
  return r;
}

}  // namespace

const std::vector<CertificateDescriptor>& certificateTable() {
  static const std::vector<CertificateDescriptor> table{
      {"h_beta_interval", "H_β, β interval (one reset state)", betaInterval},
      {"h_beta_lmi", "H_β LMI (Beker, Hollot, Chait, Han 2004)", lmi},
      {"circle_criterion", "Circle criterion (HIGS sector [0, k_h])", circle},
  };
  return table;
}

std::string certificateTuneCommand(const std::string& designFile, const std::string& controller,
                                   const std::string& constraint) {
  return "resetlab tune " + (designFile.empty() ? std::string() : designFile + " ") + "--controller " + controller +
         " --objective tracking --constraint " + constraint + " -o " + controller + "_certified.json";
}

std::vector<CertificateRecord> certificateRecords(const Controller& controller, const StabilityReport& report) {
  std::vector<CertificateRecord> out;
  if (!hasElement(controller)) return out;
  for (const CertificateDescriptor& d : certificateTable()) {
    CertificateRecord r = d.record(controller, report);
    r.key = d.key;
    r.name = d.name;
    out.push_back(std::move(r));
  }
  return out;
}

bool anyCertificateHolds(const std::vector<CertificateRecord>& records) {
  for (const CertificateRecord& r : records)
    if (r.applies && r.verdict == toString(HBetaVerdict::Certified)) return true;
  return false;
}

std::string uncertifiedTuneConstraint(const std::vector<CertificateRecord>& records) {
  if (anyCertificateHolds(records)) return {};
  for (const CertificateRecord& r : records)
    if (r.applies) return r.tuneConstraint;
  return {};
}

}  // namespace resetlab
