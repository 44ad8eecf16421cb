// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/metric_display.hpp"

#include "figures/display_format.hpp"

namespace resetlab::ui {

QString displayMetric(const MetricDescriptor& metric, const MetricValue& value) {
  if (!value.isNumber()) return QString::fromStdString(metricText(metric, value));
  return metric.significant ? displayCompact(value.number, metric.digits) : displayFixed(value.number, metric.digits);
}

QString displayMetricHeading(const MetricDescriptor& metric, const Design& design) {
  return QString::fromStdString(metricHeading(metric, design));
}

}  // namespace resetlab::ui
