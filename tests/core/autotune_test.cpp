// SPDX-License-Identifier: GPL-3.0-or-later
// The tuner against independent oracles: a brute-force sweep through runStudy, the study of the
// tuned design, the definition of the Pareto front; and its determinism, cancellation and
// progress.
#include "resetlab/tuning/autotune.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <limits>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/structures/structure_registry.hpp"
#include "resetlab/study/study.hpp"

namespace resetlab {
namespace {

TuningSettings defaultResetB(int budget) {
  TuningSettings s;
  s.controller = "reset_b";
  s.budget = budget;
  return s;
}

// The default tuning of Reset PID B, run once for the tests that read it.
const AutotuneResult& defaultRun() {
  static const AutotuneResult r = autotune(paperDesign(), defaultResetB(400));
  return r;
}

// Cancel must stop a run within 100 ms (the tuner's contract). Under AddressSanitizer (the test
// build, CMakePresets.json) every candidate evaluation runs about ten times slower, so there the
// tests allow ten times that; a build without sanitizers checks the 100 ms.
constexpr double kCancelWithinMs = RESETLAB_SANITIZED_BUILD ? 1000.0 : 100.0;

TEST(Autotune, FindsTheOptimumOfABruteForceSweep) {
  // Reset PID B at 200 Hz with γ as the only variable: the RMS tracking error has a minimum near
  // γ = −0.75 (24.3 nm) inside [−0.9, −0.5]. The sweep computes it through runStudy on 201 points.
  const Design design = paperDesign();
  double sweptBest = std::numeric_limits<double>::infinity(), sweptGamma = 0.0;
  for (int i = 0; i <= 200; ++i) {
    Design d = design;
    const double gamma = -0.9 + 0.4 * i / 200.0;
    d.controllers[2].parameters.set("gamma", gamma);
    StudyRequest request;
    request.timeDomain = true;
    request.only = {"reset_b"};
    const std::shared_ptr<const StudyResult> study = runStudy(d, request);
    const ControllerResult& c = *study->find("reset_b");
    if (c.tracking && c.tracking->rms < sweptBest) {
      sweptBest = c.tracking->rms;
      sweptGamma = gamma;
    }
  }
  ASSERT_TRUE(std::isfinite(sweptBest));
  ASSERT_GT(sweptGamma, -0.85);
  ASSERT_LT(sweptGamma, -0.6);

  TuningSettings s;
  s.controller = "reset_b";
  s.objective = TuningObjective::Tracking;
  s.vary = {"gamma"};
  s.bounds["gamma"] = {-0.9, -0.5};
  s.constraints = {parseConstraint("no_divergence")};
  s.budget = 120;
  const AutotuneResult r = autotune(design, s);
  ASSERT_TRUE(r.found);
  const TuningEvaluation& best = r.bestEvaluation();
  // Within the sampled loop's own roughness (±0.1 % between neighbouring γ) of the swept minimum.
  EXPECT_LE(best.metrics.tracking.rms, sweptBest * 1.003) << "swept " << sweptBest << " at γ = " << sweptGamma;
  EXPECT_NEAR(best.values[0], sweptGamma, 0.05);
  EXPECT_LE(r.evaluations.size(), 120u);
}

TEST(Autotune, ConstraintsHoldAtTheTunedDesign) {
  const AutotuneResult& r = defaultRun();
  ASSERT_TRUE(r.found);
  EXPECT_LE(r.evaluations.size(), 400u);
  // The oracle: the pipeline on the whole tuned design, as `analyze` runs it.
  StudyRequest request;
  request.timeDomain = true;
  const std::shared_ptr<const StudyResult> study = runStudy(r.tuned, request);
  const ControllerResult& c = *study->find("reset_b");
  ASSERT_TRUE(c.ok());
  ASSERT_TRUE(c.metrics.phaseMarginDeg && c.tracking && c.noise);
  EXPECT_GE(*c.metrics.phaseMarginDeg, 40.0);
  EXPECT_LE(c.metrics.peakSensitivityDb, 6.0);
  // Bit for bit what the search found.
  const CandidateMetrics& m = r.bestEvaluation().metrics;
  EXPECT_EQ(c.tracking->rms, m.tracking.rms);
  EXPECT_EQ(c.noise->rms, m.precision.rms);
  EXPECT_EQ(*c.metrics.phaseMarginDeg, *m.phaseMarginDeg);
  // γ was varied: the tuned file holds it as a number; the other controllers are untouched.
  ASSERT_TRUE(r.tuned.find("reset_b")->parameters.number("gamma"));
  EXPECT_EQ(*r.tuned.find("reset_b")->parameters.number("gamma"), r.bestEvaluation().values[0]);
  EXPECT_EQ(*r.tuned.find("reset_a"), *paperDesign().find("reset_a"));
  // It improves on the start, which is feasible (PM 45°, peak |S| 2.8 dB).
  ASSERT_TRUE(r.start().feasible);
  EXPECT_LT(r.bestEvaluation().score, r.start().score);
}

TEST(Autotune, ParetoFrontIsFeasibleAndNonDominated) {
  const AutotuneResult& r = defaultRun();
  ASSERT_FALSE(r.pareto.empty());
  std::vector<bool> onFront(r.evaluations.size(), false);
  for (std::size_t i : r.pareto) {
    onFront[i] = true;
    EXPECT_TRUE(r.evaluations[i].feasible);
  }
  for (std::size_t i = 0; i < r.evaluations.size(); ++i) {
    const TuningEvaluation& a = r.evaluations[i];
    if (!a.feasible) continue;
    bool dominated = false;
    for (const TuningEvaluation& b : r.evaluations) {
      if (!b.feasible) continue;
      const double ta = a.metrics.tracking.rms, pa = a.metrics.precision.rms;
      const double tb = b.metrics.tracking.rms, pb = b.metrics.precision.rms;
      dominated = dominated || (tb <= ta && pb <= pa && (tb < ta || pb < pa));
    }
    if (onFront[i]) {
      EXPECT_FALSE(dominated) << i;
    }
  }
}

TEST(Autotune, TheSameSeedGivesTheSameResult) {
  // A short search (its sample and some of the local search) twice with seed 1, once with seed 2.
  const AutotuneResult a = autotune(paperDesign(), defaultResetB(120));
  const AutotuneResult b = autotune(paperDesign(), defaultResetB(120));
  ASSERT_EQ(a.evaluations.size(), b.evaluations.size());
  for (std::size_t i = 0; i < a.evaluations.size(); ++i) {
    EXPECT_EQ(a.evaluations[i].values, b.evaluations[i].values) << i;
    EXPECT_EQ(a.evaluations[i].score, b.evaluations[i].score) << i;
  }
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.pareto, b.pareto);
  EXPECT_EQ(serializeDesign(a.tuned), serializeDesign(b.tuned));

  TuningSettings other = defaultResetB(120);
  other.seed = 2;
  const AutotuneResult c = autotune(paperDesign(), other);
  EXPECT_NE(a.evaluations[1].values, c.evaluations[1].values);
}

TEST(Autotune, CancelStopsWithin100msAndLeavesTheDesignUnchanged) {
  const Design design = paperDesign();
  const std::string before = serializeDesign(design);
  CancelFlag cancel{false};
  std::chrono::steady_clock::time_point cancelledAt;
  std::size_t seen = 0;
  AutotuneOptions options;
  options.cancel = &cancel;
  options.progress = [&](const AutotuneProgress& p) {
    seen = p.evaluations;
    if (p.evaluations == 60 && !cancel) {
      cancelledAt = std::chrono::steady_clock::now();
      cancel = true;
    }
  };
  const AutotuneResult r = autotune(design, defaultResetB(100000), options);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - cancelledAt).count();
  EXPECT_LE(ms, kCancelWithinMs);
  EXPECT_TRUE(r.cancelled);
  EXPECT_FALSE(r.found);
  EXPECT_LT(seen, 200u);
  EXPECT_EQ(serializeDesign(r.tuned), before);
  EXPECT_EQ(serializeDesign(design), before);
}

TEST(Autotune, CancelFromAnotherThreadDuringTheLocalSearch) {
  CancelFlag cancel{false};
  std::atomic<bool> localPhase{false};
  AutotuneOptions options;
  options.cancel = &cancel;
  options.progress = [&](const AutotuneProgress& p) {
    if (p.evaluations > 300) localPhase = true;  // the sample of a 1200 budget is 300 points
  };
  std::chrono::steady_clock::time_point cancelledAt;
  std::thread canceller([&] {
    while (!localPhase) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    cancelledAt = std::chrono::steady_clock::now();
    cancel = true;
  });
  const AutotuneResult r = autotune(paperDesign(), defaultResetB(1200), options);
  const auto returned = std::chrono::steady_clock::now();
  canceller.join();
  const double ms = std::chrono::duration<double, std::milli>(returned - cancelledAt).count();
  EXPECT_LE(ms, kCancelWithinMs);
  EXPECT_TRUE(r.cancelled);
  EXPECT_FALSE(r.found);
  EXPECT_LT(r.evaluations.size(), 1200u);
}

TEST(Autotune, ProgressReportsTheBestSoFar) {
  std::mutex m;
  std::vector<std::size_t> counts;
  std::vector<double> bests;
  bool hadStudy = true;
  AutotuneOptions options;
  options.progress = [&](const AutotuneProgress& p) {
    const std::lock_guard<std::mutex> lock(m);
    counts.push_back(p.evaluations);
    EXPECT_EQ(p.budget, 60u);
    if (p.best) {
      bests.push_back(p.best->score);
      hadStudy = hadStudy && p.bestStudy && p.bestStudy->find("reset_b")->trackingRun;
    }
  };
  const AutotuneResult r = autotune(paperDesign(), defaultResetB(60), options);
  ASSERT_EQ(counts.size(), r.evaluations.size());
  for (std::size_t i = 0; i < counts.size(); ++i) EXPECT_EQ(counts[i], i + 1);
  for (std::size_t i = 1; i < bests.size(); ++i) EXPECT_LE(bests[i], bests[i - 1]);
  EXPECT_EQ(bests.back(), r.bestEvaluation().score);
  EXPECT_TRUE(hadStudy);
}

TEST(Autotune, AnInfeasibleConstraintSetIsReportedNotThrown) {
  TuningSettings s = defaultResetB(40);
  s.constraints = {parseConstraint("pm>=40"), parseConstraint("peak_s_db<=0")};  // |S| peaks above 0 dB
  const AutotuneResult r = autotune(paperDesign(), s);
  EXPECT_FALSE(r.found);
  EXPECT_FALSE(r.cancelled);
  EXPECT_EQ(serializeDesign(r.tuned), serializeDesign(paperDesign()));
  EXPECT_TRUE(r.pareto.empty());
  const std::string why = describeFailedConstraints(r.bestEvaluation());
  EXPECT_NE(why.find("peak_s_db<=0 ("), std::string::npos) << why;
  EXPECT_EQ(why.find("pm>=40"), std::string::npos) << why;
}

TEST(Autotune, PseudoSensitivityConstraint) {
  TuningSettings s = defaultResetB(30);
  s.constraints = {parseConstraint("peak_s_inf_db<=8")};
  const AutotuneResult r = autotune(paperDesign(), s);
  ASSERT_TRUE(r.bestEvaluation().metrics.peakPseudoSensitivityDb);
  if (r.found) {
    EXPECT_LE(*r.bestEvaluation().metrics.peakPseudoSensitivityDb, 8.0);
  }
}

TEST(Autotune, StartOutsideTheBoundsIsNotTheResult) {
  TuningSettings s = defaultResetB(30);
  s.vary = {"alpha"};
  s.bounds["alpha"] = {1.0, 1.5};
  const AutotuneResult r = autotune(paperDesign(), s);
  EXPECT_EQ(r.start().values, std::vector<double>{0.7});
  EXPECT_NE(r.best, 0u);
  EXPECT_GE(r.bestEvaluation().values[0], 1.0);
  EXPECT_EQ(r.evaluations[1].values, std::vector<double>{1.0});  // the start clamped into the bounds
}

TEST(Autotune, BadSettingsAreBadInput) {
  TuningSettings s = defaultResetB(100);
  s.controller.clear();
  EXPECT_THROW(autotune(paperDesign(), s), InputError);
  s = defaultResetB(100);
  s.vary = {"gamma"};
  s.bounds["gamma"] = {0.3, 0.3};
  EXPECT_THROW(autotune(paperDesign(), s), InputError);
}

TEST(Autotune, VariesTheResetBandOfARigDesign) {
  // The band δ of a reset law as a decision variable (reset_band), on the rig example. The oracle:
  // the study of the tuned design, as `analyze` runs it, gives the best candidate's numbers bit for
  // bit, and the tuned file holds the best δ under reset_law.
  const Design design = loadDesign(std::string(RESETLAB_EXAMPLES_DIR) + "/rig_reset_laws_design.json");
  TuningSettings s;
  s.controller = "reset_b_band";
  s.objective = TuningObjective::Tracking;
  s.vary = {"reset_band"};
  s.bounds["reset_band"] = {0.0, 4e-8};
  s.constraints = {parseConstraint("no_divergence")};
  s.budget = 24;
  const AutotuneResult r = autotune(design, s);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.start().values, std::vector<double>{1e-8});
  const TuningEvaluation& best = r.bestEvaluation();
  ASSERT_EQ(best.values.size(), 1u);
  EXPECT_GE(best.values[0], 0.0);
  EXPECT_LE(best.values[0], 4e-8);
  const ControllerSpec& tuned = *r.tuned.find("reset_b_band");
  EXPECT_EQ(tuned.resetLaw.band, best.values[0]);
  EXPECT_EQ(tuned.resetLaw.dwell, 0.0);
  EXPECT_EQ(*r.tuned.find("reset_b_dwell"), *design.find("reset_b_dwell"));
  StudyRequest request;
  request.timeDomain = true;
  const std::shared_ptr<const StudyResult> study = runStudy(r.tuned, request);
  const ControllerResult& c = *study->find("reset_b_band");
  ASSERT_TRUE(c.ok());
  ASSERT_TRUE(c.tracking && c.noise);
  EXPECT_EQ(c.tracking->rms, best.metrics.tracking.rms);
  EXPECT_EQ(c.noise->rms, best.metrics.precision.rms);
  EXPECT_EQ(c.metrics.peakSensitivityDb, best.metrics.peakSensitivityDb);
}

TEST(Autotune, ResetLawVariablesNameTheirKeyWhenBad) {
  const auto message = [](const Design& design, const TuningSettings& s) {
    try {
      autotune(design, s);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  TuningSettings s;
  s.controller = "pid";  // a linear controller has no reset law
  s.vary = {"dwell"};
  s.budget = 10;
  const std::string linear = message(paperDesign(), s);
  EXPECT_NE(linear.find("tuning.vary"), std::string::npos) << linear;
  EXPECT_NE(linear.find("dwell"), std::string::npos) << linear;
  s.controller = "reset_b";
  s.vary = {"reset_band"};
  s.bounds["reset_band"] = {-1e-9, 1e-8};
  const std::string negative = message(paperDesign(), s);
  EXPECT_NE(negative.find("tuning.bounds.reset_band"), std::string::npos) << negative;
  s.bounds.clear();  // default bounds [0, 2δ] are empty for the zero crossing's δ = 0
  const std::string empty = message(paperDesign(), s);
  EXPECT_NE(empty.find("tuning.bounds.reset_band"), std::string::npos) << empty;
  s.vary = {"reset_bnad"};
  const std::string unknown = message(paperDesign(), s);
  EXPECT_NE(unknown.find("reset_bnad"), std::string::npos) << unknown;
  // A HIGS never resets, so it has no reset law to vary.
  Design higs = paperDesign();
  higs.controllers.push_back(structureOf("higs_pid").defaults("higs_pid", "PID + HIGS integrator"));
  s.controller = "higs_pid";
  s.vary = {"reset_band"};
  s.bounds.clear();
  const std::string noLaw = message(higs, s);
  EXPECT_NE(noLaw.find("tuning.vary"), std::string::npos) << noLaw;
  EXPECT_NE(noLaw.find("reset_band"), std::string::npos) << noLaw;
}

}  // namespace
}  // namespace resetlab
