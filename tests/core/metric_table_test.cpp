// SPDX-License-Identifier: GPL-3.0-or-later
// The table of metrics: every descriptor complete and its id unique, every tuning constraint
// answered by one metric, values in the metric's unit with its decimals, "none" apart from "not
// computed" and a failure, and the JSON of a controller that cannot be computed null for every id.
#include "resetlab/study/metric_table.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>

#include "resetlab/design/design_io.hpp"
#include "resetlab/study/analysis_json.hpp"

namespace resetlab {
namespace {

using json = nlohmann::json;

// The JSON value at a metric's id ("tracking.rms_nm"); null where a key on the way is missing.
const json* at(const json& o, const std::string& id) {
  const json* v = &o;
  std::size_t from = 0;
  while (true) {
    const std::size_t dot = id.find('.', from);
    const std::string key = id.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (!v->is_object() || !v->contains(key)) return nullptr;
    v = &(*v)[key];
    if (dot == std::string::npos) return v;
    from = dot + 1;
  }
}

ControllerSpec& spec(Design& d, const std::string& name) {
  for (ControllerSpec& c : d.controllers)
    if (c.name == name) return c;
  throw std::runtime_error("no controller " + name);
}

TEST(MetricTable, EveryDescriptorIsCompleteAndItsIdUnique) {
  std::set<std::string> ids;
  for (const MetricDescriptor& m : metricTable()) {
    ASSERT_NE(m.id, nullptr);
    EXPECT_TRUE(ids.insert(m.id).second) << "id " << m.id << " twice";
    ASSERT_NE(m.label, nullptr) << m.id;
    EXPECT_GT(std::string(m.label).size(), 0u) << m.id;
    ASSERT_NE(m.unit, nullptr) << m.id;
    ASSERT_NE(m.definition, nullptr) << m.id;
    EXPECT_GT(std::string(m.definition).size(), 20u) << m.id;
    ASSERT_NE(m.none, nullptr) << m.id;
    ASSERT_NE(m.read, nullptr) << m.id;
    EXPECT_GE(m.digits, 0) << m.id;
    if (m.kind != MetricKind::Number) {
      EXPECT_STREQ(m.unit, "") << m.id << ": a verdict has no unit";
    }
    EXPECT_EQ(findMetric(m.id), &m) << m.id;
    // An id is a JSON path of lower-case keys.
    for (char ch : std::string(m.id))
      EXPECT_TRUE(std::islower(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.') << m.id;
  }
  EXPECT_EQ(findMetric("no_such_metric"), nullptr);
  // DESIGN §6.2: the contract's keys are metrics.
  for (const char* id :
       {"kp", "gamma", "crossover_hz", "phase_margin_deg", "gain_margin_db", "bandwidth_hz", "peak_sensitivity_db",
        "lf_gain_db", "hf_gain_db", "stability.base_linear", "stability.h_beta", "tracking.rms_nm", "tracking.max_nm",
        "noise.rms_nm", "noise.max_nm", "harmonics.pseudo_sensitivity_peak_db", "harmonics.max_resets_per_period"})
    EXPECT_NE(findMetric(id), nullptr) << id;
}

TEST(MetricTable, EveryConstraintQuantityIsOneMetric) {
  for (const char* name : {"pm>=40", "gm_db>=6", "peak_s_db<=6", "peak_s_inf_db<=7", "bandwidth_hz>=100",
                           "tracking_rms_nm<=20", "tracking_max_nm<=50", "precision_rms_nm<=3", "precision_max_nm<=8",
                           "no_divergence", "base_linear_stable", "h_beta"}) {
    const TuningConstraint c = parseConstraint(name);
    int carriers = 0;
    for (const MetricDescriptor& m : metricTable()) carriers += m.constraint == c.quantity ? 1 : 0;
    EXPECT_EQ(carriers, 1) << name;
    const MetricDescriptor& m = metricOf(c.quantity);
    // A condition is a verdict that holds or not; a bound is on a number.
    EXPECT_EQ(isCondition(c.quantity), m.kind != MetricKind::Number) << name;
  }
  EXPECT_STREQ(metricOf(ConstraintQuantity::PhaseMargin).unit, "°");
  EXPECT_STREQ(metricOf(ConstraintQuantity::TrackingRms).id, "tracking.rms_nm");
  EXPECT_STREQ(metricOf(ConstraintQuantity::PrecisionMax).id, "noise.max_nm");
}

TEST(MetricTable, TextHasTheDecimalsAndTheUnitOfTheMetric) {
  const MetricDescriptor& pm = *findMetric("phase_margin_deg");
  EXPECT_EQ(metricText(pm, MetricValue::of(45.0)), "45.00");
  EXPECT_EQ(withUnit(metricText(pm, MetricValue::of(45.0)), pm.unit), "45.00°");
  EXPECT_EQ(metricHeading(pm, Design{}), "Phase margin [°]");
  const MetricDescriptor& fc = *findMetric("crossover_hz");
  EXPECT_EQ(withUnit(metricText(fc, MetricValue::of(149.96)), fc.unit), "150.0 Hz");
  EXPECT_EQ(metricText(*findMetric("kp"), MetricValue::of(924000.0)), "9.24e+05");
  // "none" (no gain margin) is not "not computed" (no runs) nor a failure (a diverged run).
  const MetricDescriptor& gm = *findMetric("gain_margin_db");
  EXPECT_EQ(metricText(gm, MetricValue::none()), "none");
  EXPECT_EQ(metricText(gm, MetricValue::notComputed()), "—");
  EXPECT_EQ(metricText(gm, MetricValue::failed("diverged", "why")), "diverged");
  EXPECT_EQ(metricText(*findMetric("gamma"), MetricValue::none()), "—");
  EXPECT_EQ(MetricValue::of(std::numeric_limits<double>::infinity()).state, MetricValue::State::None);
  // The gain labels name the design's probes.
  Design d;
  d.probes.lowHz = 12.5;
  d.probes.highHz = 2000.0;
  EXPECT_EQ(metricHeading(*findMetric("lf_gain_db"), d), "|C| at 12.5 Hz [dB]");
  EXPECT_EQ(metricHeading(*findMetric("hf_gain_db"), d), "|C| at 2000 Hz [dB]");
}

// The paper's design (DESIGN §3.5, §3.7): values in the metric's unit (Hz, not rad/s; nm, not m),
// the verdicts of §3.7, and "not computed" for the parts that were not asked for.
TEST(MetricTable, ReadsThePaperDesignInTheMetricsUnits) {
  StudyRequest request;
  request.timeDomain = true;
  const auto study = runStudy(paperDesign(), request);
  const ControllerResult& a = *study->find("reset_a");
  const ControllerResult& pid = *study->find("pid");
  const auto read = [&](const char* id, const ControllerResult& c) { return readMetric(*findMetric(id), c, *study); };
  EXPECT_NEAR(read("crossover_hz", a).number, 150.0, 1e-6);
  EXPECT_NEAR(read("phase_margin_deg", a).number, 45.0, 0.05);
  EXPECT_NEAR(read("kp", a).number / 9.24e5, 1.0, 0.005);
  EXPECT_EQ(read("gamma", pid).state, MetricValue::State::None);
  EXPECT_EQ(read("tracking.rms_nm", a).number, a.tracking->rms * 1e9);
  EXPECT_EQ(read("noise.max_nm", a).number, a.noise->max * 1e9);
  const MetricValue base = read("stability.base_linear", a);
  EXPECT_EQ(base.text, "unstable");
  EXPECT_FALSE(base.holds());
  EXPECT_NE(base.detail.find("Rightmost closed-loop poles"), std::string::npos);
  EXPECT_EQ(read("stability.h_beta", a).text, "not certified");
  EXPECT_TRUE(read("stability.base_linear", pid).holds());
  EXPECT_TRUE(read("runs_bounded", a).holds());
  // Neither the harmonics nor the sweep was asked for; a linear loop has neither.
  EXPECT_EQ(read("harmonics.pseudo_sensitivity_peak_db", a).state, MetricValue::State::NotComputed);
  EXPECT_EQ(read("harmonics.max_resets_per_period", a).state, MetricValue::State::NotComputed);
  EXPECT_EQ(read("harmonics.pseudo_sensitivity_peak_db", pid).state, MetricValue::State::NotApplicable);
  const auto noRuns = runStudy(paperDesign());
  EXPECT_EQ(readMetric(*findMetric("tracking.rms_nm"), *noRuns->find("reset_a"), *noRuns).state,
            MetricValue::State::NotComputed);
}

TEST(MetricTable, ADivergedRunIsAFailureNotANone) {
  Design d = paperDesign();
  spec(d, "reset_b").parameters.set("gamma", 0.9);  // PM −13°: the tracking run diverges
  StudyRequest request;
  request.timeDomain = true;
  const auto study = runStudy(d, request);
  const ControllerResult& b = *study->find("reset_b");
  ASSERT_TRUE(b.ok());
  ASSERT_TRUE(b.timeDomainError);
  const MetricValue rms = readMetric(*findMetric("tracking.rms_nm"), b, *study);
  EXPECT_EQ(rms.state, MetricValue::State::Failed);
  EXPECT_EQ(rms.text, "diverged");
  EXPECT_EQ(rms.detail, *b.timeDomainError);
  const MetricValue runs = readMetric(*findMetric("runs_bounded"), b, *study);
  EXPECT_EQ(runs.text, "diverged");
  EXPECT_FALSE(runs.holds());
}

TEST(MetricTable, AFailedControllerIsNullForEveryIdInTheJson) {
  Design d = paperDesign();
  spec(d, "reset_a").phaseMarginDeg = 89.0;  // beyond what γ ∈ (−1, 1) can give
  StudyRequest request;
  request.timeDomain = true;
  request.harmonics = true;
  const auto study = runStudy(d, request);
  const ControllerResult& a = *study->find("reset_a");
  ASSERT_FALSE(a.ok());
  const json doc = json::parse(analysisJson(*study));
  for (const MetricDescriptor& m : metricTable()) {
    const MetricValue v = readMetric(m, a, *study);
    EXPECT_EQ(v.state, MetricValue::State::Failed) << m.id;
    EXPECT_EQ(v.detail, *a.error) << m.id;
    const json* failed = at(doc["controllers"]["reset_a"], m.id);
    ASSERT_NE(failed, nullptr) << m.id;
    EXPECT_TRUE(failed->is_null()) << m.id;
    // The others are computed: every id is there, a number, a verdict or null (none); the
    // harmonics of the linear PID are not a quantity of it.
    const json* b = at(doc["controllers"]["reset_b"], m.id);
    ASSERT_NE(b, nullptr) << m.id;
    const json* pid = at(doc["controllers"]["pid"], m.id);
    EXPECT_EQ(pid == nullptr, readMetric(m, *study->find("pid"), *study).state == MetricValue::State::NotApplicable)
        << m.id;
  }
  EXPECT_TRUE(doc["controllers"]["reset_b"]["stability"]["base_linear"].is_boolean());
  EXPECT_TRUE(doc["controllers"]["reset_b"]["stability"]["h_beta"].is_string());
  EXPECT_TRUE(doc["controllers"]["reset_b"]["gain_margin_db"].is_null() ||
              doc["controllers"]["reset_b"]["gain_margin_db"].is_number());
}

TEST(MetricTable, ABaseLinearLoopNoTestCanDecideIsNotCheckedNotUnstable) {
  // A free mass 1/(m s²) with a delay, under controllers with an integrator: the loop has three
  // integrators at s = 0, and the delay no state space, so only the test from data applies, and it
  // covers at most one integrator. Neither "stable" nor "unstable" can be said.
  const Design d = loadDesign(std::string(RESETLAB_EXAMPLES_DIR) + "/free_mass_reset_pi_design.json");
  const auto study = runStudy(d);
  const json j = json::parse(analysisJson(*study));
  for (const ControllerResult& c : study->controllers) {
    ASSERT_TRUE(c.ok()) << c.spec.name;
    EXPECT_FALSE(c.stability.baseLinearChecked) << c.spec.name;
    const MetricValue v = readMetric(*findMetric("stability.base_linear"), c, *study);
    EXPECT_EQ(v.text, "not checked") << c.spec.name;
    EXPECT_EQ(v.tone, VerdictTone::Neutral) << c.spec.name;
    EXPECT_FALSE(v.holds()) << c.spec.name;
    EXPECT_NE(v.detail.find("3 integrators"), std::string::npos) << v.detail;
    const json* base = at(j["controllers"][c.spec.name], "stability.base_linear");
    ASSERT_NE(base, nullptr) << c.spec.name;
    EXPECT_TRUE(base->is_null()) << c.spec.name << ": " << *base;
  }
}

}  // namespace
}  // namespace resetlab
