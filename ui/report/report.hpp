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
#include <optional>
#include <string>
#include <vector>

#include <QDateTime>

#include "resetlab/design.hpp"

namespace resetlab::ui {

/// The design of a report and where it came from (printed as provenance).
struct ReportSource {
  Design design;
  std::string text;    ///< the design file's text; its SHA-256 identifies the design
  std::string origin;  ///< the file name, or "built-in paper design"
};

/// The built-in paper design (paperDesign(), with paperDesignJson() as its text).
ReportSource builtInReportSource();
/// Reads and parses a design file. Throws InputError (unreadable file, invalid design).
ReportSource reportSourceFromFile(const std::filesystem::path& path);

struct ReportOptions {
  bool paper = false;             ///< append the reproduction of the paper's figures and Table 1
  bool landscape = true;          ///< include the design landscape (phase margin, RMS error over γ, α)
  double pngScale = 2.0;          ///< PNG pixels per PDF unit (1/96 in): 2 gives 192 dpi
  std::optional<QDateTime> date;  ///< the report date (default: SOURCE_DATE_EPOCH if set, else now)
};

enum class ReportFormat { Pdf, Png, Directory };
/// .pdf → Pdf, .png → Png (case-insensitive), anything else → Directory.
ReportFormat reportFormatFor(const std::filesystem::path& out);

struct ReportResult {
  std::vector<std::filesystem::path> files;  ///< every file written
  int pages = 0;                             ///< pages of the PDF (0 if none was written)
  int figures = 0;                           ///< plots and images in the report
  bool allControllersComputed = true;        ///< false if a controller could not be tuned
  std::vector<std::string> warnings;         ///< e.g. a controller that failed, a landscape not rendered
};

/// Computes the design (tuning, analysis, simulations, identification, landscape) and writes the
/// report to `out` in the format reportFormatFor(out) names; a Directory is created if missing.
/// Throws InputError if the output cannot be written (missing parent folder, permissions).
ReportResult writeReport(const ReportSource& source, const std::filesystem::path& out,
                         const ReportOptions& options = {});

/// SHA-256 of a text as 64 lowercase hex digits.
std::string sha256Hex(const std::string& text);

}  // namespace resetlab::ui
