// SPDX-License-Identifier: GPL-3.0-or-later
/// @file structure.cpp
/// What every structure does the same way: its parameters read, written and checked by their
/// descriptors.
#include "resetlab/structures/structure.hpp"

#include <cmath>

#include "base/json_object_reader.hpp"
#include "blocks.hpp"
#include "common_parameters.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"

namespace resetlab {

namespace {

[[noreturn]] void fail(const std::string& key, const std::string& expected, const std::string& got) {
  throw InputError(key + " must be " + expected + ", got " + got);
}

std::string describe(const ParameterValue& v) {
  if (const double* x = std::get_if<double>(&v)) return formatNumber(*x);
  if (std::holds_alternative<Auto>(v)) return "\"auto\"";
  if (const std::string* s = std::get_if<std::string>(&v)) return "\"" + *s + "\"";
  if (std::holds_alternative<LinearBlock>(v)) return "a block";
  return "a matrix";
}

// Whether `v` is a value `d` accepts at all (its type; a number's range aside).
bool acceptsType(const ParameterDescriptor& d, const ParameterValue& v) {
  switch (d.type) {
    case ParameterType::Number: return std::holds_alternative<double>(v) || (d.autoAllowed && std::holds_alternative<Auto>(v));
    case ParameterType::Choice:
    case ParameterType::Name: return std::holds_alternative<std::string>(v);
    case ParameterType::Block: return std::holds_alternative<LinearBlock>(v);
    case ParameterType::Matrix: return std::holds_alternative<Eigen::MatrixXd>(v);
  }
  return false;
}

}  // namespace

const ParameterDescriptor* Structure::parameter(const std::string& key) const {
  for (const ParameterDescriptor& d : parameters())
    if (d.key == key) return &d;
  return nullptr;
}

const ParameterDescriptor* Structure::tuningVariable(const std::string& name) const {
  for (const ParameterDescriptor& d : parameters())
    if (!d.tuningName.empty() && d.tuningName == name) return &d;
  if (info().triggered())  // a reset law is a trigger's: a HIGS has none
    for (const ParameterDescriptor& d : detail::resetLawParameters())
      if (d.tuningName == name) return &d;
  return nullptr;
}

ControllerSpec Structure::defaults(const std::string& name, const std::string& label) const {
  ControllerSpec spec;
  spec.name = name;
  spec.label = label;
  spec.kind = info().kind;
  for (const ParameterDescriptor& d : parameters())
    if (const std::optional<ParameterValue> v = d.defaultParameterValue()) d.assign(spec, *v);
  return spec;
}

ControllerSpec Structure::convert(const ControllerSpec& spec) const {
  ControllerSpec out = defaults(spec.name, spec.label);
  out.crossoverHz = spec.crossoverHz;
  out.phaseMarginDeg = spec.phaseMarginDeg;
  if (info().triggered()) out.shapingFilter = spec.shapingFilter;
  if (info().triggered()) out.resetLaw = spec.resetLaw;
  for (const ParameterDescriptor& d : parameters()) {
    if (!spec.parameters.has(d.key)) continue;
    const ParameterValue& v = spec.parameters.at(d.key);
    if (!acceptsType(d, v)) continue;
    if (d.type == ParameterType::Choice && !d.hasChoice(std::get<std::string>(v))) continue;
    d.assign(out, v);
  }
  return out;
}

void Structure::read(detail::ObjectReader& r, ControllerSpec& spec) const {
  for (const ParameterDescriptor& d : parameters()) readParameter(r, spec, d);
}

void Structure::readParameter(detail::ObjectReader& r, ControllerSpec& spec, const ParameterDescriptor& d) const {
  const std::string& k = d.key;
  if (!r.has(k)) {
    if (const std::optional<ParameterValue> v = d.defaultParameterValue()) d.assign(spec, *v);
    return;
  }
  switch (d.type) {
    case ParameterType::Number: {
      const detail::json& v = r.raw(k);
      if (v.is_number()) d.assign(spec, v.get<double>());
      else if (d.autoAllowed && v.is_string() && v.get<std::string>() == "auto") d.assign(spec, Auto{});
      else if (d.autoAllowed || !d.expected.empty()) r.error(r.key(k), d.expectedTypeText(), v.dump());
      else r.error(r.key(k), "a number", detail::typeName(v));
      break;
    }
    case ParameterType::Choice: {
      std::vector<std::string> options;
      for (const ParameterChoice& c : d.choices) options.push_back(c.value);
      d.assign(spec, r.choice(k, d.defaultText, options));
      break;
    }
    case ParameterType::Name: d.assign(spec, r.string(k, d.defaultText)); break;
    case ParameterType::Block: d.assign(spec, detail::readBlock(r.raw(k), r.key(k), r.source())); break;
    case ParameterType::Matrix: d.assign(spec, detail::readMatrix(r, r.raw(k), r.key(k), detail::Flat::Row)); break;
  }
}

void Structure::write(const ControllerSpec& spec, nlohmann::ordered_json& entry) const {
  for (const ParameterDescriptor& d : parameters()) {
    if (!d.get && !spec.parameters.has(d.key)) continue;  // an optional block that is absent
    const ParameterValue v = d.valueIn(spec);
    if (const double* x = std::get_if<double>(&v)) entry[d.key] = *x;
    else if (std::holds_alternative<Auto>(v)) entry[d.key] = "auto";
    else if (const std::string* s = std::get_if<std::string>(&v)) entry[d.key] = *s;
    else if (const LinearBlock* b = std::get_if<LinearBlock>(&v)) entry[d.key] = detail::blockJson(*b);
    else entry[d.key] = detail::matrixJson(std::get<Eigen::MatrixXd>(v));
  }
}

void Structure::validate(const ControllerSpec& spec, const std::string& key, const ControllerLookup&) const {
  for (const ParameterDescriptor& d : parameters()) {
    const std::string k = key + "." + d.key;
    if (!d.get && !spec.parameters.has(d.key)) {
      if (d.required) fail(k, "present for a controller of kind " + info().kind, "nothing");
      if (d.type == ParameterType::Block || d.type == ParameterType::Matrix) continue;
    }
    const ParameterValue v = d.valueIn(spec);
    if (!acceptsType(d, v)) fail(k, d.type == ParameterType::Number ? d.expectedTypeText() : "of its kind", describe(v));
    switch (d.type) {
      case ParameterType::Number:
        if (const double* x = std::get_if<double>(&v); x && !d.range.contains(*x)) fail(k, d.expectedText(), formatNumber(*x));
        break;
      case ParameterType::Choice:
        if (!d.hasChoice(std::get<std::string>(v))) {
          std::string list;
          for (const ParameterChoice& c : d.choices) list += (list.empty() ? "\"" : ", \"") + c.value + "\"";
          fail(k, "one of " + list, describe(v));
        }
        break;
      case ParameterType::Block: detail::checkBlock(k, std::get<LinearBlock>(v), d.required); break;
      case ParameterType::Name:
      case ParameterType::Matrix: break;  // checked by the structure, which knows what they refer to
    }
  }
}

TunedController Structure::tune(const ControllerSpec& spec, const TuningContext& context) const {
  TunedController t = tuneChain(spec, context);
  if (info().triggered() && spec.shapingFilter) t.controller.shapingFilter = spec.shapingFilter;
  if (info().triggered() && t.controller.resetElement) t.controller.resetLaw = spec.resetLaw;
  return t;
}

std::string Structure::reference(const ControllerSpec&) const { return {}; }

void Structure::edited(ControllerSpec&, const std::string&, const std::vector<ControllerSpec>&) const {}

}  // namespace resetlab
