// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The benchmark of the exported controller (DESIGN §7, export_step_ns).
#include <optional>

namespace resetlab::app {

/// export_step_ns: the time of one step of the built-in design's Reset PID B exported in double,
/// compiled with the system C compiler (`cc`, or $CC) at -O2 and run over 10^7 samples of an error
/// that changes sign (so the reset fires); the median over `repeats` runs. Empty when there is no
/// C compiler or the harness fails.
std::optional<double> measureExportStepNs(int repeats);

}  // namespace resetlab::app
