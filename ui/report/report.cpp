// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/report.hpp"

#include <cctype>
#include <cmath>
#include <functional>

#include <QApplication>
#include <QBuffer>
#include <QDir>

#include "figures/atomic_file.hpp"
#include "figures/paper_figures.hpp"
#include "report/report_content.hpp"
#include "report/report_data.hpp"
#include "report/report_pages.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"

namespace resetlab::ui {

namespace fs = std::filesystem;

namespace {

void saveImage(const QImage& image, const fs::path& path) {
  // Quality 60: zlib level 3, several times faster than the default for a few percent more bytes.
  writeFileOrThrow(path, [&image](QIODevice& file) { return image.save(&file, "PNG", 60); });
}

void saveImagesInParallel(const std::vector<std::pair<QImage, fs::path>>& images) {
  parallelFor(images.size(), [&](std::size_t i) { saveImage(images[i].first, images[i].second); });
}

QString footerText(const ReportData& data) {
  return QStringLiteral("ResetLab %1 · %2 · design SHA-256 %3…")
      .arg(QStringLiteral(RESETLAB_VERSION), QString::fromStdString(data.study->design.name).left(60),
           QString::fromStdString(data.digest.substr(0, 12)));
}

QString reportTitle(const ReportData& data) {
  return QStringLiteral("ResetLab report: %1").arg(QString::fromStdString(data.study->design.name));
}

QImage renderFirstPage(const std::vector<ReportBlock>& blocks, const ReportData& data, QCustomPlot& plot, double scale) {
  const PageGeometry g;
  QImage image(static_cast<int>(std::lround(g.width * scale)), static_cast<int>(std::lround(g.height * scale)),
               QImage::Format_ARGB32_Premultiplied);
  image.setDotsPerMeterX(3780);
  image.setDotsPerMeterY(3780);
  image.fill(Qt::white);
  std::vector<BlockLayout> layout = layoutBlocks(blocks, g, &image);
  const std::vector<Page> pages = paginate(blocks, layout, g);
  QCPPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setRenderHint(QPainter::TextAntialiasing);
  painter.setRenderHint(QPainter::SmoothPixmapTransform);
  painter.scale(scale, scale);
  paintPage(painter, blocks, layout, pages.front(), g, 1, static_cast<int>(pages.size()), footerText(data), plot);
  painter.end();
  return image;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

ReportFormat reportFormatFor(const fs::path& out) {
  const std::string ext = lower(out.extension().string());
  if (ext == ".pdf") return ReportFormat::Pdf;
  if (ext == ".png") return ReportFormat::Png;
  return ReportFormat::Directory;
}

ReportResult writeReport(const DesignSource& source, const fs::path& out, const ReportOptions& options) {
  if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
    throw std::logic_error("writeReport needs a QApplication (QCustomPlot is a widget)");
  const ReportOptions opts = checkReportOutput(out, options);
  return renderReport(*computeReportData(source, opts), out);
}

ReportOptions checkReportOutput(const fs::path& out, const ReportOptions& options) {
  if (out.empty()) throw InputError("the report output path is empty");
  const ReportFormat format = reportFormatFor(out);
  std::error_code ec;
  if (format == ReportFormat::Directory) {
    if (fs::exists(out, ec) && !fs::is_directory(out, ec))
      throw InputError("cannot write the report to " + out.string() + ": it exists and is not a folder (use .pdf or .png "
                       "for a single file)");
  } else {
    const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
    if (!fs::is_directory(parent, ec))
      throw InputError("cannot write " + out.string() + ": the folder " + parent.string() + " does not exist");
  }

  ReportOptions opts = options;
  if (format == ReportFormat::Png) opts.landscape = false;  // the summary page does not show it
  return opts;
}

ReportResult renderReport(const ReportData& data, const fs::path& out) {
  if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
    throw std::logic_error("renderReport needs a QApplication (QCustomPlot is a widget)");
  if (data.cancelled) throw std::logic_error("renderReport was given the data of a cancelled computation");
  const ReportFormat format = reportFormatFor(out);
  const ReportOptions& opts = data.options;
  std::error_code ec;
  std::vector<PaperFigure> paper;
  if (opts.paper && format != ReportFormat::Png) paper = paperFigures(data.figures);
  const std::vector<ReportBlock> blocks = reportBlocks(data, paper.empty() ? nullptr : &paper);

  ReportResult result;
  for (const ControllerResult& c : data.study->controllers) {
    if (!c.ok()) {
      result.allControllersComputed = false;
      result.warnings.push_back(c.spec.name + ": " + *c.error);
    } else if (c.timeDomainError) {
      result.warnings.push_back(*c.timeDomainError);
    }
  }
  if (data.study->landscapeError) result.warnings.push_back("design landscape: " + *data.study->landscapeError);
  for (const LandscapeImage& img : data.landscapeImages)
    if (img.image.isNull()) result.warnings.push_back(img.title.toStdString() + ": " + img.error.toStdString());
  for (const ReportBlock& b : blocks)
    if (b.kind == ReportBlock::Kind::Figure || b.kind == ReportBlock::Kind::Image) ++result.figures;

  QCustomPlot plot;
  plot.setAntialiasedElements(QCP::aeAll);
  plot.resize(800, 600);
  switch (format) {
    case ReportFormat::Pdf:
      result.pages = writeBlocksPdf(blocks, reportTitle(data), footerText(data), out, plot, {});
      result.files.push_back(out);
      break;
    case ReportFormat::Png:
      saveImage(renderFirstPage(blocks, data, plot, opts.pngScale), out);
      result.files.push_back(out);
      break;
    case ReportFormat::Directory: {
      if (!fs::create_directories(out, ec) && ec)
        throw InputError("cannot create the folder " + out.string() + ": " + ec.message());
      // Plots are rendered as they are painted (the plot is reused); encoding runs afterwards in parallel.
      std::vector<std::pair<QImage, fs::path>> images;
      auto painted = [&](const ReportBlock& b, const BlockLayout& l, QCustomPlot* p) {
        if (b.fileStem.isEmpty()) return;
        const fs::path file = out / (b.fileStem.toStdString() + ".png");
        images.emplace_back(p ? renderPlotImage(*p, static_cast<int>(l.boxWidth), static_cast<int>(l.boxHeight), opts.pngScale)
                              : b.image,
                            file);
      };
      result.pages = writeBlocksPdf(blocks, reportTitle(data), footerText(data), out / "report.pdf", plot, painted);
      saveImagesInParallel(images);
      for (const auto& image : images) result.files.push_back(image.second);
      result.files.push_back(out / "report.pdf");
      break;
    }
  }
  return result;
}

}  // namespace resetlab::ui
