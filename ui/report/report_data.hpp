// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file report_data.hpp
/// Everything a report shows, computed once: the study (tuning and frequency analysis), the
/// tracking and noise runs and the identification of every controller, and the design
/// landscapes. The simulations and sweeps run in parallel threads.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <QDateTime>
#include <QImage>
#include <QString>

#include "figures/figure_data.hpp"
#include "report/report.hpp"
#include "resetlab/design_landscape.hpp"

namespace resetlab::ui {

/// One rendered design-landscape image and what it shows.
struct LandscapeImage {
  QString title;
  QString caption;
  QString fileStem;
  QImage image;       ///< null if it could not be rendered (see error)
  QString error;
};

struct ReportData {
  ReportSource source;
  ReportOptions options;
  StudyResult study;
  FigureData figures;  ///< points into `study`: ReportData is neither copied nor moved
  std::map<std::string, std::size_t> identificationDiverged;  ///< frequencies whose run diverged
  /// By Reset PID name: the landscape of the design's first computed Reset PID.
  std::map<std::string, std::shared_ptr<const DesignLandscape>> landscapes;
  std::vector<LandscapeImage> landscapeImages;
  QDateTime date;
  std::string digest;  ///< SHA-256 of source.text

  ReportData() = default;
  ReportData(const ReportData&) = delete;
  ReportData& operator=(const ReportData&) = delete;
};

/// Computes the report's data. Controllers that cannot be tuned keep their message; simulations
/// that diverge are recorded as such. Throws InputError for an invalid design.
std::unique_ptr<ReportData> computeReportData(const ReportSource& source, const ReportOptions& options);

/// The landscape grid shown in reports (γ from −0.9 to 0.9, α from 0.3 to 1.5).
LandscapeGridSpec reportLandscapeGrid();

}  // namespace resetlab::ui
