// SPDX-License-Identifier: GPL-3.0-or-later
/// @file cglp_second_order.cpp
/// The structure `cglp_second_order`: the series PID of eq. pid1 with a second-order CgLp
/// (Saikumar, Valério, HosseinNia 2019, built on the SORE of sore.cpp),
///   C_L(s) = [ω_n²/(s² + 2ζω_n s + ω_n²)]_γ · (s²/ω_r² + 2ζ s/ω_r + 1)/(s/ω_t + 1)²,
/// ω_n = αω_r, ω_r = ω_c/reset_ratio, ω_t = taming_ratio·ω_c, both SORE states reset by γ. Its DF
/// comes from the general HOSIDF (two-state A_ρ). Rule, as for cglp: γ solved for the CgLp's DF
/// phase at ω_c (or fixed), the PID's lead for the rest of the phase margin, Kp for
/// |L_DF(jω_c)| = 1.
#include <cmath>

#include "../common_parameters.hpp"
#include "../structure_catalog.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/structures/structure_registry.hpp"
#include "resetlab/structures/structure_tuning.hpp"

namespace resetlab {

namespace {

// The second-order CgLp at ω_c (rad/s) with reset factor γ.
Controller secondOrderCglp(double resetCorner, double alpha, double zeta, double taming, double gamma,
                           const std::optional<TransferFunction>& shaping) {
  Controller c;
  c.resetElement = soreElement(alpha * resetCorner, zeta, gamma, "alpha", "sore_damping");
  c.linearPart = tf({1.0 / (resetCorner * resetCorner), 2.0 * zeta / resetCorner, 1.0}, {1.0}) *
                 tf({1.0}, {1.0 / (taming * taming), 2.0 / taming, 1.0});
  c.shapingFilter = shaping;
  return c;
}

class CglpSecondOrderStructure final : public Structure {
public:
  const StructureInfo& info() const override {
    static const StructureInfo i = [] {
      StructureInfo s;
      s.kind = "cglp_second_order";
      s.name = "PID + second-order CgLp";
      s.source = "Saikumar, Valério, HosseinNia 2019";
      s.summary = "The PID with a second-order CgLp: [ω_n²/(s² + 2ζω_n s + ω_n²)]_γ · (s²/ω_r² + 2ζs/ω_r + 1)/(s/ω_t + 1)², "
                  "ω_n = αω_r, a SORE whose two states reset by γ; γ is solved for the CgLp's phase at ω_c.";
      s.order = 22;
      s.nameStem = "cglp2";
      return s;
    }();
    return i;
  }

  const std::vector<ParameterDescriptor>& parameters() const override {
    static const std::vector<ParameterDescriptor> p = [] {
      // The CgLp's phase target, as the first-order CgLp (kind cglp) describes it.
      ParameterDescriptor phase = *structureOf("cglp").parameter("cglp_phase_deg");
      phase.description = "The second-order CgLp's describing-function phase at ω_c: with γ automatic, γ is solved "
                          "for it and the PID's linear lead supplies the rest of the phase margin.";
      return std::vector<ParameterDescriptor>{
          detail::crossoverParameter(),
          detail::phaseMarginParameter("the PID's linear lead, after the CgLp's phase"),
          detail::integratorRatioParameter(),
          detail::lowPassRatioParameter(),
          detail::alphaParameter("Corner correction α of the SORE: its natural frequency is ω_n = αω_r."),
          detail::positiveParameter("sore_damping", "ζ", 0.7, 0.1, 2.0, "The damping ζ of the SORE and of the CgLp's second-order lead."),
          detail::gammaParameter(detail::GammaRule::AutoAllowed,
                                 "Reset factor γ of both SORE states. \"auto\": solved for the CgLp's phase at ω_c.",
                                 false),
          phase,
          detail::positiveParameter("reset_ratio", "ω_c/ω_r", 5.0, 1.5, 50.0,
                   "ω_r = ω_c / ratio is the corner of the CgLp's lead; the SORE's natural frequency is αω_r."),
          detail::positiveParameter("taming_ratio", "ω_t/ω_c", 10.0, 2.0, 100.0,
                   "The double taming pole ω_t = ratio · ω_c of the CgLp's lead."),
      };
    }();
    return p;
  }

  TunedController tuneChain(const ControllerSpec& spec, const TuningContext& context) const override {
    const double crossover = hzToRadPerSec(spec.crossoverHz);
    const Parameters& q = spec.parameters;
    const double wr = crossover / q.number("reset_ratio", 5.0), wt = q.number("taming_ratio", 10.0) * crossover;
    const double alpha = q.number("alpha", 0.7), zeta = q.number("sore_damping", 0.7);
    const auto cglp = [&](double gamma) { return secondOrderCglp(wr, alpha, zeta, wt, gamma, spec.shapingFilter); };
    double gamma = 0.0;
    if (q.isAuto("gamma")) {
      gamma = solveGamma([&](double g) { return radToDeg(std::arg(controllerResponse(cglp(g), crossover))); },
                         q.number("cglp_phase_deg", 20.0), "PID + second-order CgLp: no γ gives the CgLp's phase");
    } else {
      gamma = q.number("gamma", 0.0);
    }
    const Controller block = cglp(gamma);
    const PidParameters pid = tunePidAround(context.plant, crossover, spec.phaseMarginDeg, detail::ratiosOf(spec), block,
                                            "PID + second-order CgLp");
    TunedController t;
    t.controller = block;
    t.controller.linearPart = block.linearPart * makePid(pid).linearPart;
    t.kp = pid.kp;
    t.gamma = gamma;
    t.values = detail::pidCorners(pid);
    t.values.push_back(detail::cornerHz("cglp.reset_corner_hz", "CgLp f_r", wr));
    t.values.push_back(detail::cornerHz("cglp.sore_natural_hz", "SORE f_n", alpha * wr));
    t.values.push_back(detail::cornerHz("cglp.taming_hz", "CgLp f_t", wt));
    t.values.push_back({"cglp.sore_damping", "SORE ζ", "", zeta, {}});
    t.labels.reset = "SORE";
    t.labels.post = "2nd-order lead · PID";
    t.lead.reset = block;
    t.gainRule = "|L_DF(jω_c)| = 1";
    if (q.isAuto("gamma")) t.solved["gamma"] = gamma;
    return t;
  }
};

}  // namespace

}  // namespace resetlab

RESETLAB_REGISTER_STRUCTURE(cglp_second_order, CglpSecondOrderStructure)
