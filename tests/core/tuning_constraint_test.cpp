// SPDX-License-Identifier: GPL-3.0-or-later
// Constraint expressions: what parses, what does not and what the message says, and the
// canonical text reading back to the same constraint.
#include "resetlab/design/tuning_constraint.hpp"

#include <gtest/gtest.h>

#include "resetlab/base/errors.hpp"

namespace resetlab {
namespace {

std::string messageOf(const std::string& expression) {
  try {
    parseConstraint(expression);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TuningConstraint, ParsesBoundsAndConditions) {
  struct Case {
    const char* text;
    ConstraintQuantity quantity;
    ConstraintSense sense;
    double limit;
  };
  const Case cases[] = {
      {"pm>=40", ConstraintQuantity::PhaseMargin, ConstraintSense::AtLeast, 40.0},
      {" pm >= 42.5 ", ConstraintQuantity::PhaseMargin, ConstraintSense::AtLeast, 42.5},
      {"peak_s_db<=6", ConstraintQuantity::PeakSensitivity, ConstraintSense::AtMost, 6.0},
      {"peak_s_inf_db<=7.5", ConstraintQuantity::PeakPseudoSensitivity, ConstraintSense::AtMost, 7.5},
      {"gm_db>=-3e0", ConstraintQuantity::GainMargin, ConstraintSense::AtLeast, -3.0},
      {"bandwidth_hz>=250", ConstraintQuantity::Bandwidth, ConstraintSense::AtLeast, 250.0},
      {"tracking_rms_nm<=20", ConstraintQuantity::TrackingRms, ConstraintSense::AtMost, 20.0},
      {"precision_max_nm<=8", ConstraintQuantity::PrecisionMax, ConstraintSense::AtMost, 8.0},
      {"no_divergence", ConstraintQuantity::NoDivergence, ConstraintSense::Holds, 0.0},
      {"base_linear_stable", ConstraintQuantity::BaseLinearStable, ConstraintSense::Holds, 0.0},
      {" h_beta", ConstraintQuantity::HBeta, ConstraintSense::Holds, 0.0},
  };
  for (const Case& c : cases) {
    const TuningConstraint t = parseConstraint(c.text);
    EXPECT_EQ(t.quantity, c.quantity) << c.text;
    EXPECT_EQ(t.sense, c.sense) << c.text;
    EXPECT_EQ(t.limit, c.limit) << c.text;
    EXPECT_EQ(parseConstraint(toString(t)), t) << c.text << " → " << toString(t);
  }
  EXPECT_EQ(toString(parseConstraint(" pm >= 40 ")), "pm>=40");
  EXPECT_EQ(toString(parseConstraint("h_beta")), "h_beta");
}

TEST(TuningConstraint, CanonicalTextKeepsEveryDigit) {
  const TuningConstraint c{ConstraintQuantity::PeakSensitivity, ConstraintSense::AtMost, 0.1 + 0.2};
  EXPECT_EQ(parseConstraint(toString(c)).limit, 0.1 + 0.2);
}

TEST(TuningConstraint, BadExpressionsSayWhatWasExpected) {
  EXPECT_NE(messageOf("pm>40").find("constraint 'pm>40': expected '>=' or '<=' after 'pm'"), std::string::npos);
  EXPECT_NE(messageOf("phase>=40").find("unknown quantity 'phase'"), std::string::npos);
  EXPECT_NE(messageOf("phase>=40").find("pm, gm_db, peak_s_db"), std::string::npos);
  EXPECT_NE(messageOf("pm>=").find("expected a finite number after '>=', got nothing"), std::string::npos);
  EXPECT_NE(messageOf("pm>=forty").find("got 'forty'"), std::string::npos);
  EXPECT_NE(messageOf("pm>=inf").find("finite number"), std::string::npos);
  EXPECT_NE(messageOf("h_beta>=1").find("h_beta is a condition"), std::string::npos);
  EXPECT_NE(messageOf("").find("expected a quantity first"), std::string::npos);
  EXPECT_NE(messageOf("pm").find("expected '>=' or '<=' after 'pm', got nothing"), std::string::npos);
}

TEST(TuningConstraint, DefaultsArePhaseMarginAndPeakSensitivity) {
  const std::vector<TuningConstraint> d = defaultConstraints();
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(toString(d[0]), "pm>=40");
  EXPECT_EQ(toString(d[1]), "peak_s_db<=6");
}

}  // namespace
}  // namespace resetlab
