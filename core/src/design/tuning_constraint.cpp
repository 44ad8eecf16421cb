// SPDX-License-Identifier: GPL-3.0-or-later
/// @file tuning_constraint.cpp
/// Constraint expressions of the tuner: names, parsing and the canonical text.
#include "resetlab/design/tuning_constraint.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"

namespace resetlab {

namespace {

// The names of the expressions. What each quantity is (its unit, its value at a candidate) is the
// metric that carries it (metric_table.hpp, above the design files).
struct QuantityInfo {
  ConstraintQuantity quantity;
  const char* name;
};

constexpr std::array<QuantityInfo, 12> kQuantities{{
    {ConstraintQuantity::PhaseMargin, "pm"},
    {ConstraintQuantity::GainMargin, "gm_db"},
    {ConstraintQuantity::PeakSensitivity, "peak_s_db"},
    {ConstraintQuantity::PeakPseudoSensitivity, "peak_s_inf_db"},
    {ConstraintQuantity::Bandwidth, "bandwidth_hz"},
    {ConstraintQuantity::TrackingRms, "tracking_rms_nm"},
    {ConstraintQuantity::TrackingMax, "tracking_max_nm"},
    {ConstraintQuantity::PrecisionRms, "precision_rms_nm"},
    {ConstraintQuantity::PrecisionMax, "precision_max_nm"},
    {ConstraintQuantity::NoDivergence, "no_divergence"},
    {ConstraintQuantity::BaseLinearStable, "base_linear_stable"},
    {ConstraintQuantity::HBeta, "h_beta"},
}};

const QuantityInfo& info(ConstraintQuantity q) {
  for (const QuantityInfo& i : kQuantities)
    if (i.quantity == q) return i;
  return kQuantities.front();
}

std::string trimmed(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::string expectedForms() {
  std::string bounds, conditions;
  for (const QuantityInfo& i : kQuantities) {
    std::string& list = isCondition(i.quantity) ? conditions : bounds;
    list += (list.empty() ? "" : ", ") + std::string(i.name);
  }
  return "QUANTITY>=NUMBER or QUANTITY<=NUMBER with QUANTITY one of " + bounds + "; or one of " + conditions +
         " alone";
}

// The shortest decimal text that reads back as `v`.
std::string exactNumber(double v) {
  for (int digits = 15; digits <= 17; ++digits) {
    const std::string text = formatNumber(v, digits);
    if (std::strtod(text.c_str(), nullptr) == v) return text;
  }
  return formatNumber(v, 17);
}

}  // namespace

const char* quantityName(ConstraintQuantity q) { return info(q).name; }

bool isCondition(ConstraintQuantity q) {
  return q == ConstraintQuantity::NoDivergence || q == ConstraintQuantity::BaseLinearStable ||
         q == ConstraintQuantity::HBeta;
}

TuningConstraint parseConstraint(const std::string& expression) {
  const std::string text = trimmed(expression);
  const std::string where = "constraint '" + expression + "': ";
  std::size_t nameEnd = 0;
  while (nameEnd < text.size() && (std::islower(static_cast<unsigned char>(text[nameEnd])) || text[nameEnd] == '_'))
    ++nameEnd;
  const std::string name = text.substr(0, nameEnd);
  const QuantityInfo* found = nullptr;
  for (const QuantityInfo& i : kQuantities)
    if (name == i.name) found = &i;
  if (!found) {
    throw InputError(where + (name.empty() ? "expected a quantity first" : "unknown quantity '" + name + "'") +
                     "; expected " + expectedForms());
  }
  const std::string rest = trimmed(text.substr(nameEnd));
  TuningConstraint c;
  c.quantity = found->quantity;
  if (isCondition(c.quantity)) {
    if (!rest.empty())
      throw InputError(where + name + " is a condition that holds or not: write it alone, without '" + rest + "'");
    c.sense = ConstraintSense::Holds;
    return c;
  }
  if (rest.compare(0, 2, ">=") == 0) {
    c.sense = ConstraintSense::AtLeast;
  } else if (rest.compare(0, 2, "<=") == 0) {
    c.sense = ConstraintSense::AtMost;
  } else {
    throw InputError(where + "expected '>=' or '<=' after '" + name + "', got " +
                     (rest.empty() ? std::string("nothing") : "'" + rest + "'") + " (e.g. " + name + ">=40)");
  }
  const std::string number = trimmed(rest.substr(2));
  char* end = nullptr;
  const double limit = number.empty() ? 0.0 : std::strtod(number.c_str(), &end);
  if (number.empty() || !end || *end != '\0' || !std::isfinite(limit))
    throw InputError(where + "expected a finite number after '" + rest.substr(0, 2) + "', got " +
                     (number.empty() ? std::string("nothing") : "'" + number + "'"));
  c.limit = limit;
  return c;
}

std::string toString(const TuningConstraint& c) {
  switch (c.sense) {
    case ConstraintSense::AtLeast: return std::string(quantityName(c.quantity)) + ">=" + exactNumber(c.limit);
    case ConstraintSense::AtMost: return std::string(quantityName(c.quantity)) + "<=" + exactNumber(c.limit);
    case ConstraintSense::Holds: break;
  }
  return quantityName(c.quantity);
}

std::vector<TuningConstraint> defaultConstraints() {
  return {{ConstraintQuantity::PhaseMargin, ConstraintSense::AtLeast, 40.0},
          {ConstraintQuantity::PeakSensitivity, ConstraintSense::AtMost, 6.0}};
}

}  // namespace resetlab
