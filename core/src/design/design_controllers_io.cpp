// SPDX-License-Identifier: GPL-3.0-or-later
/// @file design_controllers_io.cpp
/// The controller entries of a design file: the paper's kinds (pid, reset_pid) as they always
/// were, and the structures of DESIGN §3.13 (cglp, clegg, pci, reset) with their blocks, each
/// with an optional shaping_filter. Blocks are transfer functions {"num": [...], "den": [...]}
/// (highest power first) or state-space systems {"A": [[...]], "B": ..., "C": ..., "D": ...}
/// (matrices as arrays of rows; a plain list is a column for B, a row otherwise; a number is 1×1).
#include "design_controllers_io.hpp"

#include <string>
#include <vector>

namespace resetlab::detail {

namespace {

using ordered = nlohmann::ordered_json;

enum class Flat { Row, Column };

// The number at `v`, or an error naming `key`.
double numberAt(const ObjectReader& r, const json& v, const std::string& key) {
  if (!v.is_number()) r.error(key, "a number", typeName(v));
  return v.get<double>();
}

Eigen::MatrixXd readMatrix(const ObjectReader& r, const json& v, const std::string& key, Flat flat) {
  if (v.is_number()) return Eigen::MatrixXd::Constant(1, 1, v.get<double>());
  if (!v.is_array()) r.error(key, "a matrix (an array of rows, a list or a number)", typeName(v));
  if (v.empty()) return Eigen::MatrixXd::Zero(0, 0);
  if (!v[0].is_array()) {  // a plain list
    Eigen::MatrixXd m(flat == Flat::Row ? 1 : static_cast<Eigen::Index>(v.size()),
                      flat == Flat::Row ? static_cast<Eigen::Index>(v.size()) : 1);
    for (std::size_t i = 0; i < v.size(); ++i)
      m(static_cast<Eigen::Index>(i)) = numberAt(r, v[i], key + "[" + std::to_string(i) + "]");
    return m;
  }
  const std::size_t cols = v[0].size();
  Eigen::MatrixXd m(static_cast<Eigen::Index>(v.size()), static_cast<Eigen::Index>(cols));
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string row = key + "[" + std::to_string(i) + "]";
    if (!v[i].is_array()) r.error(row, "a row (an array of numbers)", typeName(v[i]));
    if (v[i].size() != cols)
      r.error(row, "a row of " + std::to_string(cols) + " numbers like the first", std::to_string(v[i].size()) + " numbers");
    for (std::size_t j = 0; j < cols; ++j)
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          numberAt(r, v[i][j], row + "[" + std::to_string(j) + "]");
  }
  return m;
}

Polynomial readPolynomial(const ObjectReader& r, const json& v, const std::string& key) {
  if (v.is_number()) return {v.get<double>()};
  if (!v.is_array() || v.empty()) r.error(key, "a list of coefficients, highest power first", v.is_array() ? "an empty list" : typeName(v));
  Polynomial p;
  for (std::size_t i = 0; i < v.size(); ++i) p.push_back(numberAt(r, v[i], key + "[" + std::to_string(i) + "]"));
  return p;
}

TransferFunction readTransferFunction(ObjectReader& b) {
  if (!b.has("num") || !b.has("den")) b.error(b.key("num"), "given with den (a transfer function {\"num\", \"den\"})", "only one of them");
  TransferFunction g{readPolynomial(b, b.raw("num"), b.key("num")), readPolynomial(b, b.raw("den"), b.key("den"))};
  // Leading zeros dropped, as tf() stores them; a zero denominator is left for validate().
  const auto trim = [](Polynomial& p) {
    while (p.size() > 1 && p.front() == 0.0) p.erase(p.begin());
  };
  trim(g.num);
  trim(g.den);
  return g;
}

// A block: a transfer function or a state-space system. `extra` names a key the caller reads
// itself from the same object (the reset block's A_rho).
LinearBlock readBlock(const json& v, const std::string& key, const std::string& source, const char* extra = nullptr,
                      std::optional<Eigen::MatrixXd>* extraMatrix = nullptr) {
  ObjectReader b(v, key, source);
  const bool isTf = b.has("num") || b.has("den");
  const bool isSs = b.has("A") || b.has("B") || b.has("C") || b.has("D");
  if (isTf == isSs)
    b.error(key, "a transfer function {\"num\", \"den\"} or a state-space system {\"A\", \"B\", \"C\", \"D\"}",
            isTf ? "keys of both" : "neither");
  if (extra && b.has(extra)) *extraMatrix = readMatrix(b, b.raw(extra), b.key(extra), Flat::Row);
  LinearBlock block;
  if (isTf) {
    block = readTransferFunction(b);
  } else {
    for (const char* k : {"A", "B", "C"})
      if (!b.has(k)) b.error(b.key(k), "present in a state-space block", "nothing");
    StateSpace s;
    s.A = readMatrix(b, b.raw("A"), b.key("A"), Flat::Row);
    s.B = readMatrix(b, b.raw("B"), b.key("B"), Flat::Column);
    s.C = readMatrix(b, b.raw("C"), b.key("C"), Flat::Row);
    s.D = b.has("D") ? readMatrix(b, b.raw("D"), b.key("D"), Flat::Row) : Eigen::MatrixXd::Zero(1, 1);
    if (s.A.size() == 0) {  // a static gain: no states, B 0×1 and C 1×0
      if (s.B.size() == 0) s.B.resize(0, 1);
      if (s.C.size() == 0) s.C.resize(1, 0);
    }
    block = s;
  }
  b.finish();
  return block;
}

// γ: a number or "auto" (empty).
std::optional<double> readGamma(ObjectReader& r, std::optional<double> fallback, const char* expected) {
  if (!r.has("gamma")) return fallback;
  const json& g = r.raw("gamma");
  if (g.is_string() && g.get<std::string>() == "auto") return std::nullopt;
  if (!g.is_number()) r.error(r.key("gamma"), expected, g.dump());
  return g.get<double>();
}

ordered matrixJson(const Eigen::MatrixXd& m) {
  ordered rows = ordered::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    ordered row = ordered::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

ordered transferFunctionJson(const TransferFunction& g) { return {{"num", g.num}, {"den", g.den}}; }

ordered blockJson(const LinearBlock& block) {
  if (const TransferFunction* g = std::get_if<TransferFunction>(&block)) return transferFunctionJson(*g);
  const StateSpace& s = std::get<StateSpace>(block);
  return {{"A", matrixJson(s.A)}, {"B", matrixJson(s.B)}, {"C", matrixJson(s.C)}, {"D", matrixJson(s.D)}};
}

ControllerKind kindOf(const std::string& name) {
  for (ControllerKind k : {ControllerKind::Pid, ControllerKind::ResetPid, ControllerKind::Cglp, ControllerKind::Clegg,
                           ControllerKind::Pci, ControllerKind::Reset})
    if (name == toString(k)) return k;
  return ControllerKind::Pid;  // unreachable: the reader checked the choice
}

void readStructure(ObjectReader& r, ControllerSpec& c) {
  ResetStructureSpec s;
  if (!r.has("reset")) r.error(r.key("reset"), "present for a controller of kind reset (its reset element R)", "nothing");
  s.reset = readBlock(r.raw("reset"), r.key("reset"), r.source(), "A_rho", &s.aRho);
  for (const auto& [key, block] : {std::pair{"pre", &s.pre}, std::pair{"parallel", &s.parallel}, std::pair{"post", &s.post}})
    if (r.has(key)) *block = readBlock(r.raw(key), r.key(key), r.source());
  c.structure = std::move(s);
  if (r.has("kp")) {
    const json& k = r.raw("kp");
    if (k.is_string() && k.get<std::string>() == "auto") c.kp.reset();
    else if (k.is_number()) c.kp = k.get<double>();
    else r.error(r.key("kp"), "a number > 0 or \"auto\"", k.dump());
  }
  c.gamma = readGamma(r, std::nullopt, "a number in (-1, 1] or \"auto\"");
}

}  // namespace

ControllerSpec readController(ObjectReader& r) {
  ControllerSpec c;
  c.name = r.requiredString("name");
  c.label = r.string("label", c.name);
  c.kind = kindOf(r.choice("kind", "", {"pid", "reset_pid", "cglp", "clegg", "pci", "reset"}));
  c.crossoverHz = r.number("crossover_hz", c.crossoverHz);
  c.phaseMarginDeg = r.number("phase_margin_deg", c.phaseMarginDeg);
  if (c.kind != ControllerKind::Reset) {
    c.ratios.integrator = r.number("integrator_ratio", c.ratios.integrator);
    c.ratios.lowPass = r.number("lowpass_ratio", c.ratios.lowPass);
  }
  if (r.has("shaping_filter")) {
    ObjectReader f(r.raw("shaping_filter"), r.key("shaping_filter"), r.source());
    c.shapingFilter = readTransferFunction(f);
    f.finish();
  }
  switch (c.kind) {
    case ControllerKind::ResetPid: {
      c.ratios.derivative = r.number("derivative_ratio", c.ratios.derivative);
      c.alpha = r.number("alpha", c.alpha);
      c.gamma = readGamma(r, c.gamma, "a number in (-1, 1] or \"auto\"");
      const std::string rule = r.choice("gain_rule", "crossover", {"crossover", "match_pid_hf"});
      c.gainRule = rule == "crossover" ? GainRule::Crossover : GainRule::MatchHighFrequencyGain;
      c.reference = r.string("reference", c.gainRule == GainRule::MatchHighFrequencyGain ? "pid" : "");
      c.placement = r.choice("placement", "before", {"before", "after"}) == "before" ? ResetPlacement::BeforeLinearPart
                                                                                    : ResetPlacement::AfterLinearPart;
      break;
    }
    case ControllerKind::Cglp:
      c.alpha = r.number("alpha", c.alpha);
      c.gamma = readGamma(r, c.gamma, "a number in (-1, 1] or \"auto\"");
      c.cglpPhaseDeg = r.number("cglp_phase_deg", c.cglpPhaseDeg);
      c.resetRatio = r.number("reset_ratio", c.resetRatio);
      c.tamingRatio = r.number("taming_ratio", c.tamingRatio);
      break;
    case ControllerKind::Clegg: c.gamma = readGamma(r, 0.0, "a number in (-1, 1]"); break;
    case ControllerKind::Pci: c.pciWeight = r.number("pci_weight", c.pciWeight); break;
    case ControllerKind::Reset: readStructure(r, c); break;
    case ControllerKind::Pid: break;
  }
  r.finish();
  return c;
}

nlohmann::ordered_json controllerJson(const ControllerSpec& c) {
  ordered o = {{"name", c.name}, {"label", c.label}, {"kind", toString(c.kind)}, {"crossover_hz", c.crossoverHz},
               {"phase_margin_deg", c.phaseMarginDeg}};
  if (c.kind != ControllerKind::Reset) {
    o["integrator_ratio"] = c.ratios.integrator;
    o["lowpass_ratio"] = c.ratios.lowPass;
  }
  const ordered gamma = c.gamma ? ordered(*c.gamma) : ordered("auto");
  switch (c.kind) {
    case ControllerKind::ResetPid:
      o["derivative_ratio"] = c.ratios.derivative;
      o["alpha"] = c.alpha;
      o["gamma"] = gamma;
      o["gain_rule"] = c.gainRule == GainRule::Crossover ? "crossover" : "match_pid_hf";
      if (c.gainRule == GainRule::MatchHighFrequencyGain) o["reference"] = c.reference;
      if (c.placement == ResetPlacement::AfterLinearPart) o["placement"] = "after";
      break;
    case ControllerKind::Cglp:
      o["alpha"] = c.alpha;
      o["gamma"] = gamma;
      o["cglp_phase_deg"] = c.cglpPhaseDeg;
      o["reset_ratio"] = c.resetRatio;
      o["taming_ratio"] = c.tamingRatio;
      break;
    case ControllerKind::Clegg: o["gamma"] = gamma; break;
    case ControllerKind::Pci: o["pci_weight"] = c.pciWeight; break;
    case ControllerKind::Reset:
      o["kp"] = c.kp ? ordered(*c.kp) : ordered("auto");
      if (c.structure) {
        const ResetStructureSpec& s = *c.structure;
        if (!s.aRho) o["gamma"] = gamma;
        if (s.pre) o["pre"] = blockJson(*s.pre);
        ordered reset = blockJson(s.reset);
        if (s.aRho) reset["A_rho"] = matrixJson(*s.aRho);
        o["reset"] = reset;
        if (s.parallel) o["parallel"] = blockJson(*s.parallel);
        if (s.post) o["post"] = blockJson(*s.post);
      }
      break;
    case ControllerKind::Pid: break;
  }
  if (c.shapingFilter) o["shaping_filter"] = transferFunctionJson(*c.shapingFilter);
  return o;
}

}  // namespace resetlab::detail
