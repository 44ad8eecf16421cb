// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file report_types.hpp
/// What a report is made of, what it is asked for and what it wrote: its blocks, the options,
/// the output format and the result, shared by the report's parts and its callers (the command
/// line, the window's export).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <QDateTime>
#include <QImage>
#include <QString>

#include "resetlab/design/tuning_settings.hpp"

class QCustomPlot;

namespace resetlab::ui {

/// One block of a report's flow: rich text, a plot to build, an image, or a page break.
struct ReportBlock {
  enum class Kind { Text, Figure, Image, PageBreak };
  Kind kind = Kind::Text;
  QString html;        ///< Text: the rich text; Figure / Image: the caption (rich text)
  std::function<void(QCustomPlot&)> build;  ///< Figure: fills the plot
  double aspect = 0.6;  ///< Figure: plot height / width
  double widthFraction = 1.0;  ///< Figure / Image: share of the text width
  QImage image;         ///< Image
  QString fileStem;     ///< Figure / Image: file name (without .png) in a folder report
  bool keepWithNext = false;  ///< a heading: never the last block of a page
};

struct ReportOptions {
  bool paper = false;             ///< append the reproduction of the paper's figures and Table 1
  bool landscape = true;          ///< include the design landscape (phase margin, RMS error over γ, α)
  double pngScale = 2.0;          ///< PNG pixels per PDF unit (1/96 in): 2 gives 192 dpi
  std::optional<QDateTime> date;  ///< the report date (default: SOURCE_DATE_EPOCH if set, else now)
  /// Run the automatic tuner with these settings and add its section; without them it runs only
  /// for a design that keeps a `tuning` object, with that object's settings.
  std::optional<TuningSettings> tuning;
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

}  // namespace resetlab::ui
