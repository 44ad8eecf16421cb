// SPDX-License-Identifier: GPL-3.0-or-later
/// @file json_export.cpp
/// The JSON form of an exported controller (schema "resetlab.controller/1", resetlab(1)): every
/// block's discrete matrices, the linear blocks also as second-order sections, R's coefficients
/// and its flow, trigger and jump as it describes them (sampled_element.hpp), f_s and the
/// feedforward.
#include <optional>

#include <nlohmann/json.hpp>

#include "resetlab/export/controller_export.hpp"
#include "resetlab/export/second_order_sections.hpp"

namespace resetlab {

namespace {

using json = nlohmann::ordered_json;

json vector(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

json matrix(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) rows.push_back(vector(m.row(i).transpose()));
  return rows;
}

json sosJson(const SecondOrderSections& s) {
  json sections = json::array();
  for (const SecondOrderSection& q : s.sections)
    sections.push_back({{"b", {q.b[0], q.b[1], q.b[2]}}, {"a", {q.a[0], q.a[1], q.a[2]}}});
  return {{"gain", s.gain}, {"sections", sections}};
}

json linearJson(const DiscreteLinearBlock& b) {
  return {{"discretisation", "tustin"}, {"order", b.order()}, {"A", matrix(b.a)}, {"B", vector(b.b)},
          {"C", vector(b.c)},           {"D", b.d},           {"sos", sosJson(secondOrderSections(b))}};
}

json coefficientJson(const ElementCoefficient& k) {
  switch (k.shape) {
    case ElementCoefficient::Shape::Number: return k.value(0, 0);
    case ElementCoefficient::Shape::Vector: return vector(k.value.col(0));
    case ElementCoefficient::Shape::Matrix: return matrix(k.value);
  }
  return nullptr;
}

// R's block: its discretisation (the flow's name), order and every coefficient by name.
json elementJson(const SampledElement& r, const ElementDescription& d) {
  json j = {{"discretisation", d.flow.name}, {"order", r.order()}};
  for (const ElementCoefficient& k : d.coefficients()) j[k.name] = coefficientJson(k);
  return j;
}

json partJson(const ElementPart& p) { return {{"name", p.name}, {"law", p.law}}; }

json feedforwardJson(const ExportedFeedforward& f) {
  return {{"kind", toString(f.kind)},
          {"mass_kg", f.mass},
          {"damping_ns_per_m", f.damping},
          {"stiffness_n_per_m", f.stiffness},
          {"formula", "F = mass_kg*a + damping_ns_per_m*v + stiffness_n_per_m*x (each 0 when the kind leaves it out)"}};
}

}  // namespace

std::string exportJson(const ControllerExport& e) {
  const DiscreteController& c = e.controller;
  const std::optional<ElementDescription> r = c.element ? std::optional(c.element->describe()) : std::nullopt;
  const bool triggered = c.element && c.element->readsTrigger();
  json parameters = json::object();
  for (const ExportParameter& p : e.parameters) parameters[p.name] = p.value;
  json blocks = json::object();
  blocks["pre"] = linearJson(c.pre);
  blocks["shaping"] = c.shaping ? linearJson(*c.shaping) : json(nullptr);
  blocks["reset"] = r ? elementJson(*c.element, *r) : json(nullptr);
  blocks["parallel"] = linearJson(c.parallel);
  blocks["post"] = linearJson(c.post);
  json steps = {"v = pre(e)"};
  if (triggered) steps.push_back("s = shaping(v), or v without a shaping filter");
  if (r)
    for (const std::string& step : r->steps()) steps.push_back(step);
  for (const char* step : {"w = u_r + parallel(v), or w = v without R", "u = post(w)",
                           "u_total = u + feedforward(x_ref, v_ref, a_ref)"})
    steps.push_back(step);
  json j = {
      {"schema", "resetlab.controller/1"},
      {"name", e.name},
      {"c_name", e.cName},
      {"label", e.label},
      {"kind", e.kind},
      {"design", {{"name", e.designName}, {"sha256", e.designSha256}}},
      {"resetlab_version", e.version},
      {"sampling_hz", c.samplingHz},
      {"sample_time_s", 1.0 / c.samplingHz},
      {"parameters", parameters},
      {"blocks", blocks},
      {"trigger", triggered ? (c.shaping ? "shaping" : "pre") : "none"},
      {"reset_rule", r ? r->rule : std::string("none")},
      {"element", r ? json{{"flow", partJson(r->flow)}, {"trigger", partJson(r->trigger)}, {"jump", partJson(r->jump)}}
                    : json(nullptr)},
      {"order_of_operations", steps},
      {"feedforward", feedforwardJson(e.feedforward)},
      {"stability", e.stability},
  };
  return j.dump(2) + "\n";
}

}  // namespace resetlab
