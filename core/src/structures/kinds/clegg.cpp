// SPDX-License-Identifier: GPL-3.0-or-later
/// @file clegg.cpp
/// The structure `clegg`: the series PID whose integrator is a Clegg integrator (Clegg 1958),
///   C(s) = Kp (1 + ω_i[1/s]_γ)(s/ω_d + 1)/(s/ω_t + 1) · 1/(s/ω_l + 1),
/// tuned as the PID (tuneCleggPid) with the reset integrator's DF phase in place of the lag's.
#include "../common_parameters.hpp"
#include "../structure_catalog.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/structures/structure_tuning.hpp"

namespace resetlab {

namespace {

class CleggStructure final : public Structure {
public:
  const StructureInfo& info() const override {
    static const StructureInfo i = [] {
      StructureInfo s;
      s.kind = "clegg";
      s.name = "PID + Clegg integrator";
      s.source = "Clegg 1958";
      s.summary = "The PID whose integrator is a Clegg integrator: Kp (1 + ω_i[1/s]_γ) · lead · LPF; γ = 1 is the "
                 "linear PID.";
      s.order = 30;
      return s;
    }();
    return i;
  }

  const std::vector<ParameterDescriptor>& parameters() const override {
    static const std::vector<ParameterDescriptor> p{
        detail::crossoverParameter(),
        detail::phaseMarginParameter("the PID's linear lead, after the Clegg integrator's phase"),
        detail::integratorRatioParameter(),
        detail::lowPassRatioParameter(),
        detail::gammaParameter(detail::GammaRule::NumberOnly,
                               "Reset factor γ of the Clegg integrator ω_i[1/s]_γ: γ = 0 is Clegg's, γ = 1 the linear "
                               "integrator.",
                               false, 0.0),
    };
    return p;
  }

  TunedController tuneChain(const ControllerSpec& spec, const TuningContext& context) const override {
    const CleggPidParameters p = tuneCleggPid(context.plant, hzToRadPerSec(spec.crossoverHz), spec.phaseMarginDeg,
                                              detail::ratiosOf(spec), spec.parameters.number("gamma", 0.0),
                                              spec.shapingFilter);
    TunedController t;
    t.controller = makeCleggPid(p);
    t.kp = p.pid.kp;
    t.gamma = p.gamma;
    t.values = detail::pidCorners(p.pid);
    t.labels.parallel = "1";
    t.labels.post = "PD · LPF";
    t.labels.reset = "Clegg";
    t.lead.linear = lead(p.pid.derivativeCorner, p.pid.tamingCorner);
    t.gainRule = "|L_DF(jω_c)| = 1";
    return t;
  }
};

}  // namespace

}  // namespace resetlab

RESETLAB_REGISTER_STRUCTURE(clegg, CleggStructure)
