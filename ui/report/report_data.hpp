// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file report_data.hpp
/// Everything a report shows, computed once by the study pipeline (runStudy): tuning and
/// frequency analysis, the tracking and noise runs and the identification of every controller,
/// and the design landscape of the first Reset PID; plus the curve points and landscape images
/// the report draws from them. A caller that has a study already (the window's result on screen)
/// hands it over, and the report takes from it every part it can instead of computing it again.
/// Computing needs no display and may run on any thread; drawing the pages (report.hpp) runs on
/// the QApplication's thread.
#include <cstddef>
#include <functional>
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
#include "resetlab/study/landscape_cache.hpp"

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
  bool cancelled = false;  ///< stopped by ReportInputs::cancel: the data are incomplete, draw nothing
};

/// How far computeReportData is: `done` of `total` steps of its current `part`.
struct ReportProgress {
  enum class Part { Study, Identification, Landscape, Tuning };
  Part part = Part::Study;
  std::size_t done = 0;
  std::size_t total = 0;
};

/// What a caller may give computeReportData besides the design.
struct ReportInputs {
  /// A study of the pipeline computed before (the window's result on screen). Every part whose
  /// inputs are unchanged is taken from it (runStudy's `previous`): for the design it was
  /// computed for, the report shows that very study and computes only the parts it lacks.
  std::shared_ptr<const StudyResult> study;
  /// Landscapes computed before (the window's), looked up before one is swept.
  LandscapeCache* landscapeCache = nullptr;
  /// Checked between the parts and inside the long ones; once set, the data come back cancelled.
  const CancelFlag* cancel = nullptr;
  /// Called from the computation's threads, one call at a time.
  std::function<void(const ReportProgress&)> progress;
};

/// Computes the report's data. Controllers that cannot be tuned keep their message; simulations
/// that diverge are recorded as such. Throws InputError for an invalid design.
std::unique_ptr<ReportData> computeReportData(const DesignSource& source, const ReportOptions& options,
                                              const ReportInputs& inputs = {});

/// The tuner's run for the report: with options.tuning, else with the design's `tuning` object;
/// none when neither is given (the tuner does not run). `inputs` gives its cancel flag and
/// progress.
std::optional<ReportTuning> computeReportTuning(const Design& design, const ReportOptions& options,
                                                const ReportInputs& inputs = {});

/// The landscape grid shown in reports (γ from −0.9 to 0.9, α from 0.3 to 1.5).
LandscapeGridSpec reportLandscapeGrid();

/// The identification frequencies of `controller` whose run diverged.
std::size_t divergedIdentificationPoints(const ControllerResult& controller);

}  // namespace resetlab::ui
