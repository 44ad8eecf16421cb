// SPDX-License-Identifier: GPL-3.0-or-later
// The study pipeline: what each part adds, the one summary rule, reuse of an earlier result (it
// must equal a fresh computation, and reuse exactly what an edit left unchanged), streaming,
// cancellation and bad requests.
#include "resetlab/study/study.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "resetlab/harmonics/closed_loop_harmonics.hpp"
#include "resetlab/study/controller_responses.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/study/design_landscape.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/study/landscape_cache.hpp"

namespace resetlab {
namespace {

// The paper's design with B tuned by the paper's theoretical rule (Kp raised to the PID's HF
// gain), so that B refers to the PID.
Design designWithBReferringToThePid() {
  Design d = paperDesign();
  for (ControllerSpec& s : d.controllers) {
    if (s.name != "reset_b") continue;
    s.parameters.set("gain_rule", std::string("match_pid_hf"));
    s.parameters.set("reference", std::string("pid"));
  }
  return d;
}

ControllerSpec& spec(Design& d, const std::string& name) {
  for (ControllerSpec& s : d.controllers)
    if (s.name == name) return s;
  throw std::logic_error("no controller " + name);
}

ControllerResult& result(StudyResult& s, const std::string& name) {
  for (ControllerResult& c : s.controllers)
    if (c.spec.name == name) return c;
  throw std::logic_error("no controller " + name);
}

StudyRequest everyRun() {
  StudyRequest r;
  r.responses = true;
  r.timeDomain = true;
  return r;
}

StudyRequest after(const StudyResult& previous, StudyRequest r = {}) {
  r.previous = &previous;
  return r;
}

// A value no tuning returns: where it survives, the previous result was reused.
constexpr double kMarker = -12345.0;

StudyResult markedPrevious(const Design& d) {
  StudyResult previous = *runStudy(d);
  for (ControllerResult& c : previous.controllers) c.kp = kMarker;
  return previous;
}

TEST(Study, TuningAloneLeavesTheOtherPartsEmpty) {
  const auto s = runStudy(paperDesign());
  ASSERT_EQ(s->controllers.size(), 3u);
  EXPECT_FALSE(s->inputs);
  EXPECT_FALSE(s->landscape);
  EXPECT_FALSE(s->cancelled);
  for (const ControllerResult& c : s->controllers) {
    EXPECT_TRUE(c.ok()) << c.spec.name;
    EXPECT_FALSE(c.responses || c.trackingRun || c.noiseRun || c.tracking || c.identification) << c.spec.name;
  }
}

// Every front end takes its numbers from the pipeline's one summary rule: the tracking RMS and max
// over [end of the first move, end of the last move] of the recorded run, the noise ones over the
// last window of the noise run.
TEST(Study, SummariesAreThoseOfTheRecordedRuns) {
  const auto s = runStudy(paperDesign(), everyRun());
  ASSERT_TRUE(s->inputs);
  EXPECT_EQ(s->inputs->firstMoveEnd, 1090u);
  EXPECT_EQ(s->inputs->lastMoveEnd, 8650u);
  for (const ControllerResult& c : s->controllers) {
    ASSERT_FALSE(c.timeDomainError) << *c.timeDomainError;
    ASSERT_TRUE(c.trackingRun && c.noiseRun && c.tracking && c.noise) << c.spec.name;
    const std::vector<double>& e = c.trackingRun->e;
    ASSERT_EQ(e.size(), 9651u);  // the 0.05 s settle is simulated
    double sum = 0.0, max = 0.0;
    for (std::size_t k = 1090; k <= 8650; ++k) {
      sum += e[k] * e[k];
      max = std::max(max, std::abs(e[k]));
    }
    EXPECT_DOUBLE_EQ(c.tracking->rms, std::sqrt(sum / 7561.0)) << c.spec.name;
    EXPECT_DOUBLE_EQ(c.tracking->max, max) << c.spec.name;
    const ErrorSummary n = settledError(*c.noiseRun, 0.5);
    EXPECT_EQ(*c.noise, n) << c.spec.name;
    EXPECT_LT(c.tracking->max, 1e-6) << c.spec.name;
    EXPECT_EQ(c.trackingRun->r, s->inputs->tracking.reference);
    EXPECT_EQ(c.noiseRun->t.size(), 20001u);
  }
  EXPECT_GT(s->find("reset_a")->trackingRun->resetCount, 0u);
  EXPECT_EQ(s->find("pid")->noiseRun->resetCount, 0u);
}

TEST(Study, ResponsesAreTheDescribingFunctionLoop) {
  const auto s = runStudy(paperDesign(), everyRun());
  for (const ControllerResult& c : s->controllers) {
    ASSERT_TRUE(c.responses) << c.spec.name;
    const ControllerResponses& r = *c.responses;
    ASSERT_EQ(r.loop.size(), static_cast<std::size_t>(kLoopResponsePoints));
    EXPECT_DOUBLE_EQ(r.loopOmega.front(), hzToRadPerSec(1.0));
    EXPECT_DOUBLE_EQ(r.loopOmega.back(), hzToRadPerSec(1e4));
    for (std::size_t i = 0; i < r.loop.size(); i += 50) {
      const Complex l = controllerResponse(c.controller, r.loopOmega[i]) * s->plant.at(r.loopOmega[i]);
      EXPECT_EQ(r.loop[i], l);
      EXPECT_NEAR(std::abs(r.sensitivity[i] + r.complementary[i] - 1.0), 0.0, 1e-12);
    }
    EXPECT_EQ(r.leadWithoutReset.empty(), !c.lead.reset) << c.spec.name;
  }
}

// A run that diverges is kept (shown up to the divergence) and named, and stops neither the other
// controllers nor the other run of the same controller.
TEST(Study, ADivergedRunIsReportedWithItsTime) {
  Design d = paperDesign();
  spec(d, "pid").crossoverHz = 1900.0;
  spec(d, "pid").phaseMarginDeg = 5.0;
  spec(d, "reset_a").phaseMarginDeg = 89.0;  // cannot be tuned
  const auto s = runStudy(d, everyRun());
  const ControllerResult& pid = *s->find("pid");
  ASSERT_TRUE(pid.ok());
  ASSERT_TRUE(pid.timeDomainError);
  EXPECT_EQ(pid.timeDomainError->rfind("pid: the tracking simulation diverged at t = ", 0), 0u) << *pid.timeDomainError;
  EXPECT_FALSE(pid.tracking || pid.noise);
  ASSERT_TRUE(pid.trackingRun && pid.noiseRun);
  EXPECT_TRUE(pid.trackingRun->diverged);
  const ControllerResult& a = *s->find("reset_a");
  EXPECT_FALSE(a.ok());
  EXPECT_FALSE(a.trackingRun || a.timeDomainError);  // not tuned: not run
  EXPECT_TRUE(s->find("reset_b")->tracking);
}

TEST(Study, InputsThatCannotBeBuiltAreNamedOnEveryController) {
  Design d = paperDesign();
  d.samplingHz = 1e6;
  d.scenario.noise.duration = 100.0;  // 10⁸ samples
  for (ControllerSpec& c : d.controllers) c.crossoverHz = 150.0;
  const auto s = runStudy(d, everyRun());
  ASSERT_TRUE(s->inputsError);
  EXPECT_NE(s->inputsError->find("samples"), std::string::npos) << *s->inputsError;
  for (const ControllerResult& c : s->controllers) {
    if (!c.ok()) continue;
    ASSERT_TRUE(c.timeDomainError) << c.spec.name;
    EXPECT_EQ(c.timeDomainError->rfind(c.spec.name + ": ", 0), 0u);
  }
}

TEST(Study, OnlyTheNamedControllersAreRun) {
  StudyRequest r = everyRun();
  r.only = {"reset_a"};
  const auto s = runStudy(paperDesign(), r);
  for (const ControllerResult& c : s->controllers) {
    EXPECT_TRUE(c.ok()) << c.spec.name;  // every controller is tuned
    EXPECT_EQ(static_cast<bool>(c.trackingRun), c.spec.name == "reset_a") << c.spec.name;
    EXPECT_EQ(static_cast<bool>(c.responses), c.spec.name == "reset_a") << c.spec.name;
  }
  r.only = {"nope"};
  try {
    runStudy(paperDesign(), r);
    FAIL() << "an unknown controller was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'nope'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("pid, reset_a, reset_b"), std::string::npos) << e.what();
  }
}

TEST(Study, IdentificationUsesTheDesignGridAndStreamsEveryPoint) {
  Design d = paperDesign();
  d.scenario.identification.points = 6;
  StudyRequest r;
  r.identification = true;
  std::mutex m;
  std::map<std::string, std::size_t> streamed;
  r.identificationPoint = [&](const std::string& name, const IdentificationPoint& p) {
    const std::lock_guard<std::mutex> lock(m);
    ++streamed[name];
    EXPECT_EQ(p.total, 6u);
  };
  const auto s = runStudy(d, r);
  for (const ControllerResult& c : s->controllers) {
    ASSERT_TRUE(c.identification) << c.identificationError.value_or("");
    EXPECT_EQ(c.identification->omega, identificationGrid(d.scenario.identification));
    for (std::size_t i = 0; i < 6; ++i) EXPECT_TRUE(std::isfinite(std::abs(c.identification->sensitivity[i])));
    EXPECT_EQ(streamed[c.spec.name], 6u);
  }
  // Taken from an earlier result, the points are streamed again, unchanged.
  streamed.clear();
  StudyRequest again = r;
  again.previous = s.get();
  const auto t = runStudy(d, again);
  for (const ControllerResult& c : t->controllers) {
    EXPECT_EQ(c.identification, s->find(c.spec.name)->identification) << c.spec.name;
    EXPECT_EQ(streamed[c.spec.name], 6u);
  }
}

// The harmonics step: every reset controller (not the PID) on the default grid, its first
// harmonic S¹_wz the DF sensitivity of the responses step, reused while the tuning holds.
TEST(Study, HarmonicsOfTheResetControllersFollowTheirTuning) {
  StudyRequest r;
  r.responses = true;
  r.harmonics = true;
  const auto s = runStudy(paperDesign(), r);
  EXPECT_FALSE(s->find("pid")->harmonics);
  for (const char* name : {"reset_a", "reset_b"}) {
    const ControllerResult& c = *s->find(name);
    ASSERT_TRUE(c.harmonics) << name;
    const ClosedLoopHarmonics& h = *c.harmonics;
    EXPECT_EQ(h.omega.size(), static_cast<std::size_t>(kHarmonicPoints));
    EXPECT_EQ(h.maxOrder, kHarmonicOrder);
    EXPECT_DOUBLE_EQ(h.omega.front(), hzToRadPerSec(responseStartHz()));
    EXPECT_DOUBLE_EQ(h.omega.back(), hzToRadPerSec(responseStopHz(s->design)));
    for (std::size_t i = 0; i < h.omega.size(); i += 20) {
      const Complex df = 1.0 / (1.0 + controllerResponse(c.controller, h.omega[i]) * s->plant.at(h.omega[i]));
      EXPECT_NEAR(std::abs(h.sensitivity(i, 1) - df), 0.0, 1e-12 * std::abs(df)) << name << " " << i;
    }
  }
  Design edited = paperDesign();
  spec(edited, "reset_b").parameters.set("alpha", 0.6);
  StudyRequest again = r;
  again.previous = s.get();
  const auto t = runStudy(edited, again);
  EXPECT_EQ(t->find("reset_a")->harmonics, s->find("reset_a")->harmonics);
  EXPECT_NE(t->find("reset_b")->harmonics, s->find("reset_b")->harmonics);
  r.harmonicOrder = 14;
  EXPECT_THROW(runStudy(paperDesign(), r), InputError);
  r.harmonicOrder = 15;
  r.harmonicsHz = std::vector<double>{-1.0};
  EXPECT_THROW(runStudy(paperDesign(), r), InputError);
}

TEST(Study, PartsArePublishedInOrder) {
  StudyRequest r = everyRun();
  r.harmonics = true;
  r.identification = true;
  r.identificationHz = std::vector<double>{100.0, 300.0};
  r.landscape = LandscapeRequest{"", {-0.5, 0.5, 2, 0.5, 1.0, 2}, true};
  std::vector<StudyPart> parts;
  r.partDone = [&](StudyPart p, const std::shared_ptr<const StudyResult>& partial) {
    parts.push_back(p);
    if (p == StudyPart::TimeDomain) {
      EXPECT_TRUE(partial->find("pid")->tracking);
      EXPECT_FALSE(partial->find("pid")->identification);
    }
  };
  const auto s = runStudy(paperDesign(), r);
  EXPECT_EQ(parts, (std::vector<StudyPart>{StudyPart::Tuning, StudyPart::Responses, StudyPart::Harmonics,
                                           StudyPart::TimeDomain, StudyPart::Identification, StudyPart::Landscape}));
  ASSERT_TRUE(s->landscape) << s->landscapeError.value_or("");
  EXPECT_EQ(s->landscape->controller, "reset_a");  // the first Reset PID
  EXPECT_EQ(s->find("pid")->identification->omega.size(), 2u);
}

TEST(Study, ACancelledStudyStopsAndSaysSo) {
  CancelFlag cancel{false};
  StudyRequest r = everyRun();
  r.identification = true;
  r.cancel = &cancel;
  std::vector<StudyPart> parts;
  r.partDone = [&](StudyPart p, const std::shared_ptr<const StudyResult>&) {
    parts.push_back(p);
    if (p == StudyPart::TimeDomain) cancel = true;
  };
  const auto s = runStudy(paperDesign(), r);
  EXPECT_TRUE(s->cancelled);
  EXPECT_EQ(parts.back(), StudyPart::TimeDomain);
  for (const ControllerResult& c : s->controllers) EXPECT_FALSE(c.identification) << c.spec.name;
}

TEST(Study, TheLandscapeComesFromTheCallersCache) {
  LandscapeCache cache;
  StudyRequest r;
  r.landscape = LandscapeRequest{"reset_a", {-0.5, 0.5, 2, 0.5, 1.0, 2}, true};
  r.landscapeCache = &cache;
  const auto first = runStudy(paperDesign(), r);
  ASSERT_TRUE(first->landscape);
  EXPECT_EQ(cache.size(), 1u);
  Design other = paperDesign();
  spec(other, "reset_b").parameters.set("alpha", 0.5);  // does not change reset_a's landscape
  const auto second = runStudy(other, r);
  EXPECT_EQ(second->landscape, first->landscape);
  r.landscape->controller = "pid";
  EXPECT_THROW(runStudy(paperDesign(), r), InputError);
}

TEST(StudyReuse, EqualsAFreshComputationAfterAnEdit) {
  const Design before = designWithBReferringToThePid();
  Design edited = before;
  spec(edited, "reset_a").parameters.set("gamma", -0.2);
  spec(edited, "reset_a").parameters.set("alpha", 0.5);
  const auto fresh = runStudy(edited, everyRun());
  const auto old = runStudy(before, everyRun());
  const auto reused = runStudy(edited, after(*old, everyRun()));
  ASSERT_EQ(reused->controllers.size(), fresh->controllers.size());
  for (std::size_t i = 0; i < fresh->controllers.size(); ++i) {
    const ControllerResult& f = fresh->controllers[i];
    const ControllerResult& r = reused->controllers[i];
    EXPECT_EQ(r.spec, f.spec);
    EXPECT_EQ(r.kp, f.kp) << f.spec.name;
    EXPECT_EQ(r.gamma, f.gamma) << f.spec.name;
    EXPECT_EQ(r.metrics.phaseMarginDeg, f.metrics.phaseMarginDeg) << f.spec.name;
    EXPECT_EQ(r.metrics.crossover, f.metrics.crossover) << f.spec.name;
    EXPECT_EQ(r.stability.baseLinearStable, f.stability.baseLinearStable) << f.spec.name;
    EXPECT_EQ(r.tracking, f.tracking) << f.spec.name;
    EXPECT_EQ(r.noise, f.noise) << f.spec.name;
    EXPECT_EQ(r.trackingRun->y, f.trackingRun->y) << f.spec.name;
    EXPECT_EQ(r.responses->loop, f.responses->loop) << f.spec.name;
  }
  EXPECT_EQ(*reused->find("reset_a")->gamma, -0.2);
  // What the edit left unchanged is shared, not recomputed; the edited controller is new.
  EXPECT_EQ(reused->inputs, old->inputs);
  EXPECT_EQ(reused->find("pid")->trackingRun, old->find("pid")->trackingRun);
  EXPECT_EQ(reused->find("pid")->responses, old->find("pid")->responses);
  EXPECT_NE(reused->find("reset_a")->trackingRun, old->find("reset_a")->trackingRun);
}

TEST(StudyReuse, RetunesOnlyTheEditedController) {
  const Design before = designWithBReferringToThePid();
  Design edited = before;
  spec(edited, "reset_a").parameters.set("alpha", 0.5);
  const StudyResult previous = markedPrevious(before);
  StudyResult reused = *runStudy(edited, after(previous));
  EXPECT_EQ(result(reused, "pid").kp, kMarker);
  EXPECT_NE(result(reused, "reset_a").kp, kMarker);
  EXPECT_EQ(result(reused, "reset_b").kp, kMarker);
}

// B's Kp comes from the PID: a new PID retunes B although B's own spec is unchanged.
TEST(StudyReuse, RetunesAControllerWhoseReferenceChanged) {
  const Design before = designWithBReferringToThePid();
  Design edited = before;
  spec(edited, "pid").parameters.set("lowpass_ratio", 6.0);
  const StudyResult previous = markedPrevious(before);
  StudyResult reused = *runStudy(edited, after(previous));
  EXPECT_NE(result(reused, "pid").kp, kMarker);
  EXPECT_EQ(result(reused, "reset_a").kp, kMarker);
  EXPECT_NE(result(reused, "reset_b").kp, kMarker);
}

TEST(StudyReuse, RetunesEverythingForAnotherStageRateOrProbe) {
  const Design before = designWithBReferringToThePid();
  Design stage = before;
  stage.plant.model.mass *= 1.1;
  Design rate = before;
  rate.samplingHz = 10000.0;
  Design probe = before;
  probe.probes.highHz = 1000.0;
  const StudyResult previous = markedPrevious(before);
  for (const Design& d : {stage, rate, probe}) {
    const auto reused = runStudy(d, after(previous));
    for (const ControllerResult& c : reused->controllers) EXPECT_NE(c.kp, kMarker) << c.spec.name;
  }
}

// A new scenario keeps every tuning but reruns every controller; a new noise window only
// resummarises.
TEST(StudyReuse, RerunsForANewScenario) {
  const Design before = paperDesign();
  const auto old = runStudy(before, everyRun());
  Design scenario = before;
  scenario.scenario.trajectory.settle = 0.1;
  const auto rerun = runStudy(scenario, after(*old, everyRun()));
  EXPECT_NE(rerun->inputs, old->inputs);
  for (const ControllerResult& c : rerun->controllers) {
    EXPECT_NE(c.trackingRun, old->find(c.spec.name)->trackingRun) << c.spec.name;
    EXPECT_EQ(c.tracking, old->find(c.spec.name)->tracking) << c.spec.name;  // the settle is in no figure
    EXPECT_EQ(c.trackingRun->e.size(), 9651u + 1000u);
  }
  Design window = before;
  window.scenario.noise.window = 0.25;
  const auto resummarised = runStudy(window, after(*old, everyRun()));
  EXPECT_EQ(resummarised->inputs, old->inputs);
  for (const ControllerResult& c : resummarised->controllers)
    EXPECT_EQ(*c.noise, settledError(*c.noiseRun, 0.25)) << c.spec.name;
}

TEST(StudyReuse, KeepsFailuresAndDropsNothingStale) {
  Design before = paperDesign();
  spec(before, "reset_a").phaseMarginDeg = 89.0;  // beyond what the reset lead reaches
  StudyResult previous = *runStudy(before, everyRun());
  ASSERT_FALSE(previous.find("reset_a")->ok());
  Design edited = before;
  spec(edited, "pid").crossoverHz = 120.0;
  const auto reused = runStudy(edited);
  const auto fresh = runStudy(edited, after(previous));
  EXPECT_EQ(fresh->find("reset_a")->error, reused->find("reset_a")->error);
  for (const ControllerResult& c : fresh->controllers) {
    EXPECT_FALSE(c.tracking) << c.spec.name;  // not asked for this time
    EXPECT_FALSE(c.trackingRun) << c.spec.name;
  }
}

TEST(StudyReuse, ValidatesTheNewDesign) {
  Design bad = paperDesign();
  bad.plant.model.mass = -1.0;
  const auto good = runStudy(paperDesign());
  EXPECT_THROW(runStudy(bad, after(*good)), InputError);
}

}  // namespace
}  // namespace resetlab
