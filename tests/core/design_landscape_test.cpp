// SPDX-License-Identifier: GPL-3.0-or-later
// The design landscape of a Reset PID: its phase margins against the loop written out by hand,
// the tracking errors, progress, cancellation and bad input; and the cache its owner passes in.
#include "resetlab/study/design_landscape.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <thread>

#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/study/landscape_cache.hpp"

namespace resetlab {
namespace {

using cd = std::complex<double>;

// L_DF(jω)/Kp of the paper's Reset PID written out from DESIGN §3.2 and §3.5 (ratios 10, 5, 7):
// the GFORE's H₁ = ω_r/(jω + ω_r)·(1 + jΘ), Θ in closed form, times Σ_nr/Kp and the stage.
cd resetLoopUnitGain(double w, double wc, double gamma, double alpha, const MassSpringDamper& m) {
  const double wi = wc / 10.0, wd = wc / 5.0, wl = 7.0 * wc, wr = alpha * wd;
  const double e = std::exp(-kPi * wr / w);
  const double theta = (2.0 * w * w / kPi) * (1.0 - gamma) * (1.0 + e) / ((1.0 + gamma * e) * (w * w + wr * wr));
  const cd s(0.0, w);
  const cd h1 = wr / (s + wr) * cd(1.0, theta);
  return h1 * (1.0 + wi / s) * (1.0 + s / wd) / (s / wl + 1.0) / (m.mass * s * s + m.damping * s + m.stiffness);
}

// The paper study as the landscape step finds it: tuned, with the time-domain inputs.
std::shared_ptr<const StudyResult> paperStudy() {
  StudyRequest r;
  r.timeDomain = true;
  r.only = {"reset_a"};
  return runStudy(paperDesign(), r);
}

TEST(DesignLandscape, PhaseMarginsMatchTheHandWrittenLoop) {
  const auto study = paperStudy();
  LandscapeGridSpec grid;
  grid.gammaMin = -0.5;
  grid.gammaMax = 0.0;
  grid.gammaPoints = 3;
  grid.alphaMin = 0.5;
  grid.alphaMax = 1.1;
  grid.alphaPoints = 4;
  LandscapeOptions o;
  o.tracking = false;
  const DesignLandscape l = computeDesignLandscape(*study, "reset_a", grid, o);
  ASSERT_EQ(l.gamma.size(), 3u);
  ASSERT_EQ(l.alpha.size(), 4u);
  ASSERT_EQ(l.phaseMarginDeg.size(), 12u);
  EXPECT_TRUE(l.trackingRms.empty());
  EXPECT_EQ(l.gamma[1], -0.25);
  EXPECT_NEAR(l.alpha[1], 0.7, 1e-12);
  const double wc = hzToRadPerSec(150.0);
  const MassSpringDamper& m = study->design.plant.model;
  int checked = 0;
  for (std::size_t ia = 0; ia < l.alpha.size(); ++ia)
    for (std::size_t ig = 0; ig < l.gamma.size(); ++ig) {
      const double g = l.gamma[ig], a = l.alpha[ia];
      const double kp = 1.0 / std::abs(resetLoopUnitGain(wc, wc, g, a, m));
      // Only where ω_c is the first crossing from above: |L| > 1 everywhere below it.
      bool first = true;
      for (double f = 0.1; f < 149.0; f *= 1.02)
        first = first && kp * std::abs(resetLoopUnitGain(hzToRadPerSec(f), wc, g, a, m)) > 1.0;
      if (!first) continue;
      const double pm = 180.0 + radToDeg(std::arg(resetLoopUnitGain(wc, wc, g, a, m)));
      EXPECT_NEAR(l.at(l.phaseMarginDeg, ig, ia), pm, 1e-3) << "γ " << g << " α " << a;
      ++checked;
    }
  EXPECT_GE(checked, 6);
  // More reset (smaller γ) gives more phase margin, as the GFORE phase says.
  for (std::size_t ia = 0; ia < l.alpha.size(); ++ia)
    EXPECT_GT(l.at(l.phaseMarginDeg, 0, ia), l.at(l.phaseMarginDeg, 2, ia));
}

TEST(DesignLandscape, TrackingErrorsAreThoseOfTheStudyRule) {
  const auto study = paperStudy();
  LandscapeGridSpec grid;
  grid.gammaMin = -0.6;
  grid.gammaMax = 0.9;
  grid.gammaPoints = 6;
  grid.alphaPoints = 3;
  const DesignLandscape l = computeDesignLandscape(*study, "reset_a", grid);
  ASSERT_EQ(l.trackingRms.size(), l.phaseMarginDeg.size());
  std::size_t finite = 0;
  for (double v : l.trackingRms) {
    EXPECT_TRUE(std::isnan(v) || (v > 0.0 && std::isfinite(v)));
    finite += std::isfinite(v) ? 1 : 0;
  }
  EXPECT_GT(finite, 0u);
  // At γ = 0.9 the phase margin is negative: the loop is unstable.
  for (std::size_t ia = 0; ia < l.alpha.size(); ++ia) EXPECT_LT(l.at(l.phaseMarginDeg, 5, ia), 0.0);
  EXPECT_NEAR(l.designGamma, *study->find("reset_a")->gamma, 1e-15);
  // The point at the design's own (γ, α) is the design: tuned alike, its RMS is the study's.
  LandscapeGridSpec own;
  own.gammaMin = *study->find("reset_a")->gamma;
  own.gammaMax = 0.95;
  own.gammaPoints = 2;
  own.alphaMin = 0.7;
  own.alphaMax = 0.8;
  own.alphaPoints = 2;
  const DesignLandscape at = computeDesignLandscape(*study, "reset_a", own);
  EXPECT_DOUBLE_EQ(at.at(at.trackingRms, 0, 0), study->find("reset_a")->tracking->rms);
}

TEST(DesignLandscape, ReportsProgressAndRejectsBadInput) {
  const auto study = paperStudy();
  LandscapeGridSpec grid;
  grid.gammaPoints = 4;
  grid.alphaPoints = 3;
  LandscapeOptions o;
  o.tracking = false;
  std::size_t calls = 0, last = 0;
  o.progress = [&](std::size_t finished, std::size_t total) {
    ++calls;
    last = finished;
    EXPECT_EQ(total, 12u);
  };
  computeDesignLandscape(*study, "reset_a", grid, o);
  EXPECT_EQ(calls, 12u);
  EXPECT_EQ(last, 12u);

  EXPECT_THROW(computeDesignLandscape(*study, "pid", grid), InputError);
  EXPECT_THROW(computeDesignLandscape(*study, "nope", grid), InputError);
  LandscapeGridSpec bad = grid;
  bad.gammaMin = -1.0;
  EXPECT_THROW(computeDesignLandscape(*study, "reset_a", bad), InputError);
  bad = grid;
  bad.alphaPoints = 1;
  EXPECT_THROW(computeDesignLandscape(*study, "reset_a", bad), InputError);
  bad = grid;
  bad.alphaMin = 0.0;
  EXPECT_THROW(computeDesignLandscape(*study, "reset_a", bad), InputError);
}

// A landscape cancelled while it runs stops within 50 ms: no further point starts, and every
// point in flight is one tuning and one short run.
TEST(DesignLandscape, CancelStopsItWithin50Ms) {
  const auto study = paperStudy();
  LandscapeGridSpec grid;
  grid.gammaPoints = 200;
  grid.alphaPoints = 200;  // 40 000 points: many seconds if it did not stop
  CancelFlag cancel{false};
  LandscapeOptions o;
  o.cancel = &cancel;
  std::chrono::steady_clock::time_point cancelledAt;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    cancelledAt = std::chrono::steady_clock::now();
    cancel = true;
  });
  const DesignLandscape l = computeDesignLandscape(*study, "reset_a", grid, o);
  const auto returned = std::chrono::steady_clock::now();
  canceller.join();
  EXPECT_TRUE(l.cancelled);
  const double ms = std::chrono::duration<double, std::milli>(returned - cancelledAt).count();
  EXPECT_LT(ms, 50.0) << "the landscape took " << ms << " ms to stop";
  std::size_t unfinished = 0;
  for (double v : l.phaseMarginDeg) unfinished += std::isnan(v) ? 1 : 0;
  EXPECT_GT(unfinished, 30000u);
}

TEST(DesignLandscape, CacheKeyFollowsWhatTheLandscapeDependsOn) {
  const Design d = paperDesign();
  const LandscapeGridSpec grid;
  const std::string key = landscapeCacheKey(d, "reset_a", grid, true);
  EXPECT_NE(key, landscapeCacheKey(d, "reset_b", grid, true));
  EXPECT_NE(key, landscapeCacheKey(d, "reset_a", grid, false));
  LandscapeGridSpec other = grid;
  other.alphaPoints = 5;
  EXPECT_NE(key, landscapeCacheKey(d, "reset_a", other, true));
  Design edited = d;
  edited.controllers[2].parameters.set("alpha", 0.5);  // reset_b: another controller
  edited.scenario.noise.seed = 7;     // the noise run: not in the landscape
  EXPECT_EQ(key, landscapeCacheKey(edited, "reset_a", grid, true));
  edited.controllers[1].parameters.set("alpha", 0.5);  // reset_a itself
  EXPECT_NE(key, landscapeCacheKey(edited, "reset_a", grid, true));
  Design stage = d;
  stage.plant.model.mass *= 2.0;
  EXPECT_NE(key, landscapeCacheKey(stage, "reset_a", grid, true));
  Design trajectory = d;
  trajectory.scenario.trajectory.amplitude = 200e-9;
  EXPECT_NE(key, landscapeCacheKey(trajectory, "reset_a", grid, true));
  EXPECT_EQ(landscapeCacheKey(d, "reset_a", grid, false), landscapeCacheKey(trajectory, "reset_a", grid, false));
}

TEST(LandscapeCache, KeepsTheMostRecentEntries) {
  LandscapeCache cache(2);
  const auto a = std::make_shared<const DesignLandscape>();
  const auto b = std::make_shared<const DesignLandscape>();
  const auto c = std::make_shared<const DesignLandscape>();
  cache.insert("a", a);
  cache.insert("b", b);
  EXPECT_EQ(cache.find("a"), a);  // a is now the most recent
  cache.insert("c", c);           // drops b
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(cache.find("b"), nullptr);
  EXPECT_EQ(cache.find("a"), a);
  EXPECT_EQ(cache.find("c"), c);
  cache.insert("a", c);  // replaces
  EXPECT_EQ(cache.find("a"), c);
  EXPECT_EQ(cache.size(), 2u);
  cache.clear();
  EXPECT_EQ(cache.size(), 0u);
}

}  // namespace
}  // namespace resetlab
