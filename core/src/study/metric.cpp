// SPDX-License-Identifier: GPL-3.0-or-later
/// @file metric.cpp
/// A metric's value, and its label and value as text.
#include "resetlab/study/metric.hpp"

#include <cmath>

#include "resetlab/base/format.hpp"

namespace resetlab {

namespace {

void replaceAll(std::string& text, const std::string& what, const std::string& with) {
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + with.size()))
    text.replace(at, what.size(), with);
}

}  // namespace

MetricValue MetricValue::of(double number) {
  if (!std::isfinite(number)) return none();
  return MetricValue{State::Number, number, {}, VerdictTone::Neutral, {}};
}

MetricValue MetricValue::verdict(std::string text, VerdictTone tone, std::string detail) {
  return MetricValue{State::Verdict, 0.0, std::move(text), tone, std::move(detail)};
}

MetricValue MetricValue::failed(std::string word, std::string why) {
  return MetricValue{State::Failed, 0.0, std::move(word), VerdictTone::Bad, std::move(why)};
}

std::string metricLabel(const MetricDescriptor& metric, const Design& design) {
  std::string label = metric.label;
  replaceAll(label, "{low_hz}", formatNumber(design.probes.lowHz, 4));
  replaceAll(label, "{high_hz}", formatNumber(design.probes.highHz, 4));
  return label;
}

std::string metricHeading(const MetricDescriptor& metric, const Design& design) {
  const std::string label = metricLabel(metric, design);
  return *metric.unit ? label + " [" + metric.unit + "]" : label;
}

std::string formatMetricNumber(const MetricDescriptor& metric, double number) {
  return metric.significant ? formatNumber(number, metric.digits) : formatFixed(number, metric.digits);
}

std::string metricText(const MetricDescriptor& metric, const MetricValue& value) {
  switch (value.state) {
    case MetricValue::State::Number:
      return formatMetricNumber(metric, value.number);
    case MetricValue::State::Verdict:
    case MetricValue::State::Failed:
      return value.text;
    case MetricValue::State::None:
      return metric.none;
    case MetricValue::State::NotApplicable:
    case MetricValue::State::NotComputed:
      break;
  }
  return "—";
}

std::string withUnit(const std::string& text, const char* unit) {
  if (!*unit) return text;
  if (std::string(unit) == "°") return text + unit;
  return text + " " + unit;
}

std::optional<MetricScalar> metricScalar(const MetricDescriptor& metric, const MetricValue& value) {
  switch (value.state) {
    case MetricValue::State::Number:
      return std::isfinite(value.number) ? MetricScalar(value.number) : MetricScalar();
    case MetricValue::State::Verdict:
      if (metric.kind != MetricKind::Flag) return MetricScalar(value.text);
      if (value.tone == VerdictTone::Neutral) return MetricScalar();
      return MetricScalar(value.holds());
    case MetricValue::State::NotApplicable:
      return std::nullopt;
    case MetricValue::State::None:
    case MetricValue::State::NotComputed:
    case MetricValue::State::Failed:
      return MetricScalar();
  }
  return MetricScalar();
}

}  // namespace resetlab
