// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file report.hpp
/// The headless report: a multi-page PDF (vector plots, page numbers), a PNG of its summary page,
/// or a folder with one PNG per figure and report.pdf. It draws with the same figure builders as
/// the window (figures.hpp) and, with `paper`, appends every figure and Table 1 of the paper
/// (paper_figures.hpp). Needs a QApplication (QCustomPlot is a widget); on a machine without a
/// display run it on the offscreen platform (QT_QPA_PLATFORM=offscreen).
///
/// Files are written atomically (a temporary file in the same folder, then renamed), so an
/// interrupted run never leaves a half-written report.
#include <filesystem>
#include <string>

#include "report/report_types.hpp"
#include "resetlab/design/design_io.hpp"

namespace resetlab::ui {

/// Computes the design through the study pipeline (tuning, analysis, simulations,
/// identification, landscape) and writes the report to `out` in the format reportFormatFor(out)
/// names; a Directory is created if missing.
/// Throws InputError if the output cannot be written (missing parent folder, permissions).
ReportResult writeReport(const DesignSource& source, const std::filesystem::path& out,
                         const ReportOptions& options = {});


}  // namespace resetlab::ui
