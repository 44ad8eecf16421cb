// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The human-readable summary of `resetlab tune`.
#include <ostream>
#include <string>

#include "resetlab/tuning/autotune.hpp"

namespace resetlab::app {

/// "(γ = 0.1234, α = 1.2, f_c = 230 Hz)": the values of evaluation `index`.
std::string describeCandidate(const AutotuneResult& r, std::size_t index);

/// The search, the variables (start, tuned, bounds), the start against the tuned design, the
/// constraints at the tuned design and the Pareto front; `output` and `pareto` name the files
/// written (empty: none).
void printTuneSummary(const AutotuneResult& r, const std::string& output, const std::string& pareto, std::ostream& out);

}  // namespace resetlab::app
