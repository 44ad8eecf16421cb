// SPDX-License-Identifier: GPL-3.0-or-later
/// @file higs_pid.cpp
/// The structure `higs_pid`: the series PID whose integrator is a HIGS (DESIGN §3.19; Deenen,
/// Heertjes, Heemels, Nijmeijer 2017),
///   C(s) = Kp (1 + HIGS(ω_h = ω_i, k_h)) (s/ω_d + 1)/(s/ω_t + 1) · 1/(s/ω_l + 1):
/// C_pre = 1, R = the HIGS, C_par = 1, C_pos = Kp (s/ω_d + 1)/(s/ω_t + 1) · 1/(s/ω_l + 1). The HIGS
/// integrates like ω_i/s but never leaves the sector [0, k_h e], so its DF lags less than the
/// integrator's −90° (it tends to the Clegg integrator's −38.1° as k_h → ∞). Its rule
/// (tunePidWithIntegralBlock): the lead centred on ω_c for the phase margin after the plant, the
/// LPF and the DF of (1 + HIGS) at ω_c; Kp for |L_DF(jω_c)| = 1.
#include "../common_parameters.hpp"
#include "../structure_catalog.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/structures/structure_tuning.hpp"

namespace resetlab {

namespace {

// The chain of the file comment for the PID's corners and Kp.
Controller higsPid(const PidParameters& p, double sectorGain) {
  Controller c;
  c.higs = higs(p.integratorCorner, sectorGain);
  c.parallel = {{1.0}, {1.0}};
  c.linearPart = p.kp * (lead(p.derivativeCorner, p.tamingCorner) * lowPass(p.lowPassCorner));
  return c;
}

class HigsPidStructure final : public Structure {
public:
  const StructureInfo& info() const override {
    static const StructureInfo i = [] {
      StructureInfo s;
      s.kind = "higs_pid";
      s.name = "PID + HIGS integrator";
      s.source = "Deenen, Heertjes, Heemels, Nijmeijer 2017";
      s.summary = "The PID whose integrator is a HIGS: Kp (1 + HIGS(ω_h = ω_i, k_h)) · lead · LPF; the HIGS integrates "
                  "while its output stays in the sector [0, k_h e] and is the gain k_h e otherwise: no jump, less phase "
                  "lag than ω_i/s.";
      s.hasTrigger = false;
      s.order = 40;
      s.nameStem = "higs_pid";
      return s;
    }();
    return i;
  }

  const std::vector<ParameterDescriptor>& parameters() const override {
    static const std::vector<ParameterDescriptor> p = [] {
      const ParameterDescriptor k = detail::higsGainParameter(
          "The HIGS's sector gain k_h: its output stays between 0 and k_h e, and is k_h e in gain mode. Large k_h: "
          "the Clegg integrator; small: the gain k_h. Its integrator gain is ω_h = ω_i.",
          2.0, 100.0);
      ParameterDescriptor integrator = detail::integratorRatioParameter();
      integrator.symbol = "ω_c/ω_h";
      integrator.description = "The HIGS's integrator gain ω_h = ω_i = ω_c / ratio (the PID's integrator corner; the "
                               "paper's PID uses 10).";
      return std::vector<ParameterDescriptor>{
          detail::crossoverParameter(),
          detail::phaseMarginParameter("the PID's linear lead, after the HIGS integrator's phase"),
          integrator,
          detail::lowPassRatioParameter(),
          k,
      };
    }();
    return p;
  }

  TunedController tuneChain(const ControllerSpec& spec, const TuningContext& context) const override {
    const double k = spec.parameters.number("higs_gain", 2.0);
    const PidParameters p = tunePidWithIntegralBlock(
        context.plant, hzToRadPerSec(spec.crossoverHz), spec.phaseMarginDeg, detail::ratiosOf(spec),
        [k](const PidParameters& q) { return higsPid(q, k); }, "PID + HIGS integrator");
    TunedController t;
    t.controller = higsPid(p, k);
    t.kp = p.kp;
    t.values = detail::pidCorners(p);
    t.values.push_back({"higs.omega_h", "HIGS ω_h", "rad/s", p.integratorCorner, {}});
    t.values.push_back({"higs.k_h", "HIGS k_h", "", k, {}});
    t.labels.parallel = "1";
    t.labels.post = "PD · LPF";
    t.labels.reset = "HIGS";
    // The integral block (1 + HIGS) alone: its DF against its linear twin 1 + ω_i/s.
    Controller block;
    block.higs = t.controller.higs;
    block.parallel = {{1.0}, {1.0}};
    t.lead.reset = block;
    t.gainRule = "|L_DF(jω_c)| = 1";
    return t;
  }
};

}  // namespace

}  // namespace resetlab

RESETLAB_REGISTER_STRUCTURE(higs_pid, HigsPidStructure)
