// SPDX-License-Identifier: GPL-3.0-or-later
/// @file cglp.cpp
/// The structure `cglp`: the series PID with a CgLp added (Saikumar, Valério, HosseinNia 2019),
///   C(s) = Kp (1 + ω_i/s)(s/ω_d + 1)/(s/ω_t + 1) · 1/(s/ω_l + 1) · [1/(s/(αω_r) + 1)]_γ (s/ω_r + 1)/(s/ω_T + 1),
/// with ω_r = ω_c/reset_ratio and ω_T = taming_ratio·ω_c. Its rule (tuneCglpPid): γ solved for the
/// CgLp's DF phase at ω_c (or fixed), the PID's linear lead for the rest of the phase margin, Kp for
/// |L_DF(jω_c)| = 1.
#include "../common_parameters.hpp"
#include "../structure_catalog.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/structures/structure_tuning.hpp"

namespace resetlab {

namespace {

class CglpStructure final : public Structure {
public:
  const StructureInfo& info() const override {
    static const StructureInfo i = [] {
      StructureInfo s;
      s.kind = "cglp";
      s.name = "PID + CgLp";
      s.source = "Saikumar, Valério, HosseinNia 2019";
      s.summary = "The PID with a CgLp added: [1/(s/(αω_r) + 1)]_γ · (s/ω_r + 1)/(s/ω_t + 1), a broadband phase "
                 "lead at almost unit gain; γ is solved for the CgLp's phase at ω_c.";
      s.order = 20;
      return s;
    }();
    return i;
  }

  const std::vector<ParameterDescriptor>& parameters() const override {
    static const std::vector<ParameterDescriptor> p = [] {
      ParameterDescriptor phase;
      phase.key = "cglp_phase_deg";
      phase.symbol = "CgLp ∠";
      phase.unit = "°";
      phase.description = "The CgLp's describing-function phase at ω_c: with γ automatic, γ is solved for it and the "
                          "PID's linear lead supplies the rest of the phase margin.";
      phase.range = {0.0, 90.0, false, false};
      phase.defaultValue = 20.0;
      phase.sliderLow = 1.0;
      phase.sliderHigh = 80.0;
      phase.decimals = 1;
      phase.targetOf = "gamma";
      return std::vector<ParameterDescriptor>{
          detail::crossoverParameter(),
          detail::phaseMarginParameter("the PID's linear lead, after the CgLp's phase"),
          detail::integratorRatioParameter(),
          detail::lowPassRatioParameter(),
          detail::alphaParameter("Corner correction α of the CgLp's GFORE: its corner is αω_r."),
          detail::gammaParameter(detail::GammaRule::AutoAllowed,
                                 "Reset factor γ of the CgLp's GFORE. \"auto\": solved for the CgLp's phase at ω_c.",
                                 false),
          phase,
          detail::ratioParameter("reset_ratio", "ω_c/ω_r", 5.0, 50.0,
                "CgLp: ω_r = ω_c / ratio is the corner of its lead (s/ω_r + 1); the GFORE's corner is αω_r."),
          detail::ratioParameter("taming_ratio", "ω_t/ω_c", 10.0, 100.0,
                "CgLp: the taming pole ω_t = ratio · ω_c of its lead (s/ω_r + 1)/(s/ω_t + 1)."),
      };
    }();
    return p;
  }

  TunedController tuneChain(const ControllerSpec& spec, const TuningContext& context) const override {
    const Parameters& q = spec.parameters;
    const CglpRule rule{q.number("cglp_phase_deg", 20.0), q.number("gamma"), q.number("alpha", 0.7),
                        q.number("reset_ratio", 5.0), q.number("taming_ratio", 10.0)};
    const CglpPidParameters p = tuneCglpPid(context.plant, hzToRadPerSec(spec.crossoverHz), spec.phaseMarginDeg,
                                            detail::ratiosOf(spec), rule, spec.shapingFilter)
                                    .parameters;
    TunedController t;
    t.controller = makeCglpPid(p);
    t.kp = p.pid.kp;
    t.gamma = p.cglp.gamma;
    t.values = detail::pidCorners(p.pid);
    t.values.push_back(detail::cornerHz("cglp.reset_corner_hz", "CgLp f_r", p.cglp.resetCorner));
    t.values.push_back(detail::cornerHz("cglp.gfore_corner_hz", "CgLp αf_r", p.cglp.alpha * p.cglp.resetCorner));
    t.values.push_back(detail::cornerHz("cglp.taming_hz", "CgLp f_t", p.cglp.tamingCorner));
    t.values.push_back({"cglp.alpha", "CgLp α", "", p.cglp.alpha, {}});
    t.labels.post = "lead · PID";
    t.labels.reset = "GFORE";
    // The CgLp alone, its shaping filter included, as the reset lead.
    Controller lead = makeCglp(p.cglp);
    lead.shapingFilter = spec.shapingFilter;
    t.lead.reset = lead;
    t.gainRule = "|L_DF(jω_c)| = 1";
    if (spec.parameters.isAuto("gamma")) t.solved["gamma"] = p.cglp.gamma;
    return t;
  }
};

}  // namespace

}  // namespace resetlab

RESETLAB_REGISTER_STRUCTURE(cglp, CglpStructure)
