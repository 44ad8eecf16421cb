// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file report_content.hpp
/// What a report says, as a flat list of blocks (headings, rich text, figures, images) that the
/// page layout flows onto pages. Every number in the text is taken from the report's data.
#include <vector>

#include "figures/paper_figures.hpp"
#include "report/report_data.hpp"

namespace resetlab::ui {

/// The blocks of the report: the summary (title, provenance, parameters, metrics, stability),
/// every window figure (FigureKind), the design landscapes and, if `paper` is not null, the
/// reproduction of the paper's figures, Table 1 and the list of its claims.
std::vector<ReportBlock> reportBlocks(const ReportData& data, const std::vector<PaperFigure>* paper);

}  // namespace resetlab::ui
