// SPDX-License-Identifier: GPL-3.0-or-later
// The time domain of a measured stage runs its full-order model (DESIGN §3.17). The oracle: the
// synthetic two-mass stage of tests/core/synthetic_frf.hpp (a flexible mode near 800 Hz, a
// two-sample delay at 20 kHz), simulated from its exact transfer function, ss() realised, with the
// same controllers, reference, feedforward and noise.
#include <cmath>
#include <filesystem>
#include <memory>

#include <gtest/gtest.h>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/study/study.hpp"
#include "synthetic_frf.hpp"

namespace resetlab {
namespace {

const std::filesystem::path kExampleDesign = std::filesystem::path(RESETLAB_EXAMPLES_DIR) / "example_frf_design.json";

// The example design on the noise-free samples of the two-mass stage (its file holds 1 % noise).
Design noiseFreeExample() {
  Design d = loadDesign(kExampleDesign);
  const testing::TwoMassStage stage;
  d.plant.frf = std::make_shared<const MeasuredFrf>(testing::sampledFrf(
      stage.transferFunction(), testing::logspaceHz(1.0, 1.0e4, testing::kExamplePoints), testing::kExampleDelay,
      "two_mass.csv"));
  return d;
}

std::shared_ptr<const StudyResult> timeDomain(const Design& d) {
  StudyRequest r;
  r.timeDomain = true;
  return runStudy(d, r);
}

struct Figures {
  double tracking = 0.0, noise = 0.0;  // RMS, m
};

// The controller's tracking and noise RMS on the exact stage, driven by the study's own inputs.
Figures exactFigures(const StudyResult& study, const ControllerResult& c) {
  const auto exact = std::make_shared<const StateSpace>(ss(testing::TwoMassStage{}.transferFunction()));
  SimulationOptions o;
  o.plantDelay = testing::kExampleDelay;
  const TimeDomainInputs& in = *study.inputs;
  const SimulationResult tracking = simulateClosedLoop(c.controller, exact, study.design.samplingHz, in.tracking, o);
  const SimulationResult noise = simulateClosedLoop(c.controller, exact, study.design.samplingHz, in.noise, o);
  return {trackingError(tracking, in).rms, settledError(noise, study.design.scenario.noise.window).rms};
}

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

// The worst relative difference of the study's tracking and noise RMS from the exact stage's.
double worstDifference(const StudyResult& study, ::testing::Test& test, const std::string& label) {
  double worst = 0.0;
  for (const ControllerResult& c : study.controllers) {
    EXPECT_TRUE(c.ok()) << c.spec.name;
    EXPECT_TRUE(c.tracking && c.noise) << c.spec.name << ": " << c.timeDomainError.value_or("");
    if (!c.tracking || !c.noise) return 1.0;
    const Figures exact = exactFigures(study, c);
    const double t = relative(c.tracking->rms, exact.tracking), n = relative(c.noise->rms, exact.noise);
    test.RecordProperty(label + " " + c.spec.name,
                        "tracking " + std::to_string(100.0 * t) + " %, noise " + std::to_string(100.0 * n) + " %");
    std::printf("%s %s: tracking %.4g nm vs exact %.4g nm (%.3f %%), noise %.4g nm vs %.4g nm (%.3f %%)\n",
                label.c_str(), c.spec.name.c_str(), 1e9 * c.tracking->rms, 1e9 * exact.tracking, 100.0 * t,
                1e9 * c.noise->rms, 1e9 * exact.noise, 100.0 * n);
    worst = std::max({worst, t, n});
  }
  return worst;
}

class FullOrderStage : public ::testing::Test {};

TEST_F(FullOrderStage, FromTheFrfAloneTheTimeDomainAgreesWithTheExactStageWithinHalfAPercent) {
  const auto study = timeDomain(noiseFreeExample());
  ASSERT_TRUE(study->fullOrderFit) << study->stageError.value_or("");
  ASSERT_TRUE(study->simulated && study->simulated->fullOrder);
  EXPECT_EQ(study->fullOrderFit->order(), 4);  // the two masses: two pairs
  EXPECT_EQ(study->controllers.size(), 3u);
  EXPECT_LT(worstDifference(*study, *this, "noise-free"), 0.005);
}

TEST_F(FullOrderStage, OnTheExampleDataWithOnePercentNoiseItStillAgreesWithinHalfAPercent) {
  const auto study = timeDomain(loadDesign(kExampleDesign));
  ASSERT_TRUE(study->fullOrderFit) << study->stageError.value_or("");
  EXPECT_TRUE(study->fullOrderFit->model.stable());
  EXPECT_LT(worstDifference(*study, *this, "example"), 0.005);
}

TEST_F(FullOrderStage, TheMassSpringDamperAloneMissesTheExactStageByMore) {
  // Today's time domain (model_order "mass_spring_damper"): the oracle tells the two apart.
  Design d = noiseFreeExample();
  d.plant.timeDomainModel = TimeDomainModel::MassSpringDamper;
  const auto study = timeDomain(d);
  ASSERT_TRUE(study->simulated);
  EXPECT_FALSE(study->simulated->fullOrder);
  EXPECT_GT(worstDifference(*study, *this, "mass-spring-damper"), 0.01);
}

TEST_F(FullOrderStage, ADesignGivesItsOwnModelAsATransferFunction) {
  // The exact stage as plant.model: the time domain is then the exact simulation itself (another
  // realisation of the same transfer function: modal here, ss() in the oracle).
  const TransferFunction g = testing::TwoMassStage{}.transferFunction();
  const auto list = [](const Polynomial& p) {
    std::string s = "[";
    for (std::size_t i = 0; i < p.size(); ++i) s += (i ? ", " : "") + formatNumber(p[i], 17);
    return s + "]";
  };
  const std::string text = R"({"schema": "resetlab.design/1", "plant": {"kind": "frf", "file": "example_stage_frf.csv",
      "model": {"num": )" + list(g.num) + R"(, "den": )" + list(g.den) + R"(, "delay_s": 1e-4}}})";
  const Design d = parseDesign(text, "given.json", RESETLAB_EXAMPLES_DIR);
  ASSERT_EQ(d.plant.timeDomainModel, TimeDomainModel::Given);
  EXPECT_EQ(parseDesign(serializeDesign(d), "again.json", RESETLAB_EXAMPLES_DIR).plant, d.plant);
  const auto study = timeDomain(d);
  ASSERT_TRUE(study->simulated && study->simulated->fullOrder) << study->stageError.value_or("");
  EXPECT_EQ(study->simulated->fullOrder->order(), 4);
  EXPECT_EQ(study->simulated->delay, 1e-4);
  // The linear loop agrees to rounding; a reset loop's resets may move by a sample where the error
  // grazes zero, so its figures only to the half percent.
  EXPECT_LT(worstDifference(*study, *this, "given"), 0.005);
  const ControllerResult* pid = study->find("pid");
  ASSERT_TRUE(pid && pid->tracking && pid->noise);
  const Figures exact = exactFigures(*study, *pid);
  EXPECT_LT(relative(pid->tracking->rms, exact.tracking), 1e-6);
  EXPECT_LT(relative(pid->noise->rms, exact.noise), 1e-6);
}

TEST_F(FullOrderStage, ModelKeysOutOfRangeNameTheKey) {
  for (const char* plant : {R"("model_order": 0)", R"("model_order": 31)", R"("model_order": "fourth")",
                            R"("model_error_db": 0)", R"("model": {"num": [1, 0, 0], "den": [1, 2, 3]})",
                            R"("model": {"num": [1], "den": [1, 2, 3]}, "model_order": 4)"}) {
    const std::string text = std::string(R"({"schema": "resetlab.design/1", "plant": {"kind": "frf", "file": )"
                                          R"("example_stage_frf.csv", )") + plant + "}}";
    try {
      (void)parseDesign(text, "bad.json", RESETLAB_EXAMPLES_DIR);
      ADD_FAILURE() << plant;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("plant.model"), std::string::npos) << plant << ": " << e.what();
    }
  }
}

TEST_F(FullOrderStage, AModelStageIsSimulatedAsBefore) {
  const auto study = timeDomain(paperDesign());
  ASSERT_TRUE(study->simulated);
  EXPECT_FALSE(study->simulated->fullOrder);
  EXPECT_FALSE(study->fullOrderFit);
}

TEST_F(FullOrderStage, AnUnfittableFrfStopsTheTimeDomainAndSaysWhy) {
  Design d = loadDesign(kExampleDesign);
  d.plant.modelErrorDb = 0.01;  // within the 1 % noise (0.09 dB RMS): no order meets it
  const auto study = timeDomain(d);
  EXPECT_FALSE(study->simulated);
  ASSERT_TRUE(study->stageError);
  EXPECT_NE(study->stageError->find("no model order up to 20"), std::string::npos) << *study->stageError;
  EXPECT_NE(study->stageError->find(" Hz"), std::string::npos);
  for (const ControllerResult& c : study->controllers) EXPECT_FALSE(c.tracking) << c.spec.name;
}

}  // namespace
}  // namespace resetlab
