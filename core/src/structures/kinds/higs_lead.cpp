// SPDX-License-Identifier: GPL-3.0-or-later
/// @file higs_lead.cpp
/// The structure `higs_lead`: the series PID with a HIGS-based phase-lead element, a CgLp-like
/// "constant gain, lead phase" block built on a HIGS instead of a GFORE (DESIGN §3.19):
///   HIGS(ω_h, k_h) · (s/ω_l + 1)/(s/ω_t + 1),  ω_l = ω_h/k_h,
/// added to the PID of eq. pid1. The HIGS is a low-pass: the gain k_h below ω_h/k_h, and above it
/// the Clegg-like DF (ω_h/ω)(4/π − j), which lags by 38.1° where a linear low-pass lags by 90°; the
/// lead's zero at that corner turns it into a phase lead at almost constant gain. Chain: C_pre = 1,
/// R = the HIGS, C_par = 0, C_pos = the lead · the PID. Its rule (tunePidAround): the element's DF
/// phase at ω_c from ω_h = ω_c/higs_ratio, the PID's linear lead for the rest of the phase margin,
/// Kp for |L_DF(jω_c)| = 1. The loop seen from the HIGS with its output set to zero is open, and
/// the PID's integrator makes it marginally stable: the circle criterion cannot certify it.
#include "../common_parameters.hpp"
#include "../structure_catalog.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/structures/structure_tuning.hpp"

namespace resetlab {

namespace {

// The HIGS lead of the file comment.
Controller higsLead(double crossover, double higsRatio, double sectorGain, double tamingRatio) {
  Controller c;
  c.higs = higs(crossover / higsRatio, sectorGain);
  c.linearPart = lead(c.higs->integratorGain / sectorGain, tamingRatio * crossover);
  return c;
}

class HigsLeadStructure final : public Structure {
public:
  const StructureInfo& info() const override {
    static const StructureInfo i = [] {
      StructureInfo s;
      s.kind = "higs_lead";
      s.name = "PID + HIGS lead";
      s.source = "van den Eijnden, Heertjes, Heemels, Nijmeijer 2020";
      s.summary = "The PID with a HIGS-based phase lead: HIGS(ω_h, k_h) · (s/ω_l + 1)/(s/ω_t + 1), ω_l = ω_h/k_h, a "
                  "CgLp-like lead at almost constant gain whose nonlinearity never jumps.";
      s.hasTrigger = false;
      s.order = 45;
      s.nameStem = "higs_lead";
      return s;
    }();
    return i;
  }

  const std::vector<ParameterDescriptor>& parameters() const override {
    static const std::vector<ParameterDescriptor> p = [] {
      const ParameterDescriptor k = detail::higsGainParameter(
          "The HIGS's sector gain k_h (the lead's zero sits at its corner ω_h/k_h): its output stays between 0 and "
          "k_h e.",
          1.0, 10.0);
      return std::vector<ParameterDescriptor>{
          detail::crossoverParameter(),
          detail::phaseMarginParameter("the PID's linear lead, after the HIGS lead's phase"),
          detail::integratorRatioParameter(),
          detail::lowPassRatioParameter(),
          detail::ratioParameter("higs_ratio", "ω_c/ω_h", 5.0, 50.0,
                "HIGS lead: the HIGS's integrator gain ω_h = ω_c / ratio; the element's DF phase lead at ω_c grows with "
                "it."),
          k,
          detail::ratioParameter("taming_ratio", "ω_t/ω_c", 10.0, 100.0,
                "HIGS lead: the taming pole ω_t = ratio · ω_c of its lead (s/ω_l + 1)/(s/ω_t + 1)."),
      };
    }();
    return p;
  }

  TunedController tuneChain(const ControllerSpec& spec, const TuningContext& context) const override {
    const double crossover = hzToRadPerSec(spec.crossoverHz);
    const Parameters& q = spec.parameters;
    const Controller element =
        higsLead(crossover, q.number("higs_ratio", 5.0), q.number("higs_gain", 1.0), q.number("taming_ratio", 10.0));
    const PidParameters pid = tunePidAround(context.plant, crossover, spec.phaseMarginDeg, detail::ratiosOf(spec), element,
                                            "PID + HIGS lead");
    TunedController t;
    t.controller = element;
    t.controller.linearPart = element.linearPart * makePid(pid).linearPart;
    t.kp = pid.kp;
    t.values = detail::pidCorners(pid);
    t.values.push_back({"higs.omega_h", "HIGS ω_h", "rad/s", element.higs->integratorGain, {}});
    t.values.push_back({"higs.k_h", "HIGS k_h", "", element.higs->sectorGain, {}});
    t.values.push_back(detail::cornerHz("higs.lead_corner_hz", "HIGS lead f_l", element.higs->integratorGain / element.higs->sectorGain));
    t.values.push_back(detail::cornerHz("higs.taming_hz", "HIGS lead f_t", q.number("taming_ratio", 10.0) * crossover));
    t.labels.reset = "HIGS";
    t.labels.post = "lead · PID";
    t.lead.reset = element;
    t.gainRule = "|L_DF(jω_c)| = 1";
    return t;
  }
};

}  // namespace

}  // namespace resetlab

RESETLAB_REGISTER_STRUCTURE(higs_lead, HigsLeadStructure)
