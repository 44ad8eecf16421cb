// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file stage_description.hpp
/// The stage of a study in words, as the command line, the window and the report state it: the
/// model or the measured data with the delay, and for data the fitted model the time domain
/// simulates with its worst error over the fit band (DESIGN §3.12).
#include <string>
#include <vector>

#include "resetlab/study/study.hpp"

namespace resetlab {

/// "mass-spring-damper m = 1.759 kg, c = 24.52 N·s/m, k = 2.137e+05 N/m (resonance 55.5 Hz, ζ = 0.020)"
std::string describeModel(const MassSpringDamper& model);

/// One line per fact, plain text (format.hpp numbers):
///   - what the frequency analysis designs on (the model, or the data's file, points and range),
///     with the delay;
///   - for data: the fitted model the time domain simulates, its delay and worst errors over the
///     fit band, or why there is none.
std::vector<std::string> describeStage(const StudyResult& study);

/// Which model ran the time domain (DESIGN §3.17), one line: "Time domain: on the full-order
/// model (vector fit, order 4, the lowest meeting 0.5 dB / 3.3° over the band), delay 0.1 ms;
/// worst error over 75–400 Hz: … dB at … Hz, …° at … Hz; over all the data: …", or on the
/// mass-spring-damper, or the design's own model, or "Time domain: none, <why>".
std::string describeTimeDomainModel(const StudyResult& study);

/// "a delay of 0.1 ms, realised in the sampled loop as 2 whole samples plus a first-order
/// fractional-delay interpolation of 0 samples" (empty for no delay): how the sampled loop at
/// f_s realises the delay τ (DESIGN §3.12).
std::string describeDelayRealisation(double delay, double samplingHz);

/// True if the stage is exactly the default stand-in of the paper's stage, without delay.
bool isDefaultStage(const PlantSpec& plant);

}  // namespace resetlab
