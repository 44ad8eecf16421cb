// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/harmonics/reset_count.hpp"
#include "resetlab/study/analysis_json.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <type_traits>
#include <variant>

#include "resetlab/harmonics/closed_loop_harmonics.hpp"
#include "resetlab/lti/state_space.hpp"
#include "resetlab/stability/certificates.hpp"
#include "paper_claims_json.hpp"
#include "resetlab/study/metric_table.hpp"

namespace resetlab {

using json = nlohmann::ordered_json;

namespace {

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// The key of a metric's id in `o`: "tracking.rms_nm" is o["tracking"]["rms_nm"].
json& at(json& o, const std::string& id) {
  const std::size_t dot = id.find('.');
  if (dot == std::string::npos) return o[id];
  return at(o[id.substr(0, dot)], id.substr(dot + 1));
}

// A metric's value as metricScalar gives it; absent where it is not a quantity of the controller.
void writeMetric(json& o, const MetricDescriptor& m, const MetricValue& v) {
  const std::optional<MetricScalar> value = metricScalar(m, v);
  if (!value) return;
  at(o, m.id) = std::visit(
      [](const auto& x) -> json {
        if constexpr (std::is_same_v<std::decay_t<decltype(x)>, std::monostate>)
          return nullptr;
        else
          return x;
      },
      *value);
}

json poles(const std::vector<std::complex<double>>& p) {
  json list = json::array();
  for (const auto& z : p) list.push_back({number(z.real()), number(z.imag())});
  return list;
}

// The closed-loop harmonics of a reset controller beside its metrics (the peak |S_∞| and the
// most resets counted in a period): where |S_∞| peaks, the harmonics' order and predicted resets,
// and from the identification sweep the bands where the DF does not hold.
void harmonicsJson(json& o, const ControllerResult& c) {
  json peakHz = nullptr, predicted = nullptr, order = nullptr;
  if (c.harmonics && !c.harmonics->pseudoSensitivity.empty()) {
    const std::vector<double>& s = c.harmonics->pseudoSensitivity;
    const auto it = std::max_element(s.begin(), s.end());
    peakHz = number(radPerSecToHz(c.harmonics->omega[static_cast<std::size_t>(it - s.begin())]));
    const std::vector<int>& r = c.harmonics->predictedResetsPerPeriod;
    predicted = *std::max_element(r.begin(), r.end());
    order = c.harmonics->maxOrder;
  }
  o["pseudo_sensitivity_peak_hz"] = peakHz;
  o["harmonic_order"] = order;
  o["max_predicted_resets_per_period"] = predicted;
  json bands = nullptr;
  json bandResets = nullptr;
  if (c.identification) {
    bands = json::array();
    bandResets = json::array();
    for (const DfUnreliableBand& b : dfUnreliableBands(*c.identification)) {
      bands.push_back({number(b.lowHz), number(b.highHz)});
      bandResets.push_back(b.maxResetsPerPeriod);
    }
  }
  o["df_unreliable_bands_hz"] = bands;
  o["df_unreliable_bands_max_resets"] = bandResets;
  o["error"] = c.harmonicsError ? json(*c.harmonicsError) : json(nullptr);
}

json transferFunction(const TransferFunction& g) {
  json num = json::array(), den = json::array();
  for (double v : g.num) num.push_back(number(v));
  for (double v : g.den) den.push_back(number(v));
  return {{"num", num}, {"den", den}};
}

// The chain C_pre → [R ∥ C_par] → C_pos of the tuned controller (controller.hpp), in rad/s.
json structureJson(const Controller& c) {
  json o;
  o["pre"] = transferFunction(c.pre);
  if (c.resetElement) {
    const ResetElement& r = *c.resetElement;
    json rho = json::array();
    for (Eigen::Index i = 0; i < r.aRho.rows(); ++i) {
      json row = json::array();
      for (Eigen::Index j = 0; j < r.aRho.cols(); ++j) row.push_back(number(r.aRho(i, j)));
      rho.push_back(row);
    }
    o["reset"] = {{"states", r.order()}, {"reset_states", r.resetStateCount()},
                  {"base_linear", transferFunction(tf(r.baseLinear()))}, {"A_rho", rho}};
  } else if (c.higs) {
    o["reset"] = {{"higs", {{"omega_h", number(c.higs->integratorGain)}, {"k_h", number(c.higs->sectorGain)}}},
                  {"states", 1}, {"reset_states", 0},
                  {"base_linear", transferFunction(tf(higsIntegrator(*c.higs).baseLinear()))}};
  } else {
    o["reset"] = nullptr;
  }
  o["parallel"] = transferFunction(c.parallel);
  o["post"] = transferFunction(c.linearPart);
  o["shaping_filter"] = c.shapingFilter ? transferFunction(*c.shapingFilter) : json(nullptr);
  return o;
}

// What the structure's rule found, by key; a dot in a key nests ("cglp.alpha").
json parametersJson(const std::vector<TunedValue>& values) {
  json o = json::object();
  for (const TunedValue& v : values) {
    json* at = &o;
    std::string key = v.key;
    for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.')) {
      at = &(*at)[key.substr(0, dot)];
      key = key.substr(dot + 1);
    }
    (*at)[key] = v.text.empty() ? number(v.value) : json(v.text);
  }
  return o;
}

// The certificates' part of a computed controller's "stability" object: the circle criterion's
// and the LMI's details, and the certificate table's rows.
json certificatesObject(const ControllerResult& c) {
  const StabilityReport& s = c.stability;
  json d = json::object();
  if (s.circleCriterion) {
    const CircleCriterionReport& r = *s.circleCriterion;
    d["circle_criterion_detail"] = {{"k_h", number(r.sectorGain)},
                                    {"margin", number(r.margin)},
                                    {"worst_hz", number(r.worstHz)},
                                    {"largest_k_h", number(r.largestSectorGain)}};
  } else {
    d["circle_criterion_detail"] = nullptr;
  }
  if (s.lmi) {
    const auto matrix = [](const Eigen::MatrixXd& m) {
      json rows = json::array();
      for (Eigen::Index i = 0; i < m.rows(); ++i) {
        json row = json::array();
        for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(number(m(i, j)));
        rows.push_back(row);
      }
      return rows;
    };
    json beta = json::array();
    for (Eigen::Index i = 0; i < s.lmi->beta.size(); ++i) beta.push_back(number(s.lmi->beta(i)));
    d["h_beta_lmi"] = {{"verdict", toString(s.lmi->verdict)},
                       {"margin", s.lmi->margin ? number(*s.lmi->margin) : json(nullptr)},
                       {"beta", beta},
                       {"p_rho", matrix(s.lmi->pRho)},
                       {"p", matrix(s.lmi->p)},
                       {"solver_status", s.lmi->solverStatus},
                       {"reason", s.lmi->reason}};
  } else {
    d["h_beta_lmi"] = nullptr;
  }
  json certificates = json::array();
  for (const CertificateRecord& r : certificateRecords(c.controller, s))
    certificates.push_back({{"key", r.key},
                            {"name", r.name},
                            {"applies", r.applies},
                            {"verdict", r.verdict},
                            {"margin", r.margin ? number(*r.margin) : json(nullptr)},
                            {"reason", r.reason},
                            {"tune_constraint", r.tuneConstraint.empty() ? json(nullptr) : json(r.tuneConstraint)}});
  d["certificates"] = certificates;
  return d;
}

json controllerJson(const ControllerResult& c, const StudyResult& study) {
  json o;
  o["label"] = c.spec.label;
  o["kind"] = c.spec.kind;
  o["error"] = c.error ? json(*c.error) : json(nullptr);
  o["design_crossover_hz"] = number(c.spec.crossoverHz);
  // Every metric (metric_table.hpp); all null for a controller that could not be computed.
  for (const MetricDescriptor& m : metricTable()) writeMetric(o, m, readMetric(m, c, study));
  if (!c.ok()) return o;
  if (!c.tunedValues.empty()) o["parameters"] = parametersJson(c.tunedValues);
  o["structure"] = structureJson(c.controller);
  const StabilityReport& s = c.stability;
  json interval = nullptr;
  if (s.betaInterval) {
    interval = {number(s.betaInterval->first), number(s.betaInterval->second)};  // ±∞ → null
  }
  o["stability"]["base_linear_rightmost_poles"] = poles(s.rightmostPoles);
  o["stability"]["beta_interval"] = interval;
  o["stability"]["reason"] = s.reason;
  o["stability"].update(certificatesObject(c));
  if (hasElement(c.controller)) harmonicsJson(o["harmonics"], c);
  o["time_domain_error"] = c.timeDomainError ? json(*c.timeDomainError) : json(nullptr);
  return o;
}

json errorsJson(const FrfFitErrors& e) {
  return {{"worst_magnitude_error_db", number(e.magnitudeDb)},
          {"worst_magnitude_error_hz", number(e.magnitudeHz)},
          {"worst_phase_error_deg", number(e.phaseDeg)},
          {"worst_phase_error_hz", number(e.phaseHz)},
          {"points", e.points}};
}

// What a measured stage's time domain ran on (DESIGN §3.17): the full-order model with its order
// and worst errors, the mass-spring-damper fit, or the design's own model; null if none.
json timeDomainModelJson(const StudyResult& study) {
  if (!study.simulated) return nullptr;
  const PlantSpec& spec = study.design.plant;
  json o;
  o["delay_s"] = number(study.simulated->delay);
  if (spec.timeDomainModel == TimeDomainModel::MassSpringDamper || !study.simulated->fullOrder) {
    o["kind"] = "mass_spring_damper";
    o["order"] = 2;
    return o;
  }
  o["order"] = study.simulated->fullOrder->order();
  if (spec.timeDomainModel == TimeDomainModel::Given || !study.fullOrderFit) {
    o["kind"] = "given";
    return o;
  }
  const FullOrderFit& f = *study.fullOrderFit;
  o["kind"] = "full_order";
  o["order_chosen"] = f.orderChosen;
  o["target_db"] = number(f.targetDb);
  o["target_deg"] = number(phaseTargetDeg(f.targetDb));
  o["band_hz"] = {number(f.bandLowHz), number(f.bandHighHz)};
  o["band"] = errorsJson(f.band);
  o["all"] = errorsJson(f.all);
  json poles = json::array();
  for (const Complex& p : f.model.allPoles()) poles.push_back({number(p.real()), number(p.imag())});
  o["poles_rad_per_s"] = poles;
  return o;
}

// The stage: its kind and delay, the data's file and range for a measured FRF, and the model the
// time domain simulates (for data: the fit, with its worst error over the crossover band).
json plantJson(const StudyResult& study) {
  const PlantSpec& spec = study.design.plant;
  json o;
  o["kind"] = toString(spec.kind);
  o["delay_s"] = number(spec.delay);
  if (spec.kind == PlantKind::MeasuredFrf && spec.frf) {
    o["file"] = spec.frfFile;
    o["points"] = spec.frf->omega.size();
    o["range_hz"] = {number(radPerSecToHz(spec.frf->omega.front())), number(radPerSecToHz(spec.frf->omega.back()))};
  }
  json model = nullptr;
  if (study.simulated) {
    const MassSpringDamper& m = study.simulated->model;
    model = {{"mass_kg", number(m.mass)},
             {"damping_ns_per_m", number(m.damping)},
             {"stiffness_n_per_m", number(m.stiffness)},
             {"resonance_hz", number(radPerSecToHz(m.naturalFrequency()))},
             {"damping_ratio", number(m.dampingRatio())},
             {"delay_s", number(study.simulated->delay)}};
  }
  // The simulated model's parameters at the top level as well (they were the plant's only keys).
  if (!model.is_null()) {
    for (const char* k : {"mass_kg", "damping_ns_per_m", "stiffness_n_per_m", "resonance_hz", "damping_ratio"}) o[k] = model[k];
  }
  o["simulated_model"] = model;
  if (study.fit) {
    const MassSpringDamperFit& f = *study.fit;
    o["fit"] = {{"band_hz", {number(f.fitBandLowHz), number(f.fitBandHighHz)}},
                {"band_points", f.bandPoints},
                {"delay_fitted", f.delayFitted},
                {"delay_s", number(f.delay)},
                {"worst_magnitude_error_db", number(f.worstMagnitudeErrorDb)},
                {"worst_magnitude_error_hz", number(f.worstMagnitudeErrorHz)},
                {"worst_phase_error_deg", number(f.worstPhaseErrorDeg)},
                {"worst_phase_error_hz", number(f.worstPhaseErrorHz)}};
  } else if (spec.kind == PlantKind::MeasuredFrf) {
    o["fit"] = nullptr;
  }
  if (spec.kind == PlantKind::MeasuredFrf) o["time_domain_model"] = timeDomainModelJson(study);
  o["stage_error"] = study.stageError ? json(*study.stageError) : json(nullptr);
  return o;
}

}  // namespace

std::string certificatesJson(const ControllerResult& c) { return c.ok() ? certificatesObject(c).dump() : "{}"; }

std::string analysisJson(const StudyResult& study) {
  json doc;
  doc["schema"] = kAnalysisSchema;
  doc["design"] = study.design.name;
  doc["sampling_hz"] = study.design.samplingHz;
  doc["plant"] = plantJson(study);
  json controllers = json::object();
  for (const ControllerResult& c : study.controllers) controllers[c.spec.name] = controllerJson(c, study);
  doc["controllers"] = controllers;
  doc["paper_claims"] = detail::paperClaimsJson(paperClaims(study));
  return doc.dump(2) + "\n";
}

}  // namespace resetlab
