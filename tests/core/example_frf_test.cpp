// SPDX-License-Identifier: GPL-3.0-or-later
// resources/examples/example_stage_frf.csv: synthetic data that this test regenerates and compares byte
// for byte, then the fit and the stability verdicts on it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "resetlab/plant/frf_fit.hpp"
#include "resetlab/stability/frf_stability.hpp"
#include "resetlab/structures/tuning.hpp"
#include "synthetic_frf.hpp"

namespace resetlab {
namespace {

const std::filesystem::path kExampleFile = std::filesystem::path(RESETLAB_EXAMPLES_DIR) / "example_stage_frf.csv";

TEST(ExampleStageFrf, CommittedFileIsReproducible) {
  const std::string expected = testing::exampleStageFrfCsv();
  std::ifstream in(kExampleFile, std::ios::binary);
  std::ostringstream committed;
  committed << in.rdbuf();
  if (committed.str() != expected) {
    const std::filesystem::path regenerated = std::filesystem::current_path() / "example_stage_frf.csv";
    std::ofstream(regenerated, std::ios::binary) << expected;
    FAIL() << kExampleFile << " differs from what tests/core/synthetic_frf.hpp generates; the regenerated file is "
           << regenerated << " (copy it over if the change is intended)";
  }
}

TEST(ExampleStageFrf, ReadsAsAMeasuredFrf) {
  const MeasuredFrf frf = loadFrfCsv(kExampleFile);
  ASSERT_EQ(frf.omega.size(), static_cast<std::size_t>(testing::kExamplePoints));
  EXPECT_NEAR(radPerSecToHz(frf.omega.front()), 1.0, 1e-12);
  EXPECT_NEAR(radPerSecToHz(frf.omega.back()), 1e4, 1e-8);
}

TEST(ExampleStageFrf, FitOverTheCrossoverBandSeesBothMassesAndTheDelay) {
  // Between the first resonance (55 Hz) and the second mode (~800 Hz) the two masses move as one:
  // the fit over 100–300 Hz must find m ≈ m₁ + m₂ = 1.959 kg, the frame's k₁ and c₁ (c₂ acts
  // only between the masses), and the 0.1 ms delay.
  const MassSpringDamperFit fit = fitMassSpringDamper(loadFrfCsv(kExampleFile), 100.0, 300.0);
  const testing::TwoMassStage stage;
  RecordProperty("fit", ::testing::PrintToString(std::vector<double>{fit.model.mass, fit.model.damping,
                                                                      fit.model.stiffness, fit.delay,
                                                                      fit.worstMagnitudeErrorDb,
                                                                      fit.worstPhaseErrorDeg}));
  EXPECT_NEAR(fit.model.mass, stage.m1 + stage.m2, 0.02 * (stage.m1 + stage.m2));
  EXPECT_NEAR(fit.model.stiffness, stage.k1, 0.05 * stage.k1);
  EXPECT_NEAR(fit.model.damping, stage.c1, 0.1 * stage.c1);
  EXPECT_NEAR(fit.delay, testing::kExampleDelay, 0.02 * testing::kExampleDelay);
  EXPECT_LT(fit.worstMagnitudeErrorDb, 0.5);
  EXPECT_LT(fit.worstPhaseErrorDeg, 3.0);
}

TEST(ExampleStageFrf, StabilityVerdictsMatchTheNoiseFreeStage) {
  // The paper's PID and Reset PID A, tuned on the default stage, closed around the example data:
  // the verdicts from the noisy data must be those of the noise-free two-mass stage with its delay.
  const TransferFunction stage = defaultStage().transferFunction();
  const Controller pid = makePid(tunePid(stage, hzToRadPerSec(150.0), 45.0).parameters);
  const Controller a = makeResetPid(tuneResetPid(stage, hzToRadPerSec(150.0), 45.0, std::nullopt, 0.7).parameters);
  const FrfInterpolant data(loadFrfCsv(kExampleFile));
  const TransferFunction twoMass = testing::TwoMassStage{}.transferFunction();
  const auto clean = [&](double w) { return twoMass.at(w) * delayFactor(w, testing::kExampleDelay); };
  for (const auto& [name, c] : {std::pair{"PID", pid}, std::pair{"Reset PID A", a}}) {
    const testing::LoopSamples measured = testing::loopSamples(c, data, data.omega());
    const testing::LoopSamples model =
        testing::loopSamples(c, clean, logspace(data.lowest(), data.highest(), 20000));
    const NyquistReport fromData = nyquistFromFrf(measured.omega, measured.baseLinearLoop, 1);
    const NyquistReport fromModel = nyquistFromFrf(model.omega, model.baseLinearLoop, 1);
    RecordProperty(std::string(name) + " nyquist", fromData.reason);
    EXPECT_EQ(fromData.verdict, fromModel.verdict) << name << ": " << fromData.reason << " / " << fromModel.reason;
    EXPECT_EQ(fromData.encirclements, fromModel.encirclements) << name;
    if (!c.resetElement) continue;
    const StabilityReport hData = hBetaFromFrf({measured.omega, measured.loop, measured.reset, {}, {}, 1}, fromData);
    const StabilityReport hModel = hBetaFromFrf({model.omega, model.loop, model.reset, {}, {}, 1}, fromModel);
    RecordProperty(std::string(name) + " h_beta", hData.reason);
    EXPECT_EQ(hData.hBeta, hModel.hBeta) << name << ": " << hData.reason;
  }
}

}  // namespace
}  // namespace resetlab
