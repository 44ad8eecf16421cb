// SPDX-License-Identifier: GPL-3.0-or-later
// The tuner's settings: names, and the checks against a design with their messages.
#include "resetlab/structures/structure_registry.hpp"
#include "resetlab/design/tuning_settings.hpp"

#include <gtest/gtest.h>

#include "resetlab/design/design.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"

namespace resetlab {
namespace {

std::string messageOf(const TuningSettings& s, const std::string& key = "tuning") {
  try {
    validateTuningSettings(s, paperDesign(), key);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TuningSettings resetB() {
  TuningSettings s;
  s.controller = "reset_b";
  return s;
}

TEST(TuningSettings, VariableNamesRoundTrip) {
  for (const TuningVariable& v : tuningVariableNames()) EXPECT_EQ(parseTuningVariable(v), v);
  EXPECT_EQ(parseTuningVariables("gamma,crossover"),
            (std::vector<TuningVariable>{"gamma", "crossover"}));
}

TEST(TuningSettings, BadVariableListsNameTheProblem) {
  const auto message = [](const std::string& list) {
    try {
      parseTuningVariables(list);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string unknown = message("gamma,beta");
  EXPECT_NE(unknown.find("unknown tuning variable 'beta'; expected one of "), std::string::npos);
  for (const char* name : {"gamma", "alpha", "crossover", "phase_margin", "integrator_ratio", "derivative_ratio", "lowpass_ratio"})
    EXPECT_NE(unknown.find(name), std::string::npos) << name;
  EXPECT_NE(message("gamma,,alpha").find("expected names separated by commas"), std::string::npos);
  EXPECT_NE(message("").find("expected names"), std::string::npos);
  EXPECT_NE(message("alpha,alpha").find("names 'alpha' twice"), std::string::npos);
}

TEST(TuningSettings, DefaultsAreValid) { EXPECT_EQ(messageOf(resetB()), ""); }

TEST(TuningSettings, ChecksAgainstTheDesign) {
  TuningSettings s = resetB();
  s.controller = "reset_c";
  EXPECT_NE(messageOf(s).find("tuning.controller: the design has no controller named 'reset_c'"), std::string::npos);

  s = resetB();
  s.controller = "pid";
  s.vary = {"gamma"};
  EXPECT_NE(messageOf(s).find("is a PID and has no gamma"), std::string::npos);

  s = resetB();
  s.vary = {"gamma", "phase_margin"};
  EXPECT_NE(messageOf(s).find("gamma and phase_margin cannot vary together"), std::string::npos);

  s = resetB();
  s.vary = {"gamma"};
  s.bounds["gamma"] = {0.5, 0.2};
  EXPECT_NE(messageOf(s).find("tuning.bounds.gamma: the bounds 0.5:0.2 are empty; expected LOW < HIGH"), std::string::npos);
  s.bounds["gamma"] = {0.5, 0.5};
  EXPECT_NE(messageOf(s).find("are empty"), std::string::npos);
  s.bounds["gamma"] = {-1.0, 0.5};
  EXPECT_NE(messageOf(s).find("must be inside (-1, 1]"), std::string::npos);

  s = resetB();
  s.vary = {"gamma"};
  s.bounds["alpha"] = {0.5, 1.0};
  EXPECT_NE(messageOf(s).find("tuning.bounds.alpha: alpha is not a varied variable"), std::string::npos);

  s = resetB();
  s.vary = {"crossover"};
  s.bounds["crossover"] = {100.0, 3000.0};
  EXPECT_NE(messageOf(s).find("at most f_s/10 = 2000 Hz"), std::string::npos);

  s = resetB();
  s.trackingWeight = 1.5;
  EXPECT_NE(messageOf(s).find("tuning.weight: must be in [0, 1]"), std::string::npos);
  s = resetB();
  s.budget = 5;
  EXPECT_NE(messageOf(s).find("tuning.budget: must be a whole number of evaluations in [10, 1000000], got 5"),
            std::string::npos);
}

TEST(TuningSettings, BoundsWithoutVariablesApplyToTheDefaultVariables) {
  TuningSettings s = resetB();
  s.bounds["crossover"] = {120.0, 320.0};  // f_c is a default variable of a Reset PID
  EXPECT_EQ(messageOf(s), "");
  s.bounds["lowpass_ratio"] = {5.0, 9.0};  // the low-pass ratio is not
  EXPECT_NE(messageOf(s).find("lowpass_ratio is not a varied variable"), std::string::npos);
}

TEST(TuningSettings, WithoutAKeyTheMessagesNameTheCommandLineOptions) {
  TuningSettings s = resetB();
  s.vary = {"gamma"};
  s.bounds["gamma"] = {0.5, 0.2};
  EXPECT_NE(messageOf(s, "").find("--bounds gamma: the bounds 0.5:0.2 are empty"), std::string::npos);
  s = resetB();
  s.budget = 1;
  EXPECT_EQ(messageOf(s, "").rfind("--budget: ", 0), 0u);
}

TEST(TuningSettings, ObjectiveAndPrecisionNames) {
  for (TuningObjective o : {TuningObjective::Tracking, TuningObjective::Precision, TuningObjective::Weighted})
    EXPECT_EQ(parseTuningObjective(toString(o)), o);
  EXPECT_THROW(parseTuningObjective("speed"), InputError);
  EXPECT_EQ(parsePrecisionMeasure("max"), PrecisionMeasure::Max);
  EXPECT_THROW(parsePrecisionMeasure("mean"), InputError);
}

}  // namespace
}  // namespace resetlab
