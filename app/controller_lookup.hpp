// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Finding one tuned controller of a design by the name given on the command line.
#include <span>
#include <string>
#include <vector>

#include "resetlab/loop.hpp"
#include "resetlab/study.hpp"

namespace resetlab::app {

struct TunedController {
  StudyResult study;
  std::size_t index = 0;
  const ControllerResult& result() const { return study.controllers[index]; }
};

/// Tunes the design and returns the named controller. InputError if no controller has that name
/// (the message lists the names), DesignError if it cannot be computed.
TunedController tuneNamedController(const Design& design, const std::string& name);

/// The response of the kind from the simulated closed-loop identification at the frequencies (Hz):
/// S and T directly, the loop as T/S and the controller as (T/S)/P. NaN where a point diverged.
std::vector<Complex> identifiedResponse(const TunedController& tuned, ResponseKind kind, std::span<const double> hz);

}  // namespace resetlab::app
