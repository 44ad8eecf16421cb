// SPDX-License-Identifier: GPL-3.0-or-later
/// @file reset_chain.cpp
/// The structure `reset`: any chain C_pre → [R ∥ C_par] → C_pos from its blocks (DESIGN §3.13),
/// each a transfer function or a state-space system, R with its own A_ρ (`reset.A_rho`) or A_ρ = γI.
/// Its rule (tuneResetChain): with A_ρ = γI, γ given or solved for the phase margin on the DF loop
/// continued from the base linear loop; then C_pos scaled by `kp`, or by the factor that makes
/// |L_DF(jω_c)| = 1.
#include <algorithm>

#include "../blocks.hpp"
#include "../common_parameters.hpp"
#include "../structure_catalog.hpp"
#include "base/json_object_reader.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/structures/structure_tuning.hpp"

namespace resetlab {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

ParameterDescriptor block(const std::string& key, const std::string& symbol, const std::string& description,
                          bool required = false) {
  ParameterDescriptor d;
  d.key = key;
  d.symbol = symbol;
  d.description = description;
  d.type = ParameterType::Block;
  d.required = required;
  return d;
}

// R's state-space form with A_ρ: the given matrix, or γI.
ResetElement resetOf(const ControllerSpec& spec, double gamma) {
  const StateSpace r = stateSpaceOf(*spec.parameters.block("reset"));
  const Eigen::Index n = r.A.rows();
  const Eigen::MatrixXd* rho = spec.parameters.matrix("A_rho");
  return resetElement(r.A, r.B, r.C, r.D, rho ? *rho : Eigen::MatrixXd(gamma * Eigen::MatrixXd::Identity(n, n)));
}

class ResetChainStructure final : public Structure {
public:
  const StructureInfo& info() const override {
    static const StructureInfo i = [] {
      StructureInfo s;
      s.kind = "reset";
      s.name = "General reset chain";
      s.source = "DESIGN §3.13";
      s.summary = "A general chain C_pre → [R ∥ C_par] → C_pos with its blocks and A_ρ from the design file.";
      s.order = 100;
      s.choosable = false;
      s.gainName = "Factor on C_pos";
      return s;
    }();
    return i;
  }

  const std::vector<ParameterDescriptor>& parameters() const override {
    static const std::vector<ParameterDescriptor> p = [] {
      ParameterDescriptor kp;
      kp.key = "kp";
      kp.symbol = "k";
      kp.description = "A fixed factor on C_pos, or \"auto\": the factor that makes |L_DF(jω_c)| = 1.";
      kp.range = {0.0, kInf, false, false};
      kp.autoAllowed = true;
      kp.editable = false;
      ParameterDescriptor gamma = detail::gammaParameter(
          detail::GammaRule::AutoAllowed,
          "A_ρ = γI on R's states when reset.A_rho is not given; \"auto\": solved for the phase margin.", true);
      gamma.tuningName.clear();
      ParameterDescriptor rho;
      rho.key = "A_rho";
      rho.symbol = "A_ρ";
      rho.description = "R's reset matrix on its states (written inside the reset block); absent: γI.";
      rho.type = ParameterType::Matrix;
      return std::vector<ParameterDescriptor>{
          detail::crossoverParameter(),
          detail::phaseMarginParameter("γ when it is automatic (A_ρ = γI)"),
          kp,
          gamma,
          block("pre", "C_pre", "The block before the reset element and C_par (1 if absent)."),
          block("reset", "R", "The reset element's base linear system; its states are reset by A_ρ.", true),
          rho,
          block("parallel", "C_par", "The linear block beside R (0 if absent)."),
          block("post", "C_pos", "The block after R + C_par, which the gain multiplies (1 if absent)."),
      };
    }();
    return p;
  }

  void read(detail::ObjectReader& r, ControllerSpec& spec) const override {
    if (!r.has("reset")) r.error(r.key("reset"), "present for a controller of kind reset (its reset element R)", "nothing");
    std::optional<Eigen::MatrixXd> rho;
    spec.parameters.set("reset", detail::readBlock(r.raw("reset"), r.key("reset"), r.source(), "A_rho", &rho));
    if (rho) spec.parameters.set("A_rho", *rho);
    for (const char* k : {"pre", "parallel", "post"})
      if (r.has(k)) spec.parameters.set(k, detail::readBlock(r.raw(k), r.key(k), r.source()));
    for (const char* k : {"crossover_hz", "phase_margin_deg", "kp", "gamma"}) readParameter(r, spec, *parameter(k));
  }

  void write(const ControllerSpec& spec, nlohmann::ordered_json& o) const override {
    o["crossover_hz"] = spec.crossoverHz;
    o["phase_margin_deg"] = spec.phaseMarginDeg;
    const std::optional<double> kp = spec.parameters.number("kp");
    o["kp"] = kp ? nlohmann::ordered_json(*kp) : nlohmann::ordered_json("auto");
    const Eigen::MatrixXd* rho = spec.parameters.matrix("A_rho");
    if (!rho) {
      const std::optional<double> g = spec.parameters.number("gamma");
      o["gamma"] = g ? nlohmann::ordered_json(*g) : nlohmann::ordered_json("auto");
    }
    if (const LinearBlock* b = spec.parameters.block("pre")) o["pre"] = detail::blockJson(*b);
    if (const LinearBlock* b = spec.parameters.block("reset")) {
      nlohmann::ordered_json reset = detail::blockJson(*b);
      if (rho) reset["A_rho"] = detail::matrixJson(*rho);
      o["reset"] = reset;
    }
    if (const LinearBlock* b = spec.parameters.block("parallel")) o["parallel"] = detail::blockJson(*b);
    if (const LinearBlock* b = spec.parameters.block("post")) o["post"] = detail::blockJson(*b);
  }

  void validate(const ControllerSpec& spec, const std::string& key, const ControllerLookup& find) const override {
    Structure::validate(spec, key, find);
    const LinearBlock& reset = *spec.parameters.block("reset");
    const int n = orderOf(reset);
    const std::optional<double> gamma = spec.parameters.number("gamma");
    const std::optional<double> kp = spec.parameters.number("kp");
    if (const Eigen::MatrixXd* rho = spec.parameters.matrix("A_rho")) {
      detail::checkMatrix(key + ".reset.A_rho", *rho, n, n);
      if (gamma)
        throw InputError(key + ".gamma must be absent when reset.A_rho is given (A_rho sets the reset), got " +
                         formatNumber(*gamma));
    } else if (!gamma && kp) {
      throw InputError(key + ".kp must be \"auto\" when gamma is \"auto\" (the phase margin is taken at crossover_hz), got " +
                       formatNumber(*kp));
    }
    // The describing function is that of R's periodic steady state: a state of R that grows between
    // resets has none, and e^{A_R π/ω} overflows (DESIGN §3.2).
    const Eigen::MatrixXd aR = stateSpaceOf(reset).A;
    if (aR.size() > 0) {
      const double fastestGrowth = aR.eigenvalues().real().maxCoeff();
      if (fastestGrowth > 1e-9 * std::max(1.0, aR.cwiseAbs().maxCoeff()))
        throw InputError(key + (std::holds_alternative<StateSpace>(reset) ? ".reset.A" : ".reset.den") +
                         " must be a stable or integrating reset element (poles with real part <= 0), got a pole with "
                         "real part " + formatNumber(fastestGrowth));
    }
  }

  TunedController tuneChain(const ControllerSpec& spec, const TuningContext& context) const override {
    Controller blocks;
    blocks.resetElement = resetOf(spec, 1.0);
    const Parameters& q = spec.parameters;
    if (const LinearBlock* b = q.block("pre")) blocks.pre = transferFunctionOf(*b);
    if (const LinearBlock* b = q.block("parallel")) blocks.parallel = transferFunctionOf(*b);
    if (const LinearBlock* b = q.block("post")) blocks.linearPart = transferFunctionOf(*b);
    blocks.shapingFilter = spec.shapingFilter;
    const ResetChainTuning chain = tuneResetChain(blocks, context.plant, hzToRadPerSec(spec.crossoverHz),
                                                  spec.phaseMarginDeg, !q.matrix("A_rho"), q.number("gamma"), q.number("kp"));
    TunedController t;
    t.controller = chain.controller;
    t.kp = chain.kp;
    t.gamma = chain.gamma;
    t.gainRule = q.number("kp") ? "fixed" : "|L_DF(jω_c)| = 1";
    // The lead is the [R ∥ C_par] block.
    Controller lead = chain.controller;
    lead.pre = tf({1.0}, {1.0});
    lead.linearPart = tf({1.0}, {1.0});
    t.lead.reset = lead;
    if (spec.parameters.isAuto("gamma") && chain.gamma) t.solved["gamma"] = *chain.gamma;
    if (spec.parameters.isAuto("kp")) t.solved["kp"] = chain.kp;
    return t;
  }

};

}  // namespace

}  // namespace resetlab

RESETLAB_REGISTER_STRUCTURE(reset_chain, ResetChainStructure)
