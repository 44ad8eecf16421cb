// SPDX-License-Identifier: GPL-3.0-or-later
/// @file pci.cpp
/// The structure `pci`: the series PID whose integrator is a PCI, a partially reset Clegg
/// integrator (Beker, Hollot, Chen, Chait 2001),
///   C(s) = Kp (1 + ω_i(p[1/s]₀ + (1 − p)/s))(s/ω_d + 1)/(s/ω_t + 1) · 1/(s/ω_l + 1),
/// tuned as the PID (tunePciPid) with the PCI's DF phase in place of the lag's.
#include "../common_parameters.hpp"
#include "../structure_catalog.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/structures/structure_tuning.hpp"

namespace resetlab {

namespace {

class PciStructure final : public Structure {
public:
  const StructureInfo& info() const override {
    static const StructureInfo i = [] {
      StructureInfo s;
      s.kind = "pci";
      s.name = "PID + PCI";
      s.source = "Beker, Hollot, Chen, Chait 2001";
      s.summary = "The PID whose integrator is a PCI: Kp (1 + ω_i(p[1/s]₀ + (1 − p)/s)) · lead · LPF; p = 0 is the "
                 "linear PID, p = 1 the Clegg integrator.";
      s.order = 40;
      return s;
    }();
    return i;
  }

  const std::vector<ParameterDescriptor>& parameters() const override {
    static const std::vector<ParameterDescriptor> p = [] {
      ParameterDescriptor weight;
      weight.key = "pci_weight";
      weight.symbol = "p";
      weight.description = "PCI weight p: the integrator is p[1/s]₀ + (1 − p)/s, a Clegg path reset to zero next to a "
                           "linear one. p = 0 is the linear PID, p = 1 the Clegg integrator.";
      weight.range = {0.0, 1.0, true, true};
      weight.defaultValue = 0.5;
      weight.sliderLow = 0.0;
      weight.sliderHigh = 1.0;
      weight.decimals = 3;
      weight.tuningName = "pci_weight";
      weight.tuningBounds = [](double, double) { return std::pair{0.0, 1.0}; };
      return std::vector<ParameterDescriptor>{
          detail::crossoverParameter(),
          detail::phaseMarginParameter("the PID's linear lead, after the PCI's phase"),
          detail::integratorRatioParameter(),
          detail::lowPassRatioParameter(),
          weight,
      };
    }();
    return p;
  }

  TunedController tuneChain(const ControllerSpec& spec, const TuningContext& context) const override {
    const PciPidParameters p = tunePciPid(context.plant, hzToRadPerSec(spec.crossoverHz), spec.phaseMarginDeg,
                                          detail::ratiosOf(spec), spec.parameters.number("pci_weight", 0.5),
                                          spec.shapingFilter);
    TunedController t;
    t.controller = makePciPid(p);
    t.kp = p.pid.kp;
    t.values = detail::pidCorners(p.pid);
    t.values.push_back({"pci_weight", "p", "", p.p, {}});
    t.labels.parallel = "1 + (1−p)ω_i/s";
    t.labels.post = "PD · LPF";
    t.labels.reset = "PCI";
    t.lead.linear = lead(p.pid.derivativeCorner, p.pid.tamingCorner);
    t.gainRule = "|L_DF(jω_c)| = 1";
    return t;
  }
};

}  // namespace

}  // namespace resetlab

RESETLAB_REGISTER_STRUCTURE(pci, PciStructure)
