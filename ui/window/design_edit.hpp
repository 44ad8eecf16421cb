// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file design_edit.hpp
/// The parameters the window edits, and how one edit changes a design. Plain functions on
/// resetlab::Design so the undo commands and the tests share them. A controller's parameters are
/// those its structure's descriptors name (structure.hpp), edited by key; besides them the window
/// edits a controller's structure and shaping filter, and the design's stage and scenario.
/// Frequencies in Hz as in the design file, angles in degrees.
#include <string>

#include "resetlab/design/design.hpp"
#include "resetlab/plant/frf_fit.hpp"

namespace resetlab::ui {

/// One editable parameter: a key of a controller (its structure's parameter keys, or kStructure,
/// kShapingFilter, kShapingCornerHz) or, with an empty controller, one of the design's (kMass …).
struct ParameterKey {
  std::string key;
  std::string controller;

  bool operator==(const ParameterKey&) const = default;
};

/// A controller's structure: the value is a structure's kind ("cglp"; withStructure).
inline const std::string kStructure = "kind";
/// 1: a shaping filter C_s in R's trigger (shapingLead at f_c/2), 0: none.
inline const std::string kShapingFilter = "shaping_filter";
/// The corner of the window's shaping filter, Hz (replaces C_s by shapingLead).
inline const std::string kShapingCornerHz = "shaping_corner_hz";
/// R's reset law (DESIGN §3.18): the law by its name ("zero crossing", "band", "dwell", "band and
/// dwell"; choosing one sets the values it needs to 5 nm and 0.5 ms where they are 0 and the others
/// to 0), the band δ in nm of the trigger signal (m × 1e9), and the dwell Δ in ms.
inline const std::string kResetLaw = "reset_law";
inline const std::string kResetBandNm = "reset_law.band_nm";
inline const std::string kResetDwellMs = "reset_law.dwell_ms";
/// The design's own parameters: the stage's m (kg), c (N·s/m), k (N/m) and delay τ (ms), and the
/// scenario's rest after the last move (s).
inline const std::string kMass = "plant.mass_kg";
inline const std::string kDamping = "plant.damping_ns_per_m";
inline const std::string kStiffness = "plant.stiffness_n_per_m";
inline const std::string kDelayMs = "plant.delay_ms";
inline const std::string kSettleTime = "scenario.trajectory.settle_s";
/// The order of a measured stage's full-order model (DESIGN §3.17): 1–30, or 0 for "auto" (the
/// lowest meeting plant.model_error_db in the crossover band).
inline const std::string kModelOrder = "plant.model_order";
/// The rig (DESIGN §3.17; 0 is off): the sensor resolution (nm), the force limit (N), the DAC's
/// bits and the computation delay (whole samples).
inline const std::string kSensorResolutionNm = "scenario.sensor.resolution_nm";
inline const std::string kForceLimit = "scenario.actuator.force_limit_n";
inline const std::string kDacBits = "scenario.actuator.dac_bits";
inline const std::string kComputationDelay = "scenario.computation_delay_samples";

/// True for the parameters of the whole design rather than of one controller.
bool isDesignParameter(const std::string& key);

/// True if `key` is a parameter the window edits of `c`: an editable parameter of its structure,
/// its structure itself (for a structure the window chooses), or its shaping filter (for a
/// structure with a reset element).
bool appliesTo(const std::string& key, const ControllerSpec& c);

/// The current value of a parameter in `design` (kShapingFilter as 1/0, kShapingCornerHz as NaN for
/// a filter without a zero). Throws InputError if the controller or the parameter does not exist.
ParameterValue parameterValue(const Design& design, const ParameterKey& key);

/// Sets a parameter, then lets the structure make the spec consistent (Structure::edited). The
/// design is not validated here (the study does that and reports it). Throws InputError if the
/// controller does not exist, the parameter does not apply to it or the value is of the wrong
/// type (a choice it does not have, "auto" where it is not allowed).
void applyEdit(Design& design, const ParameterKey& key, const ParameterValue& value);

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
