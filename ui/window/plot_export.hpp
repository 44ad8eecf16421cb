// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file plot_export.hpp
/// Saves a plot to PNG, PDF or SVG (chosen by the file suffix). The file is rendered in memory
/// and written atomically (QSaveFile: a temporary file renamed over the target), so a failed
/// export never leaves half a file, and every failure is reported.
#include <QString>

class QCustomPlot;

namespace resetlab::ui {

enum class ExportFormat { Png, Pdf, Svg };

/// The format named by the suffix of `path` (case-insensitive: .png, .pdf, .svg); false if none.
bool exportFormatOf(const QString& path, ExportFormat* format);

/// Renders `plot` at `width` × `height` (device pixels for PNG at `scale`, points for PDF and
/// SVG; 0 = the widget's size) and writes it to `path`. Returns false with `error` set (the path
/// and the reason) if the format is unknown, rendering fails or the file cannot be written.
bool exportPlot(QCustomPlot& plot, const QString& path, QString* error, int width = 0, int height = 0,
                double scale = 2.0);

}  // namespace resetlab::ui
