// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file report_data.hpp
/// Everything a report shows, computed once by the study pipeline (runStudy): tuning and
/// frequency analysis, the tracking and noise runs and the identification of every controller,
/// and the design landscape of the first Reset PID; plus the curve points and landscape images
/// the report draws from them.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QDateTime>
#include <QImage>
#include <QString>

#include "figures/figure_data.hpp"
#include "report/report_landscape.hpp"
#include "report/report_types.hpp"
#include "resetlab/tuning/autotune.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/study/design_landscape.hpp"

namespace resetlab::ui {

/// The automatic tuner's run of the report (the tuning section), when it has one.
struct ReportTuning {
  std::shared_ptr<const AutotuneResult> result;  ///< null if the tuner could not run
  std::string error;                             ///< why it could not
};

struct ReportData {
  DesignSource source;
  ReportOptions options;
  std::shared_ptr<const StudyResult> study;
  FigureData figures;  ///< points into `study`
  std::vector<LandscapeImage> landscapeImages;
  QDateTime date;
  std::string digest;  ///< SHA-256 of source.text
  std::optional<ReportTuning> tuning;  ///< none: the report has no tuning section
};

/// Computes the report's data. Controllers that cannot be tuned keep their message; simulations
/// that diverge are recorded as such. Throws InputError for an invalid design.
std::unique_ptr<ReportData> computeReportData(const DesignSource& source, const ReportOptions& options);

/// The tuner's run for the report: with options.tuning, else with the design's `tuning` object;
/// none when neither is given (the tuner does not run).
std::optional<ReportTuning> computeReportTuning(const Design& design, const ReportOptions& options);

/// The landscape grid shown in reports (γ from −0.9 to 0.9, α from 0.3 to 1.5).
LandscapeGridSpec reportLandscapeGrid();

/// The identification frequencies of `controller` whose run diverged.
std::size_t divergedIdentificationPoints(const ControllerResult& controller);

}  // namespace resetlab::ui
