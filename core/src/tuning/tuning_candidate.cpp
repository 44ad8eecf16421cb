// SPDX-License-Identifier: GPL-3.0-or-later
/// @file tuning_candidate.cpp
/// One tuning candidate through the study pipeline, and its constraints.
#include "resetlab/tuning/tuning_candidate.hpp"

#include <algorithm>

#include "resetlab/base/errors.hpp"
#include "resetlab/structures/structure_registry.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/study/metric_table.hpp"

namespace resetlab {

namespace {

constexpr double kMissingViolation = 100.0;

// The number the metric of constraint `q` reads at `c`, if it reads one.
std::optional<double> numberAt(ConstraintQuantity q, const ControllerResult& c, const StudyResult& study) {
  const MetricValue v = readMetric(metricOf(q), c, study);
  return v.isNumber() ? std::optional<double>(v.number) : std::nullopt;
}

std::optional<double> valueOf(ConstraintQuantity q, const CandidateMetrics& m) {
  const auto nm = [&](double metres) { return m.computed ? std::optional<double>(metres * 1e9) : std::nullopt; };
  switch (q) {
    case ConstraintQuantity::PhaseMargin: return m.phaseMarginDeg;
    case ConstraintQuantity::GainMargin: return m.gainMarginDb;
    case ConstraintQuantity::PeakSensitivity: return m.peakSensitivityDb;
    case ConstraintQuantity::PeakPseudoSensitivity: return m.peakPseudoSensitivityDb;
    case ConstraintQuantity::Bandwidth: return m.bandwidthHz;
    case ConstraintQuantity::TrackingRms: return nm(m.tracking.rms);
    case ConstraintQuantity::TrackingMax: return nm(m.tracking.max);
    case ConstraintQuantity::PrecisionRms: return nm(m.precision.rms);
    case ConstraintQuantity::PrecisionMax: return nm(m.precision.max);
    case ConstraintQuantity::NoDivergence: return m.computed ? 1.0 : 0.0;
    case ConstraintQuantity::BaseLinearStable: return m.baseLinearStable ? 1.0 : 0.0;
    case ConstraintQuantity::HBeta: return m.hBeta == HBetaVerdict::Certified ? 1.0 : 0.0;
  }
  return std::nullopt;
}

}  // namespace

std::vector<ConstraintValue> checkConstraints(const std::vector<TuningConstraint>& constraints,
                                              const CandidateMetrics& metrics) {
  std::vector<ConstraintValue> out;
  for (const TuningConstraint& c : constraints) {
    ConstraintValue v;
    v.constraint = c;
    if (!metrics.tuned) {
      v.violation = kMissingViolation;
      out.push_back(v);
      continue;
    }
    v.value = valueOf(c.quantity, metrics);
    if (!v.value) {
      // A loop whose phase never reaches −180° has no gain margin: it cannot be too small.
      v.holds = c.quantity == ConstraintQuantity::GainMargin;
      v.violation = v.holds ? 0.0 : kMissingViolation;
    } else if (c.sense == ConstraintSense::Holds) {
      v.holds = *v.value == 1.0;
      v.violation = v.holds ? 0.0 : 1.0;
    } else {
      const double excess = c.sense == ConstraintSense::AtLeast ? c.limit - *v.value : *v.value - c.limit;
      v.holds = excess <= 0.0;
      v.violation = std::max(excess, 0.0);
    }
    out.push_back(v);
  }
  return out;
}

std::optional<double> peakPseudoSensitivityDb(const ControllerResult& c, const StudyResult& study) {
  if (!hasElement(c.controller)) return c.metrics.peakSensitivityDb;
  return numberAt(ConstraintQuantity::PeakPseudoSensitivity, c, study);
}

CandidateEvaluator::CandidateEvaluator(const Design& design, const std::string& controller, bool pseudoSensitivity)
    : design_(design), name_(controller), pseudoSensitivity_(pseudoSensitivity) {
  const ControllerSpec* spec = design.find(controller);
  if (!spec) throw InputError("tuning: the design has no controller named '" + controller + "'");
  const std::string reference = structureOf(*spec).reference(*spec);
  reduced_ = design;
  reduced_.controllers.clear();
  reduced_.tuning.reset();
  for (const ControllerSpec& c : design.controllers) {
    if (c.name != controller && c.name != reference) continue;
    reduced_.controllers.push_back(c);
    request_.only.push_back(c.name);
  }
  request_.timeDomain = true;
  if (pseudoSensitivity_) {
    request_.harmonics = true;
    request_.harmonicsBand = kPseudoSensitivityBand;
  }
  std::shared_ptr<const StudyResult> study = runStudy(reduced_, request_);
  if (study->inputsError) throw InputError("tuning needs the sampled runs, and their inputs cannot be built: " + *study->inputsError);
  start_ = outcomeOf(std::move(study));
}

CandidateEvaluator::Outcome CandidateEvaluator::evaluate(const ControllerSpec& spec, const CancelFlag* cancel) const {
  Design candidate = reduced_;
  for (ControllerSpec& c : candidate.controllers)
    if (c.name == name_) c = spec;
  StudyRequest request = request_;
  request.previous = start_.study.get();
  request.cancel = cancel;
  try {
    return outcomeOf(runStudy(candidate, request));
  } catch (const std::exception& e) {  // an invalid spec: bounds keep the search from making one
    Outcome out;
    out.metrics.failure = name_ + ": " + e.what();
    return out;
  }
}

Design CandidateEvaluator::designWith(const ControllerSpec& spec) const {
  Design d = design_;
  for (ControllerSpec& c : d.controllers)
    if (c.name == name_) c = spec;
  return d;
}

CandidateEvaluator::Outcome CandidateEvaluator::outcomeOf(std::shared_ptr<const StudyResult> study) const {
  Outcome out;
  out.cancelled = study->cancelled;
  const ControllerResult* c = study->find(name_);
  CandidateMetrics& m = out.metrics;
  if (!c->ok()) {
    m.failure = *c->error;
  } else {
    m.tuned = true;
    m.kp = c->kp;
    m.gamma = c->gamma;
    m.phaseMarginDeg = numberAt(ConstraintQuantity::PhaseMargin, *c, *study);
    m.gainMarginDb = numberAt(ConstraintQuantity::GainMargin, *c, *study);
    m.bandwidthHz = numberAt(ConstraintQuantity::Bandwidth, *c, *study);
    m.peakSensitivityDb = c->metrics.peakSensitivityDb;
    m.baseLinearStable = readMetric(metricOf(ConstraintQuantity::BaseLinearStable), *c, *study).holds();
    m.hBeta = c->stability.hBeta;
    if (c->timeDomainError) {
      m.failure = *c->timeDomainError;
    } else if (c->tracking && c->noise) {
      m.computed = true;
      m.tracking = *c->tracking;
      m.precision = *c->noise;
    } else {
      m.failure = name_ + ": the sampled runs did not finish";
    }
    if (pseudoSensitivity_ && !out.cancelled) {
      m.peakPseudoSensitivityDb = peakPseudoSensitivityDb(*c, *study);
      if (!m.peakPseudoSensitivityDb) {
        m.computed = false;
        m.failure = name_ + ": the pseudo-sensitivity cannot be computed" +
                    (c->harmonicsError ? ": " + *c->harmonicsError : std::string());
      }
    }
  }
  out.study = std::move(study);
  return out;
}

}  // namespace resetlab
