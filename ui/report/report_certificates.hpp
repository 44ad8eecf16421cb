// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file report_certificates.hpp
/// The report's list of stability certificates for one controller: every row of the core's
/// certificate table (certificates.hpp) — whether it applies, its verdict, margin and reason — and,
/// where none certifies, the command that tunes the same structure under the certificate and what
/// the certificate costs in tracking and precision: from the study's certified controller of the
/// same structure when it holds one, otherwise found by running the command.
#include <QString>
#include <string>

#include "resetlab/study/study.hpp"

namespace resetlab::ui::sections {

/// HTML: a list of the certificate records of `c` (one of `study`'s controllers), and the tune
/// command and the certificate's cost when none certifies; empty for a linear controller.
/// `designFile` is the design's file (empty: the built-in design).
QString certificateList(const StudyResult& study, const ControllerResult& c, const std::string& designFile);


}  // namespace resetlab::ui::sections
