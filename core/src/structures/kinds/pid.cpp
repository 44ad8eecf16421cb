// SPDX-License-Identifier: GPL-3.0-or-later
/// @file pid.cpp
/// The structure `pid`: the paper's series PID (eq. pid1), the linear baseline,
///   C(s) = Kp (1 + ω_i/s)(s/ω_d + 1)/(s/ω_t + 1) · 1/(s/ω_l + 1),
/// tuned by the paper's rule (tunePid, DESIGN §3.5): the lead centred on ω_c for the phase margin,
/// Kp for |L(jω_c)| = 1.
#include "../common_parameters.hpp"
#include "../structure_catalog.hpp"
#include "resetlab/base/units.hpp"

namespace resetlab {

namespace {

class PidStructure final : public Structure {
public:
  const StructureInfo& info() const override {
    static const StructureInfo i = [] {
      StructureInfo s;
      s.kind = "pid";
      s.name = "PID";
      s.source = "the paper, eq. pid1";
      s.summary = "Series PID (eq. pid1): Kp (1 + ω_i/s)(s/ω_d + 1)/(s/ω_t + 1) · 1/(s/ω_l + 1), no reset.";
      s.order = 0;
      s.hasResetElement = false;
      s.nameStem = "pid";
      return s;
    }();
    return i;
  }

  const std::vector<ParameterDescriptor>& parameters() const override {
    static const std::vector<ParameterDescriptor> p{
        detail::crossoverParameter(),
        detail::phaseMarginParameter("the lead (s/ω_d + 1)/(s/ω_t + 1) centred on ω_c"),
        detail::integratorRatioParameter(),
        detail::lowPassRatioParameter(),
    };
    return p;
  }

  TunedController tuneChain(const ControllerSpec& spec, const TuningContext& context) const override {
    const PidParameters p =
        tunePid(context.plant, hzToRadPerSec(spec.crossoverHz), spec.phaseMarginDeg, detail::ratiosOf(spec)).parameters;
    TunedController t;
    t.controller = makePid(p);
    t.kp = p.kp;
    t.values = detail::pidCorners(p);
    t.labels.post = "PID";
    t.lead.linear = lead(p.derivativeCorner, p.tamingCorner);
    t.gainRule = "|L(jω_c)| = 1";
    return t;
  }
};

}  // namespace

}  // namespace resetlab

RESETLAB_REGISTER_STRUCTURE(pid, PidStructure)
