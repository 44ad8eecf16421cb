// SPDX-License-Identifier: GPL-3.0-or-later
// What the tour reads from the live model: the quantities a question watches, the conditions its
// choices state, and the verdict on a student's answer with the numbers behind it.
#include <algorithm>
#include <cmath>
#include <limits>

#include "resetlab/reset/controller.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/harmonics/reset_count.hpp"
#include "resetlab/reset/reset_element.hpp"
#include "resetlab/tour/tour.hpp"
#include "resetlab/base/units.hpp"

namespace resetlab {

namespace {

struct QuantityInfo {
  TourQuantity quantity;
  const char* key;    ///< in the tour file
  const char* name;   ///< for a student
  const char* unit;
  int decimals;
  bool frequency;
};

constexpr QuantityInfo kQuantities[] = {
    {TourQuantity::Gamma, "gamma", "γ", "", 3, false},
    {TourQuantity::Alpha, "alpha", "α", "", 2, false},
    {TourQuantity::Kp, "kp", "Kp", "", 4, false},
    {TourQuantity::CrossoverHz, "crossover_hz", "crossover", " Hz", 1, false},
    {TourQuantity::PhaseMarginDeg, "phase_margin_deg", "phase margin", "°", 1, false},
    {TourQuantity::PeakSensitivityDb, "peak_sensitivity_db", "peak |S|", " dB", 2, false},
    {TourQuantity::BandwidthHz, "bandwidth_hz", "bandwidth", " Hz", 1, false},
    {TourQuantity::LowFrequencyGainDb, "lf_gain_db", "low-frequency controller gain", " dB", 1, false},
    {TourQuantity::HighFrequencyGainDb, "hf_gain_db", "high-frequency controller gain", " dB", 1, false},
    {TourQuantity::ControllerGainDb, "controller_gain_db", "controller gain |C|", " dB", 1, true},
    {TourQuantity::ControllerPhaseDeg, "controller_phase_deg", "controller phase ∠C", "°", 1, true},
    {TourQuantity::ResetPhaseDeg, "reset_phase_deg", "phase of the reset element's DF", "°", 1, true},
    {TourQuantity::OpenLoopGainDb, "open_loop_gain_db", "open-loop gain |L|", " dB", 1, true},
    {TourQuantity::TrackingRmsNm, "tracking_rms_nm", "RMS tracking error", " nm", 2, false},
    {TourQuantity::NoiseRmsNm, "noise_rms_nm", "RMS error under noise", " nm", 2, false},
    {TourQuantity::NoiseMaxNm, "noise_max_nm", "max error under noise", " nm", 2, false},
    {TourQuantity::ResetsPerPeriodMax, "resets_per_period_max", "most resets per period", "", 0, false},
    {TourQuantity::BaseLinearStable, "base_linear_stable", "base linear loop stable (1 yes, 0 no)", "", 0, false},
};

const QuantityInfo& infoOf(TourQuantity q) {
  for (const QuantityInfo& i : kQuantities)
    if (i.quantity == q) return i;
  return kQuantities[0];
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double orNaN(const std::optional<double>& v) { return v ? *v : kNaN; }

std::string labelOf(const StudyResult& study, const std::string& name) {
  const ControllerResult* c = study.find(name);
  return c ? c->spec.labelOrName() : name;
}

std::string valueText(TourQuantity q, double v) {
  if (!std::isfinite(v)) return "not available";
  return formatFixed(v, infoOf(q).decimals) + infoOf(q).unit;
}

}  // namespace

const char* toString(TourQuantity q) { return infoOf(q).key; }
bool needsFrequency(TourQuantity q) { return infoOf(q).frequency; }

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
  const LoopMetrics& lm = c->metrics;
  const double omega = hzToRadPerSec(m.atHz);
  switch (m.quantity) {
    case TourQuantity::Gamma: return orNaN(c->gamma);
    case TourQuantity::Alpha: return c->spec.parameters.number("alpha", kNaN);
    case TourQuantity::Kp: return c->kp;
    case TourQuantity::CrossoverHz: return lm.crossover ? radPerSecToHz(*lm.crossover) : kNaN;
    case TourQuantity::PhaseMarginDeg: return orNaN(lm.phaseMarginDeg);
    case TourQuantity::PeakSensitivityDb: return lm.peakSensitivityDb;
    case TourQuantity::BandwidthHz: return lm.bandwidth ? radPerSecToHz(*lm.bandwidth) : kNaN;
    case TourQuantity::LowFrequencyGainDb: return lm.lowFrequencyGainDb;
    case TourQuantity::HighFrequencyGainDb: return lm.highFrequencyGainDb;
    case TourQuantity::ControllerGainDb: return toDb(std::abs(controllerResponse(c->controller, omega)));
    case TourQuantity::ControllerPhaseDeg: return radToDeg(std::arg(controllerResponse(c->controller, omega)));
    case TourQuantity::ResetPhaseDeg:
      return c->controller.resetElement ? radToDeg(std::arg(describingFunction(*c->controller.resetElement, omega))) : kNaN;
    case TourQuantity::OpenLoopGainDb:
      return toDb(std::abs(controllerResponse(c->controller, omega) * study.plant.at(omega)));
    case TourQuantity::TrackingRmsNm: return c->tracking ? c->tracking->rms * 1e9 : kNaN;
    case TourQuantity::NoiseRmsNm: return c->noise ? c->noise->rms * 1e9 : kNaN;
    case TourQuantity::NoiseMaxNm: return c->noise ? c->noise->max * 1e9 : kNaN;
    case TourQuantity::ResetsPerPeriodMax: {
      const std::optional<int> most = c->identification ? mostResetsPerPeriod(c->identification->resetsPerPeriod) : std::nullopt;
      return most ? *most : kNaN;
    }
    case TourQuantity::BaseLinearStable: return c->stability.baseLinearStable ? 1.0 : 0.0;
  }
  return kNaN;
}

std::string describeMeasure(const TourMeasure& m, const StudyResult& study) {
  std::string text = std::string(infoOf(m.quantity).name) + " of " + labelOf(study, m.controller);
  if (needsFrequency(m.quantity)) text += " at " + formatPlain(m.atHz) + " Hz";
  return text + " = " + valueText(m.quantity, measureValue(m, study));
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
    numbers = "When the step began, " + describeMeasure(*q.watch, start) + "; now " +
              valueText(q.watch->quantity, measureValue(*q.watch, live)) + ".";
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
