// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file figure_curves.hpp
/// The points the design figures draw for one controller: its responses on the figures' frequency
/// grids and its recorded runs in nm, each ready for a graph (CurvePoints, shared without a copy).
/// They are a function of the controller's tuning, the stage, f_s and the runs. The window
/// computes them on its worker thread and keeps those of every controller an edit leaves
/// unchanged; a FigureData without them has them computed when a figure asks (curvesOf).
#include <memory>

#include "figures/figure_data.hpp"
#include "figures/plot_style.hpp"

namespace resetlab::ui {

/// Points of the frequency grids: the open loop and S/T, and the reset lead (Fig. 6).
inline constexpr int kLoopGridPoints = 700;
inline constexpr int kLeadGridPoints = 600;

struct ControllerCurves {
  CurvePoints openLoopDb, openLoopDeg;          ///< L_DF(jω) = C_DF(jω)·P(jω): |L| and continuous ∠L
  CurvePoints sensitivityDb, complementaryDb;   ///< |S_DF| = |1/(1 + L_DF)|, |T_DF| = |L_DF/(1 + L_DF)|
  /// Fig. 6: the reset lead Σ_r·(1 + s/ω_d) as a DF (Reset PID), or the linear lead
  /// (s/ω_d + 1)/(s/ω_t + 1) (PID).
  CurvePoints leadDb, leadDeg;
  CurvePoints withoutResetDb, withoutResetDeg;  ///< the reset lead's network with γ = 1 (Reset PID only)
  CurvePoints thirdHarmonicDb;                  ///< |H₃| of the reset lead at ω (Reset PID only)
  CurvePoints referenceNm, trackingErrorNm;     ///< r and r − y of the tracking run (null without one)
  CurvePoints noiseErrorNm;                     ///< r − y of the noise run (null without one)
  double noisePeakNm = 0.0;                     ///< max |r − y| of the whole noise run
};

/// The curves of `controller` (which must be ok()); `tracking` and `noise` may be null.
std::shared_ptr<const ControllerCurves> computeCurves(const StudyResult& study, const ControllerResult& controller,
                                                      const SimulationResult* tracking, const SimulationResult* noise);
/// Its parts: the frequency responses (run curves left null), and the curves of each run.
ControllerCurves frequencyCurves(const StudyResult& study, const ControllerResult& controller);
void addTrackingCurves(ControllerCurves& curves, const SimulationResult& tracking);
void addNoiseCurves(ControllerCurves& curves, const SimulationResult& noise);

/// The recorded run of a controller, null if there is none or it holds no samples.
const SimulationResult* runOf(const RunsByController& runs, const std::string& name);

/// data.curves' entry for `controller`, or, without one, its curves computed now from data's runs.
std::shared_ptr<const ControllerCurves> curvesOf(const FigureData& data, const ControllerResult& controller);

}  // namespace resetlab::ui
