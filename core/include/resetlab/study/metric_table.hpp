// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file metric_table.hpp
/// The one table of metrics (metric.hpp), in the order every front end shows them: the loop
/// metrics of the DF loop (DESIGN §3.6), the closed-loop harmonics (§3.11), the sampled runs
/// (§3.8–3.10, §4) and the stability verdicts (§3.7). `analyze --json`, the command line's table,
/// the window's metrics, the report's summary, the tour and the tuner's constraints all iterate
/// over it: a metric added here shows up in all of them.
#include <span>
#include <string_view>

#include "resetlab/study/metric.hpp"

namespace resetlab {

/// Every metric, in the order the front ends show them.
std::span<const MetricDescriptor> metricTable();

/// The metric with this id ("phase_margin_deg", "tracking.rms_nm"); null if there is none.
const MetricDescriptor* findMetric(std::string_view id);

/// The metric a tuning constraint bounds or states (every ConstraintQuantity has one).
const MetricDescriptor& metricOf(ConstraintQuantity quantity);

/// `metric` of `controller`, a controller of `study`: Failed ("cannot compute", with the
/// controller's error) for one that could not be computed, otherwise what its descriptor reads.
MetricValue readMetric(const MetricDescriptor& metric, const ControllerResult& controller, const StudyResult& study);

/// The most resets counted in one period over a sweep, as the harmonics.max_resets_per_period
/// metric reads it, from the sweep's points so far (hz and the most resets in one period at each,
/// negative where none was measured): with the bands above two resets in `detail`. Not computed
/// while no point was measured.
MetricValue resetCountValue(std::span<const double> hz, std::span<const int> counts);

}  // namespace resetlab
