// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file design_edit.hpp
/// The parameters the window edits, and how one edit changes a design. Plain functions on
/// resetlab::Design so the undo commands and the tests share them. Frequencies in Hz as in the
/// design file, angles in degrees.
#include <string>

#include "resetlab/design/design.hpp"
#include "resetlab/plant/frf_fit.hpp"

namespace resetlab::ui {

/// One editable parameter. Controller parameters need the controller's name; stage parameters
/// ignore it.
enum class Parameter {
  Gamma,            ///< γ of a Reset PID (a fixed value; switches "auto" off)
  GammaAuto,        ///< γ solved for the phase margin (value ≠ 0) or fixed (value = 0)
  Alpha,            ///< α, corner correction of Σ_r = 1/(s/(αω_d) + 1)
  CrossoverHz,      ///< f_c
  PhaseMarginDeg,   ///< target phase margin
  IntegratorRatio,  ///< ω_c/ω_i
  DerivativeRatio,  ///< ω_c/ω_d (Reset PID)
  LowPassRatio,     ///< ω_l/ω_c
  GainRuleMatchHf,  ///< Kp rule: value ≠ 0 matches the PID's high-frequency gain, 0 sets |L(jω_c)| = 1
  Mass,             ///< stage m, kg
  Damping,          ///< stage c, N·s/m
  Stiffness,        ///< stage k, N/m
  DelayMs,          ///< stage delay τ, ms (the design file's delay_s × 1000)
  SettleTime,       ///< scenario: rest after the last move of the tracking reference, s
  // The structures of DESIGN §3.13.
  Structure,        ///< the controller's kind, static_cast<int>(ControllerKind) (withStructure)
  CglpPhaseDeg,     ///< CgLp: its DF phase at ω_c that γ "auto" is solved for
  ResetRatio,       ///< CgLp: ω_c/ω_r
  TamingRatio,      ///< CgLp: ω_t/ω_c of its lead
  PciWeight,        ///< PCI: p, the weight of the Clegg path
  PlacementAfter,   ///< Reset PID: value ≠ 0 puts Σ_r after Σ_nr, 0 before (eq. rpid1)
  ShapingFilter,    ///< value ≠ 0: a shaping filter C_s in R's trigger (shapingLead at f_c/2), 0: none
  ShapingCornerHz,  ///< the corner of the window's shaping filter (replaces C_s by shapingLead)
};

/// A parameter of one controller (or of the whole design, with an empty controller name).
struct ParameterKey {
  Parameter parameter = Parameter::Gamma;
  std::string controller;

  bool operator==(const ParameterKey&) const = default;
};

/// True for the parameters of the whole design rather than of one controller: the stage (Mass,
/// Damping, Stiffness, DelayMs) and the scenario (SettleTime).
bool isDesignParameter(Parameter p);

/// True if `p` is a parameter of `c`'s structure (the design's own parameters apply to none).
bool appliesTo(Parameter p, const ControllerSpec& c);

/// The current value of a parameter in `design` (γ "auto" reads as NaN for Gamma, and as 1/0 for
/// GammaAuto; a filter without a zero as NaN for ShapingCornerHz). Throws InputError if the controller does not exist.
double parameterValue(const Design& design, const ParameterKey& key);

/// Sets a parameter. The design is not validated here (the study does that and reports it).
/// Switching γ to "auto" forgets the fixed value; switching it off fixes γ to `solvedGamma`.
/// Throws InputError if the controller does not exist or the parameter does not apply to it.
void applyEdit(Design& design, const ParameterKey& key, double value, double solvedGamma = 0.0);

/// The undo-stack text of an edit, e.g. "Set γ of Reset PID A".
std::string editDescription(const Design& design, const ParameterKey& key);

/// A stable id for merging consecutive edits of the same control (≥ 1).
int mergeId(const Design& design, const ParameterKey& key);

/// The design with the measured FRF read from `file` as its stage: the frequency analysis on the
/// data, the time domain on a fitted model; no extra delay, the data's own fitted.
Design withMeasuredStage(const Design& design, std::shared_ptr<const MeasuredFrf> frf, const std::string& file);

/// The design analysed on its model (`measured` false) or on its measured FRF (true), keeping the
/// data either way so that the user can switch back. To the model: the mass-spring-damper fitted
/// to the data (`fit`, required) with its delay added to the design's. To the data: the delay the
/// data's fit does not explain stays (design delay − the fit's delay, ≥ 0). Throws InputError if
/// the design has no data, or no fit is given when one is needed.
Design withStageOn(const Design& design, bool measured, const MassSpringDamperFit* fit);

}  // namespace resetlab::ui
