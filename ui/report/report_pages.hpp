// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file report_pages.hpp
/// Flows report blocks onto A4 pages and paints them: rich text with QTextDocument, plots with
/// QCustomPlot::toPainter (vector output on a PDF page), images scaled to the text width. Page
/// coordinates are 1/96 inch, so point-sized fonts read the same in the PDF and in PNG renders.
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include <QImage>
#include <QString>

#include "figures/qcustomplot_include.hpp"
#include "report/report_types.hpp"

class QIODevice;
class QTextDocument;
class QPaintDevice;

namespace resetlab::ui {

/// A4 portrait in 1/96 inch with the report's margins.
struct PageGeometry {
  double width = 210.0 / 25.4 * 96.0;
  double height = 297.0 / 25.4 * 96.0;
  double left = 58.0, right = 58.0, top = 50.0, bottom = 62.0;
  double contentWidth() const { return width - left - right; }
  double contentBottom() const { return height - bottom; }
};

/// The measured size of one block.
struct BlockLayout {
  std::unique_ptr<QTextDocument> text;  ///< the text or caption, laid out at its width
  double boxWidth = 0.0;                ///< plot or image width (0 for text)
  double boxHeight = 0.0;               ///< plot or image height
  double height = 0.0;                  ///< everything, with the gap under the box
};

struct PlacedBlock {
  std::size_t index = 0;  ///< into the blocks
  double y = 0.0;         ///< top, page coordinates
};
using Page = std::vector<PlacedBlock>;

/// Lays out every block for `device` (its resolution sets the font metrics).
std::vector<BlockLayout> layoutBlocks(const std::vector<ReportBlock>& blocks, const PageGeometry& g, QPaintDevice* device);
/// Flows the blocks onto pages (page breaks, headings kept with what follows).
std::vector<Page> paginate(const std::vector<ReportBlock>& blocks, const std::vector<BlockLayout>& layout,
                           const PageGeometry& g);

/// Called for every figure and image as it is painted, with the plot still built (to export it).
using BlockPainted = std::function<void(const ReportBlock& block, const BlockLayout& layout, QCustomPlot* plot)>;

/// Paints one page (white background, blocks, footer "left text … page n of m"). `plot` is reused
/// for every figure.
void paintPage(QCPPainter& painter, const std::vector<ReportBlock>& blocks, std::vector<BlockLayout>& layout,
               const Page& page, const PageGeometry& g, int pageNumber, int pageCount, const QString& footer,
               QCustomPlot& plot, const BlockPainted& painted = {});

/// Writes through writeFileAtomically (atomic_file.hpp); InputError naming the file and the reason
/// if that fails.
void writeFileOrThrow(const std::filesystem::path& path, const std::function<bool(QIODevice&)>& write);
/// Writes the blocks as an A4 PDF (vector plots, "footer … page n of m") to `path` atomically;
/// `painted` sees every figure and image. Returns the page count; throws as writeFileOrThrow.
int writeBlocksPdf(const std::vector<ReportBlock>& blocks, const QString& title, const QString& footer,
                   const std::filesystem::path& path, QCustomPlot& plot, const BlockPainted& painted = {});
/// The plot rendered to an image of `width` × `height` units at `scale` pixels per unit.
QImage renderPlotImage(QCustomPlot& plot, int width, int height, double scale);

}  // namespace resetlab::ui
