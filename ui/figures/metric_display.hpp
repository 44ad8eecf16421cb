// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file metric_display.hpp
/// The metrics of the table (resetlab/study/metric_table.hpp) as the window and the report show
/// them: core's text with the typography of display_format.hpp (a true minus sign, powers of ten
/// as superscripts).
#include <QString>

#include "resetlab/study/metric.hpp"

namespace resetlab::ui {

/// A value of `metric`: the number with its decimals (displayFixed) or significant digits
/// (displayCompact), otherwise as metricText: the verdict, "none", "—", "diverged".
QString displayMetric(const MetricDescriptor& metric, const MetricValue& value);
/// Its row heading: "Phase margin [°]", "|C| at 5 Hz [dB]" (metricHeading).
QString displayMetricHeading(const MetricDescriptor& metric, const Design& design);

}  // namespace resetlab::ui
