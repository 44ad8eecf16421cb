// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file report_html.hpp
/// Small helpers for the report's rich text (the subset of HTML that QTextDocument lays out).
#include <vector>

#include <QString>
#include <QStringList>

#include "report/report_types.hpp"

namespace resetlab::ui::html {

/// Plain text made safe for rich text.
inline QString esc(const QString& s) { return s.toHtmlEscaped(); }
inline QString esc(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }

/// A heading block: level 0 is the report title, 1 a section, 2 a subsection.
ReportBlock heading(const QString& text, int level);
/// A paragraph block (rich text as given).
ReportBlock paragraph(const QString& richText);
/// A table: the first row is the header; cells are rich text. `firstColumnWidth` in percent
/// (0: automatic).
QString table(const std::vector<QStringList>& rows, int firstColumnWidth = 0);
/// A table with every column's width given in percent.
QString table(const std::vector<QStringList>& rows, const std::vector<int>& widths);
/// A figure caption: "<b>Figure 3. Title.</b> body" (body is rich text).
QString caption(const QString& label, const QString& title, const QString& body);
/// A page break.
ReportBlock pageBreak();
/// Colour (hex) for a verdict-like word: green for good, red for bad, grey otherwise.
QString colored(const QString& text, const QString& hex);

}  // namespace resetlab::ui::html
