// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The benchmarks that need Qt: the paper report and the window's update latency.
#include <string>
#include <utility>
#include <vector>

namespace resetlab::app {

/// report_paper_ms, ui_update_p50_ms, ui_update_p95_ms (empty in a build without the UI).
std::vector<std::pair<std::string, double>> measureUiBenchmarks(int argc, char** argv, int repeats);

}  // namespace resetlab::app
