// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file paper_controllers.hpp
/// The paper's two structures as a study tuned them: the series PID (eq. pid1, kind `pid`) and the
/// Reset PID (eq. rpid1, kind `reset_pid`), with their parameters in the form of controller.hpp, for
/// the figures and claims that reproduce the paper (they rebuild its networks from them).
/// Frequencies in rad/s.
#include <optional>

#include "resetlab/reset/controller.hpp"
#include "resetlab/study/study.hpp"

namespace resetlab {

/// The PID's parameters of a tuned controller of kind `pid`; empty for any other (or a failed) one.
std::optional<PidParameters> pidParametersOf(const ControllerResult& c);
/// The Reset PID's parameters of a tuned controller of kind `reset_pid`; empty otherwise.
std::optional<ResetPidParameters> resetPidParametersOf(const ControllerResult& c);

}  // namespace resetlab
