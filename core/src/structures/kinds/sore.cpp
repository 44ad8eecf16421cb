// SPDX-License-Identifier: GPL-3.0-or-later
/// @file sore.cpp
/// The structure `sore`: the Reset PID of eq. rpid1 with a second-order reset element (SORE,
/// Hazeleger, Heertjes, Nijmeijer 2016) in place of its GFORE,
///   C(s) = [ω_n²/(s² + 2ζω_n s + ω_n²)]_γ · Kp (1 + ω_i/s)(s²/ω_d² + 2ζ s/ω_d + 1)/(s/ω_l + 1)²,
/// ω_n = (ω_n/ω_d)·ω_d, ω_d = ω_c/derivative_ratio, both SORE states reset by γ. Its base linear
/// part (γ = 1) is a second-order lag–lead; its DF comes from the general HOSIDF (two-state A_ρ).
/// Rule: γ solved for the phase margin (or fixed), Kp for |L_DF(jω_c)| = 1, as for reset_pid.
#include "../common_parameters.hpp"
#include "../structure_catalog.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/structures/structure_tuning.hpp"

namespace resetlab {

namespace {

class SoreStructure final : public Structure {
public:
  const StructureInfo& info() const override {
    static const StructureInfo i = [] {
      StructureInfo s;
      s.kind = "sore";
      s.name = "Reset PID with a SORE";
      s.source = "Hazeleger, Heertjes, Nijmeijer 2016";
      s.summary = "The Reset PID with a second-order reset element: [ω_n²/(s² + 2ζω_n s + ω_n²)]_γ (both states "
                  "reset by γ) · Kp (1 + ω_i/s)(s²/ω_d² + 2ζs/ω_d + 1)/(s/ω_l + 1)²; γ is solved for the phase margin.";
      s.order = 15;
      s.defaultTuningVariables = {"gamma", "sore_natural_ratio", "crossover"};
      return s;
    }();
    return i;
  }

  const std::vector<ParameterDescriptor>& parameters() const override {
    static const std::vector<ParameterDescriptor> p = [] {
      ParameterDescriptor pm = detail::phaseMarginParameter("γ when it is automatic");
      pm.targetOf = "gamma";
      return std::vector<ParameterDescriptor>{
          detail::crossoverParameter(),
          pm,
          detail::integratorRatioParameter(),
          detail::lowPassRatioParameter(),
          detail::derivativeRatioParameter("ω_d = ω_c / ratio: the corner of the second-order lead "
                                           "(s²/ω_d² + 2ζs/ω_d + 1) after the SORE."),
          detail::positiveParameter("sore_natural_ratio", "ω_n/ω_d", 0.7, 0.2, 3.0,
                   "The SORE's natural frequency ω_n relative to ω_d (the second-order form of the Reset PID's α)."),
          detail::positiveParameter("sore_damping", "ζ", 0.7, 0.1, 2.0,
                   "The damping ζ of the SORE and of the lead that follows it."),
          detail::gammaParameter(detail::GammaRule::AutoAllowed,
                                 "Reset factor γ of both SORE states (A_ρ = γI₂). \"auto\": solved so that "
                                 "∠L_DF(jω_c) = −180° + PM.",
                                 true),
      };
    }();
    return p;
  }

  TunedController tuneChain(const ControllerSpec& spec, const TuningContext& context) const override {
    const double crossover = hzToRadPerSec(spec.crossoverHz);
    const TuningRatios ratios = detail::ratiosOf(spec);
    const Parameters& q = spec.parameters;
    const double wd = crossover / ratios.derivative, wi = crossover / ratios.integrator, wl = ratios.lowPass * crossover;
    const double wn = q.number("sore_natural_ratio", 0.7) * wd, zeta = q.number("sore_damping", 0.7);
    Controller blocks;
    blocks.resetElement = soreElement(wn, zeta, 1.0, "sore_natural_ratio", "sore_damping");
    blocks.linearPart = tf({1.0, wi}, {1.0, 0.0}) * tf({1.0 / (wd * wd), 2.0 * zeta / wd, 1.0}, {1.0}) *
                        tf({1.0}, {1.0 / (wl * wl), 2.0 / wl, 1.0});
    blocks.shapingFilter = spec.shapingFilter;
    const ResetChainTuning r =
        tuneResetChain(blocks, context.plant, crossover, spec.phaseMarginDeg, true, q.number("gamma"), std::nullopt);
    TunedController t;
    t.controller = r.controller;
    t.kp = r.kp;
    t.gamma = r.gamma;
    t.values = {detail::cornerHz("integrator_hz", "f_i", wi), detail::cornerHz("derivative_hz", "f_d", wd),
                detail::cornerHz("lowpass_hz", "f_l", wl), detail::cornerHz("sore.natural_hz", "SORE f_n", wn),
                {"sore.damping", "SORE ζ", "", zeta, {}}};
    t.labels.reset = "SORE";
    t.labels.post = "Σ_nr";
    Controller element;
    element.resetElement = r.controller.resetElement;
    element.linearPart = tf({1.0}, {1.0});
    element.shapingFilter = spec.shapingFilter;
    t.lead.reset = element;
    t.gainRule = "|L_DF(jω_c)| = 1";
    if (q.isAuto("gamma") && r.gamma) t.solved["gamma"] = *r.gamma;
    return t;
  }
};

}  // namespace

}  // namespace resetlab

RESETLAB_REGISTER_STRUCTURE(sore, SoreStructure)
