// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file paper_figures.hpp
/// Every data figure of "No More Differentiator in PID" regenerated from ResetLab's own
/// computations, and its Table 1. Each figure carries a caption that names the paper's figure,
/// states the paper's claim and states what ResetLab computes, with the numbers computed here —
/// agreeing or not. The design-dependent figures (7, 9, 10, 12, 13 and Table 1) use the design's
/// controllers named "pid", "reset_a" and "reset_b"; Figs. 2–6 are properties of the reset
/// elements and use the design's corner frequencies where the paper ties them to a controller.
#include <vector>

#include <QString>

#include "figures/figure_data.hpp"
#include "figures/paper_figure.hpp"

namespace resetlab::ui {

/// The figures in the paper's order (Figs. 2, 3, 4, 5a, 5b, 6a, 6b, 7a, 7b, 8b, 9a, 9b, 10a, 10b,
/// 12a, 12b, 13a, 13b). `data` (study, tracking, noise and identification of the design's
/// controllers) must outlive the returned builders.
std::vector<PaperFigure> paperFigures(const FigureData& data);

/// One row of the paper's Table 1 next to ResetLab's values (NaN where not available).
struct PaperTableRow {
  QString quantity;    ///< "Max. steady-state error [nm]"
  QString controller;  ///< "PID", "Controller A", "Controller B"
  double paper = 0.0;
  double resetlab = 0.0;
  int decimals = 1;  ///< decimals shown; a negative value −n means n significant digits, scientific
};
/// Table 1 (max steady-state error, RMS tracking error) and the gains the paper's text gives (Kp).
std::vector<PaperTableRow> paperTable1(const FigureData& data);
/// The claims of Table 1 and of the text around it (RMS reductions, the 34 % vs 44 % erratum).
std::vector<PaperClaim> paperTableClaims(const FigureData& data);

/// The paper's figures that hold no data and are not regenerated, with the reason.
QString paperFiguresNotRegenerated();

}  // namespace resetlab::ui
