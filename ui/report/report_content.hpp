// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file report_content.hpp
/// What a report says, as a flat list of blocks (headings, rich text, figures, images) that the
/// page layout flows onto pages. Every number in the text is taken from the report's data.
#include <functional>
#include <vector>

#include <QImage>
#include <QString>

#include "figures/paper_figures.hpp"
#include "report/report_data.hpp"

class QCustomPlot;

namespace resetlab::ui {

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

/// The blocks of the report: the summary (title, provenance, parameters, metrics, stability),
/// every window figure (FigureKind), the design landscapes and, if `paper` is not null, the
/// reproduction of the paper's figures, Table 1 and the list of its claims.
std::vector<ReportBlock> reportBlocks(const ReportData& data, const std::vector<PaperFigure>* paper);

}  // namespace resetlab::ui
