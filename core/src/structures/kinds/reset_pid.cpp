// SPDX-License-Identifier: GPL-3.0-or-later
/// @file reset_pid.cpp
/// The structure `reset_pid`: the paper's Reset PID (eq. rpid1), Σ_r = 1/(s/(αω_d) + 1) reset with
/// γ, before (or after) Σ_nr = Kp (1 + ω_i/s)(1 + s/ω_d)/(s/ω_l + 1). Its rule (DESIGN §3.5): γ
/// solved for the phase margin (or fixed), Kp for |L_DF(jω_c)| = 1 — or, with gain_rule
/// "match_pid_hf", the paper's theoretical rule for Controller B: Kp raised until the gain at the
/// high-frequency probe equals that of the `reference` PID.
#include "../common_parameters.hpp"
#include "../structure_catalog.hpp"
#include "base/json_object_reader.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/structures/structure_tuning.hpp"

namespace resetlab {

namespace {

const std::string kMatch = "match_pid_hf";

class ResetPidStructure final : public Structure {
public:
  const StructureInfo& info() const override {
    static const StructureInfo i = [] {
      StructureInfo s;
      s.kind = "reset_pid";
      s.name = "Reset PID";
      s.source = "the paper, eq. rpid1";
      s.summary = "The paper's Reset PID (eq. rpid1): Σ_r = 1/(s/(αω_d) + 1) reset with γ, before (or after) "
                 "Σ_nr = Kp (1 + ω_i/s)(1 + s/ω_d)/(s/ω_l + 1).";
      s.order = 10;
      s.nameStem = "reset";
      s.defaultTuningVariables = {"gamma", "alpha", "crossover"};
      s.hasLandscape = true;
      return s;
    }();
    return i;
  }

  const std::vector<ParameterDescriptor>& parameters() const override {
    static const std::vector<ParameterDescriptor> p = [] {
      std::vector<ParameterDescriptor> d{
          detail::crossoverParameter(),
          [] {
            ParameterDescriptor pm = detail::phaseMarginParameter("γ when it is automatic");
            pm.targetOf = "gamma";
            return pm;
          }(),
          detail::integratorRatioParameter(),
          detail::lowPassRatioParameter(),
          detail::derivativeRatioParameter("Derivative corner ω_d = ω_c / ratio in the factor (1 + s/ω_d); the reset "
                                           "element's corner is αω_d. The paper uses 5."),
          detail::alphaParameter("Corner correction α: Σ_r = 1/(s/(αω_d) + 1). Reset moves the corner of the "
                                 "first-order reset element's describing function (the paper's cutoff ratio, Fig. 4); "
                                 "α compensates it. The paper uses α = 0.7."),
          detail::gammaParameter(detail::GammaRule::AutoAllowed,
                                 "Reset factor γ of Σ_r (A_ρ = γ): when the error crosses zero the reset state jumps to "
                                 "x_r⁺ = γ·x_r. γ = 1 is the base linear lag (no reset), γ = 0 full reset, γ → −1 "
                                 "extreme reset. \"auto\": solved so that ∠L_DF(jω_c) = −180° + PM.",
                                 true)};
      ParameterDescriptor rule;
      rule.key = "gain_rule";
      rule.symbol = "Kp rule";
      rule.description = "How Kp is set: |L_DF(jω_c)| = 1 (Controllers A and B as built in the paper's experiment), or "
                         "the paper's theoretical rule for B: Kp raised until the controller gain at the "
                         "high-frequency probe equals the reference PID's.";
      rule.type = ParameterType::Choice;
      rule.choices = {{"crossover", "|L_DF(jω_c)| = 1"}, {kMatch, "match the PID's high-frequency gain"}};
      rule.defaultText = "crossover";
      d.push_back(rule);
      ParameterDescriptor reference;
      reference.key = "reference";
      reference.symbol = "reference";
      reference.description = "The PID whose high-frequency gain Kp matches (gain_rule \"match_pid_hf\").";
      reference.type = ParameterType::Name;
      reference.editable = false;  // the window's Kp rule names the design's PID itself (edited())
      d.push_back(reference);
      ParameterDescriptor placement;
      placement.key = "placement";
      placement.symbol = "Σ_r";
      placement.description = "Where the reset element Σ_r sits. Before Σ_nr (the paper): it resets on the zero "
                              "crossings of e. After: on those of Σ_nr e; the same describing function, other "
                              "harmonics and another reset instant.";
      placement.type = ParameterType::Choice;
      placement.choices = {{"before", "before Σ_nr (eq. rpid1)"}, {"after", "after Σ_nr"}};
      placement.defaultText = "before";
      d.push_back(placement);
      return d;
    }();
    return p;
  }

  void read(detail::ObjectReader& r, ControllerSpec& spec) const override {
    Structure::read(r, spec);
    if (!r.has("reference")) spec.parameters.set("reference", std::string(matches(spec) ? "pid" : ""));
  }

  void write(const ControllerSpec& spec, nlohmann::ordered_json& entry) const override {
    Structure::write(spec, entry);
    if (!matches(spec)) entry.erase("reference");
    if (spec.parameters.text("placement") == "before") entry.erase("placement");
  }

  void validate(const ControllerSpec& spec, const std::string& key, const ControllerLookup& find) const override {
    Structure::validate(spec, key, find);
    if (!matches(spec)) return;
    const std::string ref = spec.parameters.text("reference");
    const ControllerSpec* other = find(ref);
    if (!other || other->kind != "pid")
      throw InputError(key + ".reference must be the name of a pid controller of this design, got '" + ref + "'");
  }

  std::string reference(const ControllerSpec& spec) const override {
    return matches(spec) ? spec.parameters.text("reference") : std::string();
  }

  void edited(ControllerSpec& spec, const std::string& key, const std::vector<ControllerSpec>& design) const override {
    if (key != "gain_rule" || !matches(spec)) return;
    for (const ControllerSpec& other : design)
      if (other.kind == "pid") {
        spec.parameters.set("reference", other.name);
        return;
      }
    throw InputError("the high-frequency gain rule needs a PID controller in the design");
  }

  TunedController tuneChain(const ControllerSpec& spec, const TuningContext& context) const override {
    const double crossover = hzToRadPerSec(spec.crossoverHz);
    const std::optional<TransferFunction>& shaping = spec.shapingFilter;
    const ResetPlacement placement = spec.parameters.text("placement") == "after" ? ResetPlacement::AfterLinearPart
                                                                                  : ResetPlacement::BeforeLinearPart;
    ResetPidParameters p = tuneResetPid(context.plant, crossover, spec.phaseMarginDeg, spec.parameters.number("gamma"),
                                        spec.parameters.number("alpha", 0.7), detail::ratiosOf(spec), placement, shaping)
                               .parameters;
    TunedController t;
    t.gainRule = "|L_DF(jω_c)| = 1";
    if (matches(spec)) {
      const std::string ref = spec.parameters.text("reference");
      const Controller* other = context.tuned(ref);
      if (!other) throw DesignError(spec.name + ": its reference controller '" + ref + "' could not be computed");
      if (shaping) p.kp *= highFrequencyGainFactor(makeResetPid(p, shaping), *other, context.highFrequencyProbe);
      else p = matchHighFrequencyGain(p, *other, context.highFrequencyProbe);
      t.gainRule = "the high-frequency gain of " + ref;
    }
    t.controller = makeResetPid(p, shaping);
    t.kp = p.kp;
    t.gamma = p.gamma;
    t.values = {detail::cornerHz("integrator_hz", "f_i", p.integratorCorner),
                detail::cornerHz("derivative_hz", "f_d", p.derivativeCorner),
                detail::cornerHz("reset_corner_hz", "αf_d", p.alpha * p.derivativeCorner),
                detail::cornerHz("lowpass_hz", "f_l", p.lowPassCorner),
                {"alpha", "α", "", p.alpha, {}},
                {"placement", "placement", "", 0.0, placement == ResetPlacement::BeforeLinearPart ? "before" : "after"}};
    const bool after = placement == ResetPlacement::AfterLinearPart;
    t.labels.pre = "Σ_nr/Kp";
    t.labels.post = after ? "Kp" : "Σ_nr";
    t.labels.reset = "Σ_r";
    // The reset lead Σ_r·(1 + s/ω_d), with the shaping filter in its trigger (Fig. 6).
    Controller lead;
    lead.resetElement = resetElementOf(p);
    lead.linearPart = zero(p.derivativeCorner);
    lead.shapingFilter = shaping;
    t.lead.reset = lead;
    if (spec.parameters.isAuto("gamma")) t.solved["gamma"] = p.gamma;
    return t;
  }

private:
  static bool matches(const ControllerSpec& spec) { return spec.parameters.text("gain_rule") == kMatch; }
};

}  // namespace

}  // namespace resetlab

RESETLAB_REGISTER_STRUCTURE(reset_pid, ResetPidStructure)
