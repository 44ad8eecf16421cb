// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file loop.hpp
/// Open- and closed-loop responses of a controller on a plant, from the describing function
/// (continuous time, as in the paper): L_n(jω) = C_n(jω)·P(jnω), S = 1/(1+L₁), T = L₁/(1+L₁).
#include <string>

#include "resetlab/reset/controller.hpp"
#include "resetlab/plant/plant_response.hpp"

namespace resetlab {

enum class ResponseKind { Controller, Loop, Sensitivity, Complementary };
/// "controller" | "loop" | "sensitivity" | "complementary"
const char* toString(ResponseKind k);
/// Parses the names above; throws InputError otherwise.
ResponseKind parseResponseKind(const std::string& name);

/// The response of the kind at ω (rad/s) on the stage P (a model or measured data, with its
/// delay). Orders above 1 are defined for Controller and Loop only (throws InputError otherwise);
/// throws DesignError where a measured stage has no data (at nω for order n).
Complex response(ResponseKind kind, const Controller& c, const PlantResponse& plant, double omega,
                 int order = 1);

}  // namespace resetlab
