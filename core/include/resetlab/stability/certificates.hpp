// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file certificates.hpp
/// The stability certificates ResetLab knows, as one table: each row says, for one controller and
/// its StabilityReport, whether the certificate applies, its verdict, its margin and why. The
/// report's stability section, `analyze` (text and JSON) and the window iterate over the table and
/// never name a certificate; a new certificate (a circle criterion, say) is one more row in
/// certificates.cpp reading its part of the StabilityReport.
#include <optional>
#include <string>
#include <vector>

#include "resetlab/stability/stability.hpp"

namespace resetlab {

struct CertificateRecord {
  std::string name;              ///< "H_β LMI (Beker et al. 2004)"
  std::string key;               ///< the JSON name: "h_beta_lmi"
  bool applies = false;          ///< whether the certificate covers this controller's element
  std::string verdict;           ///< "certified" | "not certified" | "undecided" | "not checked"
  std::optional<double> margin;  ///< the certificate's own margin, where it has one
  std::string reason;            ///< why it applies, holds or fails, in a sentence
  /// The tuner's constraint that searches for designs it certifies (empty: none).
  std::string tuneConstraint;
};

struct CertificateDescriptor {
  std::string key;
  std::string name;
  CertificateRecord (*record)(const Controller& controller, const StabilityReport& report);
};

/// Every certificate, in the order the front ends list them.
const std::vector<CertificateDescriptor>& certificateTable();

/// The command that tunes `controller` of `designFile` (empty: the built-in design) under the
/// certificate's tuner constraint: `resetlab tune DESIGN --controller NAME --objective tracking
/// --constraint h_beta -o NAME_certified.json`.
std::string certificateTuneCommand(const std::string& designFile, const std::string& controller,
                                   const std::string& constraint);

/// The records of every certificate for one controller (a linear controller gets none).
std::vector<CertificateRecord> certificateRecords(const Controller& controller, const StabilityReport& report);

/// Whether one of the certificates that apply holds.
bool anyCertificateHolds(const std::vector<CertificateRecord>& records);

/// The tuner's constraint that searches for a certified design of a controller none of whose
/// applicable certificates holds: that of the first applicable record. Empty when one holds, or
/// when no applicable record has a constraint.
std::string uncertifiedTuneConstraint(const std::vector<CertificateRecord>& records);

}  // namespace resetlab
