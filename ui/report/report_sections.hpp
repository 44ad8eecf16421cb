// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file report_sections.hpp
/// The sections of the report, each appending its blocks (report_content.cpp puts them in order).
#include <vector>

#include "figures/paper_figures.hpp"
#include "report/report_data.hpp"

namespace resetlab::ui::sections {

/// Title, provenance, the plant, the parameter and metrics tables, the stability verdicts.
void summary(std::vector<ReportBlock>& out, const ReportData& data);
/// Every controller's structure: the Lur'e chain's block diagram as tuned, the structure's
/// parameters and each block's transfer function, A_ρ and the shaping filter.
void structures(std::vector<ReportBlock>& out, const ReportData& data, int& figureNumber);
/// The stage: model or measured FRF, the fitted model of the time domain, the delay, its figure.
void stage(std::vector<ReportBlock>& out, const ReportData& data, int& figureNumber);
/// Every window figure (FigureKind) with a caption of computed numbers.
void figures(std::vector<ReportBlock>& out, const ReportData& data, int& figureNumber);
/// Where the describing function holds: for each reset controller its pseudo-sensitivity, the
/// identified peaks and the resets counted per period, the bands where the count exceeds two, and
/// what that means for the paper's conclusions.
void harmonics(std::vector<ReportBlock>& out, const ReportData& data, int& figureNumber);
/// For each controller with a shaping filter whose design also holds it without the filter: the
/// resets per period, the identified |S| against the DF, the tracking and the precision of both,
/// and what the filter costs.
void shapedTrigger(std::vector<ReportBlock>& out, const ReportData& data, int& figureNumber);
/// For each controller with a reset law other than the zero crossing whose design also holds it
/// with the zero crossing: the resets per second under noise and per period of the
/// identification, the tracking and the precision of both, and the phase the band changes at the
/// crossover by its amplitude-dependent DF (DESIGN §3.18), saying where the law does not help.
void resetLaws(std::vector<ReportBlock>& out, const ReportData& data, int& figureNumber);
/// The automatic tuner's run (data.tuning): its settings, the tuned design against the starting
/// one, the constraints at the result and the Pareto front of tracking against precision.
void tuning(std::vector<ReportBlock>& out, const ReportData& data, int& figureNumber);
/// The design-landscape images.
void landscapes(std::vector<ReportBlock>& out, const ReportData& data, int& figureNumber);
/// The appendix: the discrete coefficients of each controller, as `resetlab export` writes them.
void exportedCoefficients(std::vector<ReportBlock>& out, const ReportData& data);
/// The reproduction of the paper: its figures, Table 1 and the list of claims.
void paper(std::vector<ReportBlock>& out, const ReportData& data, const std::vector<PaperFigure>& figures);

}  // namespace resetlab::ui::sections
