// SPDX-License-Identifier: GPL-3.0-or-later
// What the tour reads from the live model: the quantities a question watches, the conditions its
// choices state, and the verdict on a student's answer with the numbers behind it.
#include <algorithm>
#include <cmath>
#include <limits>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/reset/controller.hpp"
#include "resetlab/study/metric_table.hpp"
#include "resetlab/tour/tour.hpp"

namespace resetlab {

namespace {

// A quantity is a metric of the table, read and named by its descriptor, or one of the tour's
// own: a parameter, or a response at a frequency.
struct QuantityInfo {
  TourQuantity quantity;
  const char* key;     ///< in the tour file
  const char* metric;  ///< the metric's id (metric_table.hpp); null for the tour's own
  const char* name;    ///< the tour's own: for a student
  const char* unit;    ///< the tour's own
  int decimals;        ///< the tour's own
  bool frequency;
};

constexpr QuantityInfo kQuantities[] = {
    {TourQuantity::Gamma, "gamma", "gamma", nullptr, nullptr, 0, false},
    {TourQuantity::Alpha, "alpha", nullptr, "α", "", 2, false},
    {TourQuantity::Kp, "kp", "kp", nullptr, nullptr, 0, false},
    {TourQuantity::CrossoverHz, "crossover_hz", "crossover_hz", nullptr, nullptr, 0, false},
    {TourQuantity::PhaseMarginDeg, "phase_margin_deg", "phase_margin_deg", nullptr, nullptr, 0, false},
    {TourQuantity::PeakSensitivityDb, "peak_sensitivity_db", "peak_sensitivity_db", nullptr, nullptr, 0, false},
    {TourQuantity::BandwidthHz, "bandwidth_hz", "bandwidth_hz", nullptr, nullptr, 0, false},
    {TourQuantity::LowFrequencyGainDb, "lf_gain_db", "lf_gain_db", nullptr, nullptr, 0, false},
    {TourQuantity::HighFrequencyGainDb, "hf_gain_db", "hf_gain_db", nullptr, nullptr, 0, false},
    {TourQuantity::ControllerGainDb, "controller_gain_db", nullptr, "controller gain |C|", "dB", 1, true},
    {TourQuantity::ControllerPhaseDeg, "controller_phase_deg", nullptr, "controller phase ∠C", "°", 1, true},
    {TourQuantity::ResetPhaseDeg, "reset_phase_deg", nullptr, "phase of the element's DF", "°", 1, true},
    {TourQuantity::OpenLoopGainDb, "open_loop_gain_db", nullptr, "open-loop gain |L|", "dB", 1, true},
    {TourQuantity::TrackingRmsNm, "tracking_rms_nm", "tracking.rms_nm", nullptr, nullptr, 0, false},
    {TourQuantity::NoiseRmsNm, "noise_rms_nm", "noise.rms_nm", nullptr, nullptr, 0, false},
    {TourQuantity::NoiseMaxNm, "noise_max_nm", "noise.max_nm", nullptr, nullptr, 0, false},
    {TourQuantity::ResetsPerPeriodMax, "resets_per_period_max", "harmonics.max_resets_per_period", nullptr, nullptr, 0,
     false},
    // 1 if the base linear loop is stable, 0 if not (the metric is a flag).
    {TourQuantity::BaseLinearStable, "base_linear_stable", "stability.base_linear", nullptr, nullptr, 0, false},
    // 1 if it certifies, 0 if not (the metric is a verdict).
    {TourQuantity::CircleCriterion, "circle_criterion", "stability.circle_criterion", nullptr, nullptr, 0, false},
};

const QuantityInfo& infoOf(TourQuantity q) {
  for (const QuantityInfo& i : kQuantities)
    if (i.quantity == q) return i;
  return kQuantities[0];
}

const MetricDescriptor* metricOf(TourQuantity q) { return infoOf(q).metric ? findMetric(infoOf(q).metric) : nullptr; }

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string labelOf(const StudyResult& study, const std::string& name) {
  const ControllerResult* c = study.find(name);
  return c ? c->spec.labelOrName() : name;
}

// The metric a measure reads, for a controller that could be computed.
MetricValue metricValue(const MetricDescriptor& metric, const TourMeasure& m, const StudyResult& study) {
  const ControllerResult* c = study.find(m.controller);
  return c ? readMetric(metric, *c, study) : MetricValue::notComputed();
}

// A measure's value for a student: with its unit, the verdict of a flag, "not available".
std::string valueText(const TourMeasure& m, const StudyResult& study) {
  if (const MetricDescriptor* metric = metricOf(m.quantity)) {
    const MetricValue v = metricValue(*metric, m, study);
    if (v.isNumber()) return withUnit(metricText(*metric, v), metric->unit);
    if (v.isVerdict() || v.state == MetricValue::State::None) return metricText(*metric, v);
    return "not available";
  }
  const double v = measureValue(m, study);
  if (!std::isfinite(v)) return "not available";
  return withUnit(formatFixed(v, infoOf(m.quantity).decimals), infoOf(m.quantity).unit);
}

}  // namespace

const char* toString(TourQuantity q) { return infoOf(q).key; }
bool needsFrequency(TourQuantity q) { return infoOf(q).frequency; }
StudyPart partOf(TourQuantity q) {
  const MetricDescriptor* metric = metricOf(q);
  return metric ? metric->part : StudyPart::Tuning;
}

TourQuantity parseTourQuantity(const std::string& key) {
  std::string known;
  for (const QuantityInfo& i : kQuantities) {
    if (key == i.key) return i.quantity;
    known += (known.empty() ? "" : ", ") + std::string(i.key);
  }
  throw InputError("unknown quantity \"" + key + "\" (known: " + known + ")");
}

double measureValue(const TourMeasure& m, const StudyResult& study) {
  const ControllerResult* c = study.find(m.controller);
  if (!c || !c->ok()) return kNaN;
  if (const MetricDescriptor* metric = metricOf(m.quantity)) {
    const MetricValue v = readMetric(*metric, *c, study);
    if (v.isVerdict()) return v.holds() ? 1.0 : 0.0;
    return v.isNumber() ? v.number : kNaN;
  }
  const double omega = hzToRadPerSec(m.atHz);
  switch (m.quantity) {
    case TourQuantity::Alpha: return c->spec.parameters.number("alpha", kNaN);
    case TourQuantity::ControllerGainDb: return toDb(std::abs(controllerResponse(c->controller, omega)));
    case TourQuantity::ControllerPhaseDeg: return radToDeg(std::arg(controllerResponse(c->controller, omega)));
    case TourQuantity::ResetPhaseDeg:
      return hasElement(c->controller) ? radToDeg(std::arg(elementHarmonic(c->controller, omega, 1))) : kNaN;
    case TourQuantity::OpenLoopGainDb:
      return toDb(std::abs(controllerResponse(c->controller, omega) * study.plant.at(omega)));
    default:
      return kNaN;  // the metrics, read above
  }
}

std::string describeMeasure(const TourMeasure& m, const StudyResult& study) {
  const MetricDescriptor* metric = metricOf(m.quantity);
  std::string text = (metric ? metricLabel(*metric, study.design) : std::string(infoOf(m.quantity).name)) + " of " +
                     labelOf(study, m.controller);
  if (needsFrequency(m.quantity)) text += " at " + formatPlain(m.atHz) + " Hz";
  return text + " = " + valueText(m, study);
}

bool holds(const TourCondition& c, const StudyResult& live, const StudyResult* start, const TourQuestion* question) {
  if (c.isChange()) {
    if (!start || !question || !question->watch) return false;
    const double before = measureValue(*question->watch, *start), now = measureValue(*question->watch, live);
    if (!std::isfinite(before) || !std::isfinite(now)) return false;
    const double change = now - before;
    if (c.kind == TourCondition::Kind::Increased) return change > question->tolerance;
    if (c.kind == TourCondition::Kind::Decreased) return change < -question->tolerance;
    return std::abs(change) <= question->tolerance;
  }
  const double v = measureValue(c.measure, live);
  if (!std::isfinite(v)) return false;
  switch (c.kind) {
    case TourCondition::Kind::Above: return v > c.value;
    case TourCondition::Kind::Below: return v < c.value;
    case TourCondition::Kind::Less:
    case TourCondition::Kind::Greater: {
      TourMeasure other = c.measure;
      other.controller = c.other;
      const double w = measureValue(other, live);
      if (!std::isfinite(w)) return false;
      return c.kind == TourCondition::Kind::Less ? v < w : v > w;
    }
    default: return false;
  }
}

TourAnswer checkAnswer(const TourQuestion& q, std::size_t chosen, const StudyResult& live, const StudyResult& start) {
  TourAnswer a;
  if (q.task && !holds(*q.task, live, &start, &q)) {
    a.taskDone = false;
    a.explanation = q.taskHint + " Now: " + describeMeasure(q.task->measure, live) + ".";
    return a;
  }
  std::vector<std::size_t> holding;
  for (std::size_t i = 0; i < q.choices.size(); ++i)
    if (holds(q.choices[i].when, live, &start, &q)) holding.push_back(i);
  if (holding.size() == 1) a.right = holding.front();
  a.correct = a.right && *a.right == chosen;

  // The numbers behind the verdict: the watched measure before and now, or the measures the
  // choices compare.
  std::string numbers;
  if (q.watch) {
    numbers = "When the step began, " + describeMeasure(*q.watch, start) + "; now " + valueText(*q.watch, live) + ".";
  }
  std::vector<TourMeasure> compared;
  for (const TourChoice& c : q.choices) {
    if (c.when.isChange()) continue;
    const auto add = [&compared](const TourMeasure& m) {
      if (std::find(compared.begin(), compared.end(), m) == compared.end()) compared.push_back(m);
    };
    add(c.when.measure);
    if (!c.when.other.empty()) {
      TourMeasure o = c.when.measure;
      o.controller = c.when.other;
      add(o);
    }
  }
  for (const TourMeasure& m : compared) numbers += (numbers.empty() ? "" : " ") + describeMeasure(m, live) + ".";
  a.numbers = numbers;
  if (!a.right)
    a.explanation = (holding.empty() ? "None of the choices describes the live model as it is now. "
                                     : "More than one choice holds for the live model as it is now. ") + numbers;
  else if (a.correct)
    a.explanation = "Right. " + numbers;
  else
    a.explanation = "Not quite: the live model says \"" + q.choices[*a.right].text + "\". " + numbers;
  return a;
}

}  // namespace resetlab
