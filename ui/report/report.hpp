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
///
/// A report is computed (report_data.hpp: the study, its curves and landscape images, the tuner's
/// run; no display needed, any thread) and then drawn and written (renderReport: the pages'
/// plots are widgets, so the QApplication's thread). writeReport does both; the window computes
/// off its UI thread and renders on it.
#include <filesystem>
#include <string>

#include "report/report_types.hpp"
#include "resetlab/design/design_io.hpp"

namespace resetlab::ui {

struct ReportData;

/// Computes the design through the study pipeline (tuning, analysis, simulations,
/// identification, landscape) and writes the report to `out` in the format reportFormatFor(out)
/// names; a Directory is created if missing.
/// Throws InputError if the output cannot be written (missing parent folder, permissions).
ReportResult writeReport(const DesignSource& source, const std::filesystem::path& out,
                         const ReportOptions& options = {});

/// Checks that a report can be written to `out` (its folder exists; a Directory is not a file)
/// and returns `options` as that format uses them (a PNG summary page shows no landscape).
/// Throws InputError naming what is wrong.
ReportOptions checkReportOutput(const std::filesystem::path& out, const ReportOptions& options);

/// Draws the report of `data` (computed with checkReportOutput's options for `out`) and writes it
/// to `out`. Needs a QApplication and its thread. Throws InputError if a file cannot be written;
/// the files already there are then left as they were.
ReportResult renderReport(const ReportData& data, const std::filesystem::path& out);


}  // namespace resetlab::ui
