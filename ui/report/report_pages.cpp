// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/report_pages.hpp"

#include <cmath>

#include <QAbstractTextDocumentLayout>
#include <QFontMetricsF>
#include <QPaintDevice>
#include <QPageSize>
#include <QPdfWriter>
#include <QTextDocument>

#include "figures/atomic_file.hpp"
#include "resetlab/base/errors.hpp"

namespace resetlab::ui {

namespace {

constexpr double kBlockGap = 7.0;     // between blocks
constexpr double kCaptionGap = 2.0;   // between a plot or image and its caption

QFont baseFont() {
  QFont f(QStringLiteral("DejaVu Sans"));
  f.setPointSizeF(8.5);
  // No ligatures (Latin text needs no shaping), so the PDF's text reads "fi", not "ﬁ", when it is
  // searched or extracted.
  f.setStyleStrategy(QFont::PreferNoShaping);
  return f;
}

}  // namespace

std::vector<BlockLayout> layoutBlocks(const std::vector<ReportBlock>& blocks, const PageGeometry& g, QPaintDevice* device) {
  std::vector<BlockLayout> out(blocks.size());
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const ReportBlock& b = blocks[i];
    BlockLayout& l = out[i];
    if (b.kind == ReportBlock::Kind::PageBreak) continue;
    double textWidth = g.contentWidth();
    if (b.kind == ReportBlock::Kind::Figure) {
      l.boxWidth = std::floor(g.contentWidth() * b.widthFraction);
      l.boxHeight = std::floor(l.boxWidth * b.aspect);
      textWidth = l.boxWidth;
    } else if (b.kind == ReportBlock::Kind::Image && !b.image.isNull()) {
      l.boxWidth = std::floor(g.contentWidth() * b.widthFraction);
      l.boxHeight = std::floor(l.boxWidth * b.image.height() / std::max(1, b.image.width()));
      textWidth = l.boxWidth;
    }
    l.text = std::make_unique<QTextDocument>();
    l.text->documentLayout()->setPaintDevice(device);
    l.text->setDefaultFont(baseFont());
    l.text->setDocumentMargin(0.0);
    l.text->setHtml(b.html);
    l.text->setTextWidth(textWidth);
    const double textHeight = b.html.isEmpty() ? 0.0 : l.text->size().height();
    l.height = l.boxHeight + (l.boxHeight > 0.0 ? kCaptionGap : 0.0) + textHeight + kBlockGap;
  }
  return out;
}

std::vector<Page> paginate(const std::vector<ReportBlock>& blocks, const std::vector<BlockLayout>& layout, const PageGeometry& g) {
  std::vector<Page> pages(1);
  double y = g.top;
  auto newPage = [&] {
    if (!pages.back().empty()) pages.emplace_back();
    y = g.top;
  };
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (blocks[i].kind == ReportBlock::Kind::PageBreak) {
      newPage();
      continue;
    }
    double needed = layout[i].height;
    // A heading stays with the block after it.
    if (blocks[i].keepWithNext && i + 1 < blocks.size() && blocks[i + 1].kind != ReportBlock::Kind::PageBreak)
      needed += layout[i + 1].height;
    if (y + needed > g.contentBottom() && !pages.back().empty()) newPage();
    pages.back().push_back({i, y});
    y += layout[i].height;
  }
  if (pages.size() > 1 && pages.back().empty()) pages.pop_back();
  return pages;
}

QImage renderPlotImage(QCustomPlot& plot, int width, int height, double scale) {
  QImage image(static_cast<int>(std::lround(width * scale)), static_cast<int>(std::lround(height * scale)),
               QImage::Format_ARGB32_Premultiplied);
  image.setDotsPerMeterX(3780);  // 96 dpi: the unit of the layout
  image.setDotsPerMeterY(3780);
  image.fill(Qt::white);
  QCPPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setRenderHint(QPainter::TextAntialiasing);
  painter.scale(scale, scale);
  plot.toPainter(&painter, width, height);
  painter.end();
  return image;
}

void paintPage(QCPPainter& painter, const std::vector<ReportBlock>& blocks, std::vector<BlockLayout>& layout, const Page& page,
               const PageGeometry& g, int pageNumber, int pageCount, const QString& footer, QCustomPlot& plot,
               const BlockPainted& painted) {
  painter.fillRect(QRectF(0.0, 0.0, g.width, g.height), Qt::white);
  for (const PlacedBlock& placed : page) {
    const ReportBlock& b = blocks[placed.index];
    BlockLayout& l = layout[placed.index];
    double y = placed.y;
    const double x = g.left + (g.contentWidth() - (l.boxWidth > 0.0 ? l.boxWidth : g.contentWidth())) / 2.0;
    if (b.kind == ReportBlock::Kind::Figure && b.build) {
      b.build(plot);
      painter.save();
      painter.translate(x, y);
      plot.toPainter(&painter, static_cast<int>(l.boxWidth), static_cast<int>(l.boxHeight));
      painter.restore();
      painter.save();
      painter.setPen(QPen(QColor(200, 200, 200), 0.6));
      painter.setBrush(Qt::NoBrush);
      painter.drawRect(QRectF(x, y, l.boxWidth, l.boxHeight));
      painter.restore();
      if (painted) painted(b, l, &plot);
      y += l.boxHeight + kCaptionGap;
    } else if (b.kind == ReportBlock::Kind::Image && !b.image.isNull()) {
      painter.save();
      painter.setRenderHint(QPainter::SmoothPixmapTransform);
      painter.drawImage(QRectF(x, y, l.boxWidth, l.boxHeight), b.image);
      painter.setPen(QPen(QColor(200, 200, 200), 0.6));
      painter.drawRect(QRectF(x, y, l.boxWidth, l.boxHeight));
      painter.restore();
      if (painted) painted(b, l, nullptr);
      y += l.boxHeight + kCaptionGap;
    }
    if (l.text && !b.html.isEmpty()) {
      painter.save();
      painter.translate(x, y);
      l.text->drawContents(&painter);
      painter.restore();
    }
  }
  // Footer: a rule, the report's identity on the left, the page number on the right.
  painter.save();
  const double fy = g.height - g.bottom + 18.0;
  painter.setPen(QPen(QColor(190, 190, 190), 0.6));
  painter.drawLine(QPointF(g.left, fy), QPointF(g.width - g.right, fy));
  QFont f = baseFont();
  f.setPointSizeF(7.0);
  painter.setFont(f);
  painter.setPen(QColor(110, 110, 110));
  const QRectF area(g.left, fy + 3.0, g.contentWidth(), 14.0);
  const QFontMetricsF metrics(f, painter.device());
  painter.drawText(area, Qt::AlignLeft | Qt::AlignTop, metrics.elidedText(footer, Qt::ElideMiddle, g.contentWidth() - 90.0));
  painter.drawText(area, Qt::AlignRight | Qt::AlignTop,
                   QStringLiteral("page %1 of %2").arg(QString::number(pageNumber), QString::number(pageCount)));
  painter.restore();
}

void writeFileOrThrow(const std::filesystem::path& path, const std::function<bool(QIODevice&)>& write) {
  const QString why = writeFileAtomically(QString::fromStdString(path.string()), write);
  if (!why.isEmpty()) throw InputError("cannot write " + path.string() + ": " + why.toStdString());
}

int writeBlocksPdf(const std::vector<ReportBlock>& blocks, const QString& title, const QString& footer,
                   const std::filesystem::path& path, QCustomPlot& plot, const BlockPainted& painted) {
  const PageGeometry g;
  int pageCount = 0;
  writeFileOrThrow(path, [&](QIODevice& file) {
    QPdfWriter writer(&file);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    writer.setResolution(96);
    writer.setTitle(title);
    writer.setCreator(QStringLiteral("ResetLab " RESETLAB_VERSION));
    std::vector<BlockLayout> layout = layoutBlocks(blocks, g, &writer);
    const std::vector<Page> pages = paginate(blocks, layout, g);
    pageCount = static_cast<int>(pages.size());
    QCPPainter painter;
    if (!painter.begin(&writer)) return false;
    painter.setMode(QCPPainter::pmVectorized);
    painter.setMode(QCPPainter::pmNoCaching);
    for (std::size_t i = 0; i < pages.size(); ++i) {
      if (i > 0) writer.newPage();
      paintPage(painter, blocks, layout, pages[i], g, static_cast<int>(i) + 1, pageCount, footer, plot, painted);
    }
    return painter.end();
  });
  return pageCount;
}

}  // namespace resetlab::ui
