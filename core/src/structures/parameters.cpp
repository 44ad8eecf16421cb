// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/structures/parameters.hpp"

#include <cmath>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/structures/controller_spec.hpp"

namespace resetlab {

namespace {

bool sameMatrix(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && a == b;
}

std::string bound(double v) { return std::isinf(v) ? (v < 0 ? "-inf" : "inf") : formatNumber(v); }

}  // namespace

bool sameValue(const ParameterValue& a, const ParameterValue& b) {
  if (a.index() != b.index()) return false;
  if (const auto* m = std::get_if<Eigen::MatrixXd>(&a)) return sameMatrix(*m, std::get<Eigen::MatrixXd>(b));
  if (const auto* x = std::get_if<double>(&a)) {
    const double y = std::get<double>(b);
    return *x == y || (std::isnan(*x) && std::isnan(y));
  }
  if (std::holds_alternative<Auto>(a)) return true;
  if (const auto* s = std::get_if<std::string>(&a)) return *s == std::get<std::string>(b);
  return std::get<LinearBlock>(a) == std::get<LinearBlock>(b);
}

const ParameterValue& Parameters::at(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw InputError("the controller has no parameter '" + key + "'");
  return it->second;
}

std::optional<double> Parameters::number(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) return std::nullopt;
  if (const double* v = std::get_if<double>(&it->second)) return *v;
  return std::nullopt;
}

bool Parameters::isAuto(const std::string& key) const {
  const auto it = values_.find(key);
  return it != values_.end() && std::holds_alternative<Auto>(it->second);
}

std::string Parameters::text(const std::string& key, const std::string& fallback) const {
  const auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  if (const std::string* s = std::get_if<std::string>(&it->second)) return *s;
  return fallback;
}

const LinearBlock* Parameters::block(const std::string& key) const {
  const auto it = values_.find(key);
  return it == values_.end() ? nullptr : std::get_if<LinearBlock>(&it->second);
}

const Eigen::MatrixXd* Parameters::matrix(const std::string& key) const {
  const auto it = values_.find(key);
  return it == values_.end() ? nullptr : std::get_if<Eigen::MatrixXd>(&it->second);
}

bool Parameters::operator==(const Parameters& other) const {
  if (values_.size() != other.values_.size()) return false;
  for (auto a = values_.begin(), b = other.values_.begin(); a != values_.end(); ++a, ++b)
    if (a->first != b->first || !sameValue(a->second, b->second)) return false;
  return true;
}

bool ParameterRange::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool aboveLow = lowClosed ? v >= low : v > low;
  const bool belowHigh = highClosed ? v <= high : v < high;
  return aboveLow && belowHigh;
}

std::string ParameterRange::text(const std::string& unit) const {
  const std::string suffix = unit == "°" ? " degrees" : (unit.empty() ? "" : " " + unit);
  if (std::isinf(high)) return std::string(lowClosed ? ">= " : "> ") + bound(low) + suffix;
  if (std::isinf(low)) return std::string(highClosed ? "<= " : "< ") + bound(high) + suffix;
  return std::string("in ") + (lowClosed ? "[" : "(") + bound(low) + ", " + bound(high) + (highClosed ? "]" : ")") + suffix;
}

ParameterValue ParameterDescriptor::valueIn(const ControllerSpec& spec) const {
  if (get) return get(spec);
  if (spec.parameters.has(key)) return spec.parameters.at(key);
  if (const std::optional<ParameterValue> d = defaultParameterValue()) return *d;
  throw InputError("the controller '" + spec.name + "' has no " + key);
}

void ParameterDescriptor::assign(ControllerSpec& spec, const ParameterValue& value) const {
  if (set) set(spec, value);
  else spec.parameters.set(key, value);
}

std::optional<ParameterValue> ParameterDescriptor::defaultParameterValue() const {
  switch (type) {
    case ParameterType::Number:
      if (defaultValue) return ParameterValue(*defaultValue);
      if (autoAllowed) return ParameterValue(Auto{});
      return std::nullopt;
    case ParameterType::Choice:
    case ParameterType::Name: return ParameterValue(defaultText);
    case ParameterType::Block:
    case ParameterType::Matrix: return std::nullopt;
  }
  return std::nullopt;
}

std::string ParameterDescriptor::expectedText() const {
  if (!expected.empty()) return expected;
  return range.text(unit) + (autoAllowed ? " or \"auto\"" : "");
}

std::string ParameterDescriptor::expectedTypeText() const {
  if (!expected.empty()) return expected;
  return autoAllowed ? "a number " + range.text(unit) + " or \"auto\"" : "a number";
}

bool ParameterDescriptor::hasChoice(const std::string& value) const {
  for (const ParameterChoice& c : choices)
    if (c.value == value) return true;
  return false;
}

std::string ParameterDescriptor::choiceLabel(const std::string& value) const {
  for (const ParameterChoice& c : choices)
    if (c.value == value) return c.label;
  return value;
}

std::string ParameterDescriptor::labelWithUnit() const { return unit.empty() ? symbol : symbol + " [" + unit + "]"; }

}  // namespace resetlab
