// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/analysis_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "resetlab/state_space.hpp"

namespace resetlab {

using json = nlohmann::ordered_json;

namespace {

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json optionalNumber(const std::optional<double>& v) { return v ? number(*v) : json(nullptr); }

json optionalHz(const std::optional<double>& omega) {
  return omega ? number(radPerSecToHz(*omega)) : json(nullptr);
}

json errorSummary(const std::optional<ErrorSummary>& e) {
  if (!e) return nullptr;
  return {{"rms_nm", number(e->rms * 1e9)}, {"max_nm", number(e->max * 1e9)}};
}

json poles(const std::vector<std::complex<double>>& p) {
  json list = json::array();
  for (const auto& z : p) list.push_back({number(z.real()), number(z.imag())});
  return list;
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
  } else {
    o["reset"] = nullptr;
  }
  o["parallel"] = transferFunction(c.parallel);
  o["post"] = transferFunction(c.linearPart);
  o["shaping_filter"] = c.shapingFilter ? transferFunction(*c.shapingFilter) : json(nullptr);
  return o;
}

json controllerJson(const ControllerResult& c) {
  json o;
  o["label"] = c.spec.label;
  o["kind"] = toString(c.spec.kind);
  o["error"] = c.error ? json(*c.error) : json(nullptr);
  o["design_crossover_hz"] = number(c.spec.crossoverHz);
  if (!c.ok()) {
    for (const char* k : {"kp", "gamma", "crossover_hz", "phase_margin_deg", "gain_margin_db", "bandwidth_hz",
                          "peak_sensitivity_db", "lf_gain_db", "hf_gain_db", "stability", "tracking", "noise"})
      o[k] = nullptr;
    return o;
  }
  const LoopMetrics& m = c.metrics;
  o["kp"] = number(c.kp);
  o["gamma"] = optionalNumber(c.gamma);
  o["crossover_hz"] = optionalHz(m.crossover);
  o["phase_margin_deg"] = optionalNumber(m.phaseMarginDeg);
  o["gain_margin_db"] = optionalNumber(m.gainMarginDb);
  o["phase_crossover_hz"] = optionalHz(m.phaseCrossover);
  o["bandwidth_hz"] = optionalHz(m.bandwidth);
  o["peak_sensitivity_db"] = number(m.peakSensitivityDb);
  o["peak_sensitivity_hz"] = number(radPerSecToHz(m.peakSensitivityFrequency));
  o["lf_gain_db"] = number(m.lowFrequencyGainDb);
  o["hf_gain_db"] = number(m.highFrequencyGainDb);
  if (c.pid) {
    o["parameters"] = {{"integrator_hz", number(radPerSecToHz(c.pid->integratorCorner))},
                       {"derivative_hz", number(radPerSecToHz(c.pid->derivativeCorner))},
                       {"taming_hz", number(radPerSecToHz(c.pid->tamingCorner))},
                       {"lowpass_hz", number(radPerSecToHz(c.pid->lowPassCorner))}};
  } else if (c.resetPid) {
    o["parameters"] = {{"integrator_hz", number(radPerSecToHz(c.resetPid->integratorCorner))},
                       {"derivative_hz", number(radPerSecToHz(c.resetPid->derivativeCorner))},
                       {"reset_corner_hz", number(radPerSecToHz(c.resetPid->alpha * c.resetPid->derivativeCorner))},
                       {"lowpass_hz", number(radPerSecToHz(c.resetPid->lowPassCorner))},
                       {"alpha", number(c.resetPid->alpha)},
                       {"placement", c.resetPid->placement == ResetPlacement::BeforeLinearPart ? "before" : "after"}};
  }
  if (c.cglp) {
    o["parameters"]["cglp"] = {{"reset_corner_hz", number(radPerSecToHz(c.cglp->resetCorner))},
                               {"gfore_corner_hz", number(radPerSecToHz(c.cglp->alpha * c.cglp->resetCorner))},
                               {"taming_hz", number(radPerSecToHz(c.cglp->tamingCorner))},
                               {"alpha", number(c.cglp->alpha)}};
  }
  if (c.pciWeight) o["parameters"]["pci_weight"] = number(*c.pciWeight);
  o["structure"] = structureJson(c.controller);
  const StabilityReport& s = c.stability;
  json interval = nullptr;
  if (s.betaInterval) {
    interval = {number(s.betaInterval->first), number(s.betaInterval->second)};  // ±∞ → null
  }
  o["stability"] = {{"base_linear", s.baseLinearStable},
                    {"base_linear_rightmost_poles", poles(s.rightmostPoles)},
                    {"h_beta", toString(s.hBeta)},
                    {"beta_interval", interval},
                    {"reason", s.reason}};
  o["tracking"] = errorSummary(c.tracking);
  o["noise"] = errorSummary(c.noise);
  o["time_domain_error"] = c.timeDomainError ? json(*c.timeDomainError) : json(nullptr);
  return o;
}

}  // namespace

std::string analysisJson(const StudyResult& study) {
  json doc;
  doc["schema"] = kAnalysisSchema;
  doc["design"] = study.design.name;
  doc["sampling_hz"] = study.design.samplingHz;
  doc["plant"] = {{"mass_kg", study.design.plant.mass},
                  {"damping_ns_per_m", study.design.plant.damping},
                  {"stiffness_n_per_m", study.design.plant.stiffness},
                  {"resonance_hz", number(radPerSecToHz(study.design.plant.naturalFrequency()))},
                  {"damping_ratio", number(study.design.plant.dampingRatio())}};
  json controllers = json::object();
  for (const ControllerResult& c : study.controllers) controllers[c.spec.name] = controllerJson(c);
  doc["controllers"] = controllers;
  return doc.dump(2) + "\n";
}

}  // namespace resetlab
