// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file figure_kind.hpp
/// The figures of the window and the report's figure section, by name (figures.hpp builds them).

namespace resetlab::ui {

enum class FigureKind {
  OpenLoopBode,    ///< DF open loop L(jω): magnitude and phase
  Sensitivity,     ///< S and T from the DF, with identified points
  Tracking,        ///< tracking error vs time, reference on a second axis
  Noise,           ///< steady-state error under measurement noise
  ResetElementDf,  ///< the reset element's DF vs its linear counterpart (paper Fig. 6)
  Stage,           ///< the stage: model, or measured points with the fitted model (DESIGN §3.12)
};

/// The figures of the window's plot grid and the report's figure section, in display order (the
/// stage has a tab and a report section of its own).
inline constexpr FigureKind kPlotGridFigures[] = {FigureKind::OpenLoopBode, FigureKind::Sensitivity, FigureKind::Tracking,
                                                 FigureKind::Noise, FigureKind::ResetElementDf};

}  // namespace resetlab::ui
