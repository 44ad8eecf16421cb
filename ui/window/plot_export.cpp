// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/plot_export.hpp"

#include <QBuffer>
#include <QFileInfo>
#include <QPageSize>
#include <QPdfWriter>
#include <QSvgGenerator>

#include "figures/atomic_file.hpp"
#include "figures/qcustomplot_include.hpp"

namespace resetlab::ui {

namespace {

// Draws the plot as vectors onto an open painter device.
bool paintVector(QCustomPlot& plot, QPaintDevice* device, int width, int height) {
  QCPPainter painter;
  if (!painter.begin(device)) return false;
  painter.setMode(QCPPainter::pmVectorized);
  painter.setMode(QCPPainter::pmNoCaching);
  plot.toPainter(&painter, width, height);
  return painter.end();
}

bool render(QCustomPlot& plot, ExportFormat format, int width, int height, double scale, QByteArray* out) {
  QBuffer buffer(out);
  buffer.open(QIODevice::WriteOnly);
  switch (format) {
    case ExportFormat::Png: {
      const QPixmap pixmap = plot.toPixmap(width, height, scale);
      return !pixmap.isNull() && pixmap.save(&buffer, "PNG");
    }
    case ExportFormat::Pdf: {
      QPdfWriter writer(&buffer);
      writer.setResolution(72);  // one device pixel = one point
      writer.setPageSize(QPageSize(QSizeF(width, height), QPageSize::Point, QString(), QPageSize::ExactMatch));
      writer.setPageMargins(QMarginsF(0, 0, 0, 0));
      writer.setCreator(QStringLiteral("ResetLab"));
      return paintVector(plot, &writer, width, height);
    }
    case ExportFormat::Svg: {
      QSvgGenerator generator;
      generator.setOutputDevice(&buffer);
      generator.setSize(QSize(width, height));
      generator.setViewBox(QRect(0, 0, width, height));
      generator.setTitle(QStringLiteral("ResetLab figure"));
      return paintVector(plot, &generator, width, height);
    }
  }
  return false;
}

}  // namespace

bool exportFormatOf(const QString& path, ExportFormat* format) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix == QStringLiteral("png")) *format = ExportFormat::Png;
  else if (suffix == QStringLiteral("pdf")) *format = ExportFormat::Pdf;
  else if (suffix == QStringLiteral("svg")) *format = ExportFormat::Svg;
  else return false;
  return true;
}

bool exportPlot(QCustomPlot& plot, const QString& path, QString* error, int width, int height, double scale) {
  const auto fail = [&](const QString& why) {
    if (error) *error = QObject::tr("Could not export the figure to %1: %2").arg(path, why);
    return false;
  };
  ExportFormat format{};
  if (!exportFormatOf(path, &format)) return fail(QObject::tr("the file name must end in .png, .pdf or .svg"));
  if (width <= 0 || height <= 0) {
    width = plot.width();
    height = plot.height();
  }
  if (width <= 0 || height <= 0) return fail(QObject::tr("the plot has no size"));
  QByteArray bytes;
  if (!render(plot, format, width, height, scale, &bytes) || bytes.isEmpty())
    return fail(QObject::tr("rendering failed"));
  const QString why = writeFileAtomically(path, [&bytes](QIODevice& file) { return file.write(bytes) == bytes.size(); });
  return why.isEmpty() || fail(why);
}

}  // namespace resetlab::ui
