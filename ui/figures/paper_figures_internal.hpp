// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file paper_figures_internal.hpp
/// The groups of paper figures (paper_figures.cpp puts them in order) and what they share.
#include <limits>
#include <vector>

#include <QColor>
#include <QString>

#include "figures/figure_data.hpp"
#include "figures/paper_figure.hpp"
#include "resetlab/study/paper_claims.hpp"

namespace resetlab::ui::paper {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// What the paper reports (the data of its Table 1 and §V.A), as printed there.
inline constexpr double kPaperRmsPid = 41.48;  ///< RMS tracking error, nm
inline constexpr double kPaperRmsA = 23.12;
inline constexpr double kPaperRmsB = 15.73;
inline constexpr double kPaperMaxPid = 40.0;   ///< max steady-state error, nm
inline constexpr double kPaperMaxA = 20.0;
inline constexpr double kPaperMaxB = 40.0;
inline constexpr double kPaperKpA = 9.24e5;    ///< Kp of Controller A
inline constexpr double kPaperKpB = 1.74e6;    ///< Kp of Controller B

/// Figs. 2–6: the reset elements and leads (need the design only for corner frequencies).
/// `claims` is paperClaims(*data.study).
std::vector<PaperFigure> theoryFigures(const FigureData& data, const PaperClaims& claims);
/// Figs. 7a/b and 8b: controllers of the design and the stage.
std::vector<PaperFigure> controllerFigures(const FigureData& data, const PaperClaims& claims);
/// Figs. 9, 10, 12, 13: the simulated experiments.
std::vector<PaperFigure> experimentFigures(const FigureData& data);

/// The controller named `name` if it was computed, else nullptr.
const ControllerResult* computed(const FigureData& data, const char* name);
/// Colours of the γ families of the theory figures (not the controllers' colours).
QColor familyColor(int index, int count);
/// A claim helper.
PaperClaim claim(const QString& figure, const QString& claim, const QString& computed, ClaimVerdict verdict);
/// Caption text from the paper's claim and ResetLab's result.
QString caption(const QString& paperSays, const QString& resetlabComputes);
/// `f` as a figure that cannot be regenerated: its caption and its one claim ("not available")
/// say why, and its plot shows the reason.
PaperFigure notAvailable(PaperFigure f, const QString& why);

}  // namespace resetlab::ui::paper
