// SPDX-License-Identifier: GPL-3.0-or-later
// The tour file (resetlab.tour/1): the built-in tour reads and is well posed on the model, a
// broken file is refused with a message naming the step and key, and the measures the questions
// read agree with hand derivations.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <functional>
#include <string>

#include "resetlab/structures/tuning.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/tour/tour.hpp"
#include "resetlab/base/units.hpp"

namespace resetlab {
namespace {

const Tour& builtinTour() {
  static const Tour tour = loadTour(std::string(RESETLAB_RESOURCES_DIR) + "/tour/tour.json");
  return tour;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// A one-step tour around `step` (JSON of one step's keys, without the braces).
std::string tourWith(const std::string& step) {
  return R"({"schema": "resetlab.tour/1", "title": "t", "steps": [{"id": "s", "title": "S", "text": ["p"],
             "equation": "e", "learned": "l", )" +
         step + "}]}";
}

TEST(Tour, TheBuiltInTourReadsWithTenStepsThatEachSetADesignAndAskAQuestion) {
  const Tour& t = builtinTour();
  ASSERT_EQ(t.steps.size(), 10u);
  for (const TourStep& s : t.steps) {
    EXPECT_FALSE(s.figures.empty()) << s.id;
    EXPECT_FALSE(s.design.controllers.empty()) << s.id;
    EXPECT_TRUE(s.question.has_value()) << s.id;
    EXPECT_GE(s.question->choices.size(), 2u) << s.id;
  }
  EXPECT_EQ(t.steps.front().id, "waterbed");
  EXPECT_EQ(t.steps.back().id, "higs");
}

// Every question of the built-in tour has exactly one right answer on the model, after its edit
// when it has one, and the edit does the task it asks for: the tour never asks what the model
// cannot answer.
TEST(Tour, EveryBuiltInQuestionHasExactlyOneAnswerOnTheModel) {
  for (const TourStep& s : builtinTour().steps) {
    const TourQuestion& q = *s.question;
    const auto start = runStudy(s.design, tourQuestionRequest(q));
    const auto live = q.tried ? runStudy(*q.tried, tourQuestionRequest(q)) : start;
    const TourAnswer a = checkAnswer(q, 0, *live, *start);
    EXPECT_TRUE(a.taskDone) << s.id << ": " << a.explanation;
    EXPECT_TRUE(a.right.has_value()) << s.id << ": " << a.explanation;
    if (q.task) {
      EXPECT_FALSE(holds(*q.task, *start, start.get(), &q)) << s.id << ": the task is done before the edit";
    }
  }
}

TEST(Tour, ABrokenFileIsRefusedWithTheStepAndKey) {
  const auto bad = [](const std::string& step) { return messageOf([&] { parseTour(tourWith(step), "my_tour.json"); }); };
  EXPECT_NE(bad(R"("figures": ["sensitivity"], "colour": 1)").find("unknown key steps[0].colour"), std::string::npos);
  EXPECT_NE(bad(R"("figures": ["bode"])").find("steps[0].figures[0] must be one of open_loop_bode"), std::string::npos);
  EXPECT_NE(bad(R"("figures": ["sensitivity"], "show": ["reset_c"])").find("no controller named \"reset_c\""), std::string::npos);
  EXPECT_NE(bad(R"("figures": ["sensitivity"], "highlights": [{"figure": "noise", "from": 1, "to": 2}])")
                .find("steps[0].highlights[0].figure must be one of the step's figures"),
            std::string::npos);
  EXPECT_NE(bad(R"("figures": ["sensitivity"], "highlights": [{"figure": "sensitivity", "from": 5, "to": 2}])")
                .find("highlights[0].to must be a finite number above from"),
            std::string::npos);
  EXPECT_NE(bad(R"("figures": ["sensitivity"], "question": {"prompt": "?", "choices": [{"text": "a", "when": {"change": "increased"}}]})")
                .find("steps[0].question.choices must be an array of at least two choices"),
            std::string::npos);
  EXPECT_NE(bad(R"("figures": ["sensitivity"], "question": {"prompt": "?", "choices": [
                  {"text": "a", "when": {"change": "increased"}}, {"text": "b", "when": {"change": "decreased"}}]})")
                .find("a question with a watch"),
            std::string::npos);
  EXPECT_NE(bad(R"("figures": ["sensitivity"], "question": {"prompt": "?", "watch": {"quantity": "phase", "controller": "pid"},
                  "choices": [{"text": "a", "when": {"change": "increased"}}, {"text": "b", "when": {"change": "decreased"}}]})")
                .find("unknown quantity \"phase\" (known: gamma"),
            std::string::npos);
  EXPECT_NE(bad(R"("figures": ["sensitivity"], "question": {"prompt": "?", "watch": {"quantity": "controller_gain_db", "controller": "pid"},
                  "choices": [{"text": "a", "when": {"change": "increased"}}, {"text": "b", "when": {"change": "decreased"}}]})")
                .find("watch.at_hz must be a frequency in Hz for controller_gain_db"),
            std::string::npos);
  EXPECT_NE(bad(R"("figures": ["sensitivity"], "question": {"prompt": "?", "watch": {"quantity": "gamma", "controller": "pid"},
                  "choices": [{"text": "a", "when": {"change": "increased"}}, {"text": "b", "when": {"change": "decreased"}}]})")
                .find("a controller with a reset element for gamma"),
            std::string::npos);
  EXPECT_NE(bad(R"("figures": ["sensitivity"], "question": {"prompt": "?", "try": {"controller": "pid", "set": {"crossover_hz": -3}},
                  "choices": [{"text": "a", "when": {"quantity": "kp", "controller": "pid", "above": 1}},
                              {"text": "b", "when": {"quantity": "kp", "controller": "pid", "below": 1}}]})")
                .find("crossover_hz"),
            std::string::npos);
  EXPECT_NE(bad(R"("figures": ["sensitivity"], "design": {"controllers": [{"name": "x", "kind": "pidd"}]})").find("steps[0].design"),
            std::string::npos);
  EXPECT_NE(messageOf([] { parseTour("{\"schema\": \"resetlab.tour/2\"}", "t.json"); }).find("schema must be \"resetlab.tour/1\""),
            std::string::npos);
  EXPECT_NE(messageOf([] { parseTour("{not json", "t.json"); }).find("t.json: not valid JSON"), std::string::npos);
  EXPECT_NE(messageOf([] { loadTour("/nonexistent/tour.json"); }).find("/nonexistent/tour.json"), std::string::npos);
}

TEST(Tour, MeasuresAgreeWithHandDerivations) {
  // γ = 1: the reset element is its linear twin, the low-pass 1/(s/ω_r + 1), whose phase at ω is
  // −atan(ω/ω_r). The PID's gain follows eq. (pid1) from its parameters.
  Design d = paperDesign();
  d.controllers[1].parameters.set("gamma", 1.0);
  const auto study = runStudy(d);
  const ControllerResult& a = *study->find("reset_a");
  const double omegaR = -a.controller.resetElement->A_R(0, 0);
  const TourMeasure resetPhase{TourQuantity::ResetPhaseDeg, "reset_a", 1000.0};
  EXPECT_NEAR(measureValue(resetPhase, *study), -radToDeg(std::atan(hzToRadPerSec(1000.0) / omegaR)), 1e-9);

  const ControllerResult& pid = *study->find("pid");
  const PidParameters p = tunePid(study->plant, hzToRadPerSec(150.0), 45.0).parameters;
  ASSERT_DOUBLE_EQ(p.kp, pid.kp);
  const double w = hzToRadPerSec(1500.0);
  const Complex jw(0.0, w);
  const double gain = std::abs(p.kp * (1.0 + p.integratorCorner / jw) * (jw / p.derivativeCorner + 1.0) / (jw / p.tamingCorner + 1.0) /
                                  (jw / p.lowPassCorner + 1.0));
  EXPECT_NEAR(measureValue({TourQuantity::ControllerGainDb, "pid", 1500.0}, *study), toDb(gain), 1e-9);
  // The tuning rule's targets.
  EXPECT_NEAR(measureValue({TourQuantity::PhaseMarginDeg, "pid", 0.0}, *study), 45.0, 0.01);
  EXPECT_NEAR(measureValue({TourQuantity::CrossoverHz, "pid", 0.0}, *study), 150.0, 0.1);
  EXPECT_DOUBLE_EQ(measureValue({TourQuantity::Gamma, "reset_a", 0.0}, *study), 1.0);
  // Not asked for: NaN, never a made-up value.
  EXPECT_TRUE(std::isnan(measureValue({TourQuantity::TrackingRmsNm, "pid", 0.0}, *study)));
  EXPECT_TRUE(std::isnan(measureValue({TourQuantity::ResetsPerPeriodMax, "reset_a", 0.0}, *study)));
  EXPECT_TRUE(std::isnan(measureValue({TourQuantity::Kp, "nobody", 0.0}, *study)));
}

TEST(Tour, ConditionsAndAnswersReadTheLiveStudy) {
  // A higher crossover raises the PID's gain at 1.5 kHz (Kp grows with ω_c²: the stage is a mass
  // there): Increased holds, Decreased and Unchanged do not.
  Design before = paperDesign(), after = paperDesign();
  after.controllers[0].crossoverHz = 250.0;
  const auto start = runStudy(before), live = runStudy(after);
  TourQuestion q;
  q.watch = TourMeasure{TourQuantity::HighFrequencyGainDb, "pid", 0.0};
  q.tolerance = 0.5;
  TourCondition up{TourCondition::Kind::Increased, {}, 0.0, {}}, down{TourCondition::Kind::Decreased, {}, 0.0, {}},
      same{TourCondition::Kind::Unchanged, {}, 0.0, {}};
  EXPECT_TRUE(holds(up, *live, start.get(), &q));
  EXPECT_FALSE(holds(down, *live, start.get(), &q));
  EXPECT_FALSE(holds(same, *live, start.get(), &q));
  EXPECT_TRUE(holds(same, *start, start.get(), &q));  // no edit, no change
  q.choices = {{"up", up}, {"down", down}, {"same", same}};
  q.task = TourCondition{TourCondition::Kind::Above, {TourQuantity::CrossoverHz, "pid", 0.0}, 220.0, {}};
  q.taskHint = "Raise the crossover first.";

  const TourAnswer notYet = checkAnswer(q, 0, *start, *start);
  EXPECT_FALSE(notYet.taskDone);
  EXPECT_NE(notYet.explanation.find("Raise the crossover first. Now: Gain crossover of PID = 150.0 Hz"),
            std::string::npos);
  const TourAnswer right = checkAnswer(q, 0, *live, *start);
  EXPECT_TRUE(right.correct);
  EXPECT_EQ(right.right, 0u);
  const TourAnswer wrong = checkAnswer(q, 2, *live, *start);
  EXPECT_FALSE(wrong.correct);
  EXPECT_NE(wrong.explanation.find("the live model says \"up\""), std::string::npos);

  // Comparisons between controllers: A's gain at 1.5 kHz is below the PID's (the paper's Fig. 7a).
  const TourCondition lower{TourCondition::Kind::Less, {TourQuantity::ControllerGainDb, "reset_a", 1500.0}, 0.0, "pid"};
  const TourCondition higher{TourCondition::Kind::Greater, {TourQuantity::ControllerGainDb, "reset_a", 1500.0}, 0.0, "pid"};
  EXPECT_NE(holds(lower, *start, nullptr, nullptr), holds(higher, *start, nullptr, nullptr));
  // A measure the study lacks makes no condition true.
  const TourCondition noRuns{TourCondition::Kind::Below, {TourQuantity::TrackingRmsNm, "pid", 0.0}, 1e9, {}};
  EXPECT_FALSE(holds(noRuns, *start, nullptr, nullptr));
}

TEST(Tour, TheStudyRequestAsksForWhatTheQuestionReads) {
  const Tour& t = builtinTour();
  for (const TourStep& s : t.steps) {
    const StudyRequest r = tourQuestionRequest(*s.question);
    if (s.id == "time_domain") {
      EXPECT_TRUE(r.timeDomain);
    }
    if (s.id == "df_limits") {
      EXPECT_TRUE(r.identification);
    }
    if (s.id == "waterbed") {
      EXPECT_FALSE(r.timeDomain);
      EXPECT_FALSE(r.identification);
      EXPECT_EQ(r.only, std::vector<std::string>{"pid"});
    }
    const StudyRequest f = tourStudyRequest(s);
    EXPECT_TRUE(f.responses);
    // The step's study holds every controller its question reads, shown or not.
    if (!f.only.empty()) {
      for (const std::string& name : r.only) EXPECT_NE(std::find(f.only.begin(), f.only.end(), name), f.only.end()) << s.id;
    }
    if (std::find(s.figures.begin(), s.figures.end(), "sensitivity") != s.figures.end()) {
      EXPECT_TRUE(f.identification);
    }
  }
}

TEST(Tour, AStepStudyHoldsTheControllersItsQuestionReadsThoughItShowsFewer) {
  // Shows only Reset PID A, asks about A against the PID: the handout's answer needs the PID's runs.
  const Tour t = parseTour(tourWith(R"("figures": ["tracking"], "show": ["reset_a"], "question": {"prompt": "?", "choices": [
      {"text": "a", "when": {"quantity": "tracking_rms_nm", "controller": "reset_a", "less_than": "pid"}},
      {"text": "b", "when": {"quantity": "tracking_rms_nm", "controller": "reset_a", "greater_than": "pid"}}]})"));
  const StudyRequest r = tourStudyRequest(t.steps.front());
  EXPECT_EQ(r.only, (std::vector<std::string>{"reset_a", "pid"}));
  EXPECT_TRUE(r.timeDomain);
  const auto study = runStudy(t.steps.front().design, r);
  EXPECT_TRUE(study->find("pid")->tracking.has_value());
}

}  // namespace
}  // namespace resetlab
