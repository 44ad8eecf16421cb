// SPDX-License-Identifier: GPL-3.0-or-later
// The exported C controller is the simulated one (DESIGN §3.14): compiled with the system C
// compiler and fed the errors e_k of the simulation's runs, it returns the simulation's
// controller outputs u_k and fires its resets at the same samples. The oracle is the simulation
// (simulation.hpp), which the export does not call; the figure of merit is
//   max_k |u_k(C) − u_k(simulation)| / max_k |u_k(simulation)|.
// Closed around the ZOH plant, the exported step gives the tracking RMS of `analyze`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "exported_c.hpp"
#include "resetlab/export/controller_export.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/lti/state_space.hpp"
#include "resetlab/study/study.hpp"
#include "resetlab/simulation/trajectory.hpp"
#include "test_helpers.hpp"

namespace resetlab {
namespace {

using export_test::compileExport;
using export_test::exact;
using export_test::runDriver;

struct ExportCase {
  const char* design;  // file under resources/examples or tests/data; empty: the built-in paper design
  const char* controller;
};

std::string designPath(const ExportCase& c) {
  const std::string f = c.design;
  if (f.empty()) return {};
  if (f == "export_design.json") return std::string(RESETLAB_TEST_DATA_DIR) + "/" + f;
  return std::string(RESETLAB_EXAMPLES_DIR) + "/" + f;
}

// "paper pid", "structures_design reset_after".
std::string caseName(const ExportCase& c) {
  const std::string design = c.design;
  return (design.empty() ? std::string("paper") : design.substr(0, design.find('.'))) + " " + c.controller;
}
void PrintTo(const ExportCase& c, std::ostream* os) { *os << caseName(c); }

struct StudiedDesign {
  DesignSource source;
  std::shared_ptr<const StudyResult> study;
};

StudiedDesign studyOf(const ExportCase& c, bool feedforward) {
  const std::string path = designPath(c);
  StudiedDesign r{path.empty() ? paperDesignSource() : readDesignFile(path), nullptr};
  if (!feedforward) r.source.design.scenario.feedforward.kind = FeedforwardKind::None;
  StudyRequest request;
  request.only = {c.controller};
  request.timeDomain = true;
  r.study = runStudy(r.source.design, request);
  return r;
}

double peak(const std::vector<double>& v) {
  double m = 0.0;
  for (const double x : v) m = std::max(m, std::abs(x));
  return m;
}

// The comparison of one run: the measure above and the samples whose reset flags differ.
struct Agreement {
  double relative = 0.0;
  std::size_t resetMismatches = 0;
  std::size_t samples = 0;
};

// Feeds the exported controller the measured errors of `run` (e_k = r_k − (y_k + n_k)) and the
// reference's derivatives, and compares its u_k + feedforward_k with the run's u_k.
Agreement compareWithRun(const std::filesystem::path& driver, const SimulationResult& run,
                         const std::vector<double>& noise, const SampledTrajectory* reference) {
  std::string input = "open " + std::to_string(run.u.size()) + "\n";
  for (std::size_t k = 0; k < run.u.size(); ++k) {
    const double e = run.r[k] - (noise.empty() ? run.y[k] : run.y[k] + noise[k]);
    input += exact(e);
    if (reference)
      input += " " + exact(reference->position[k]) + " " + exact(reference->velocity[k]) + " " +
               exact(reference->acceleration[k]) + "\n";
    else
      input += " 0 0 0\n";
  }
  const auto rows = runDriver(driver, input);
  Agreement a;
  a.samples = rows.size();
  if (rows.size() != run.u.size()) return a;
  double worst = 0.0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    worst = std::max(worst, std::abs(rows[k][0] - run.u[k]));
    if ((rows[k][1] != 0.0) != (run.reset[k] != 0)) ++a.resetMismatches;
  }
  a.relative = worst / peak(run.u);
  return a;
}

class ExportedC : public ::testing::TestWithParam<ExportCase> {};

// The tracking run with the design's feedforward and without, and the noise run, in double.
TEST_P(ExportedC, DoubleReturnsTheSimulatedOutputs) {
  for (const bool feedforward : {true, false}) {
    const StudiedDesign r = studyOf(GetParam(), feedforward);
    const ControllerResult& c = *r.study->find(GetParam().controller);
    ASSERT_TRUE(c.ok()) << *c.error;
    ASSERT_TRUE(c.trackingRun && c.noiseRun) << c.timeDomainError.value_or("");
    ASSERT_FALSE(c.trackingRun->diverged);
    const ControllerExport e = controllerExport(*r.study, c.spec.name, r.source.text);
    std::string log;
    const auto driver = compileExport(e, ExportPrecision::Double, &log);
    ASSERT_FALSE(driver.empty()) << log;
    const SampledTrajectory ref = triangleWave(r.source.design.scenario.trajectory, r.source.design.samplingHz);
    ASSERT_EQ(ref.position, r.study->inputs->tracking.reference);
    const Agreement trackingAgreement = compareWithRun(driver, *c.trackingRun, {}, &ref);
    ASSERT_EQ(trackingAgreement.samples, c.trackingRun->u.size());
    EXPECT_LE(trackingAgreement.relative, 1e-12) << "tracking, feedforward " << feedforward;
    EXPECT_EQ(trackingAgreement.resetMismatches, 0u);
    std::cout << "[ measured ] " << c.spec.name << " double tracking (feedforward "
              << (feedforward ? toString(r.source.design.scenario.feedforward.kind) : "none")
              << "): max relative error " << trackingAgreement.relative << ", " << c.trackingRun->resetCount
              << " resets\n";
    if (!feedforward) continue;
    ASSERT_FALSE(c.noiseRun->diverged);
    const Agreement noise = compareWithRun(driver, *c.noiseRun, r.study->inputs->noise.noise, nullptr);
    ASSERT_EQ(noise.samples, c.noiseRun->u.size());
    EXPECT_LE(noise.relative, 1e-12) << "noise";
    EXPECT_EQ(noise.resetMismatches, 0u);
    std::cout << "[ measured ] " << c.spec.name << " double noise: max relative error " << noise.relative << ", "
              << c.noiseRun->resetCount << " resets\n";
  }
}

// The float build on the same errors. Its rounding (2^−24 relative per operation) enters each state
// and, through the integrator's pole at z = 1, accumulates over the run: the bound asked of it is
// 1e-5 of the peak output.
TEST_P(ExportedC, Float32StaysWithinItsRoundingBound) {
  const StudiedDesign r = studyOf(GetParam(), true);
  const ControllerResult& c = *r.study->find(GetParam().controller);
  ASSERT_TRUE(c.ok() && c.trackingRun && !c.trackingRun->diverged);
  const ControllerExport e = controllerExport(*r.study, c.spec.name, r.source.text);
  std::string log;
  const auto driver = compileExport(e, ExportPrecision::Float32, &log);
  ASSERT_FALSE(driver.empty()) << log;
  const SampledTrajectory ref = triangleWave(r.source.design.scenario.trajectory, r.source.design.samplingHz);
  const Agreement a = compareWithRun(driver, *c.trackingRun, {}, &ref);
  ASSERT_EQ(a.samples, c.trackingRun->u.size());
  EXPECT_LE(a.relative, 1e-5);
  std::cout << "[ measured ] " << c.spec.name << " float32 tracking: max relative error " << a.relative << ", "
            << a.resetMismatches << " reset instants differ\n";
}

// The exported step closed around the ZOH plant (driven by r_k, with the feedforward of the
// reference) tracks as the simulation does: the same RMS error over the tracking window.
TEST_P(ExportedC, ClosedLoopGivesTheTrackingRmsOfAnalyze) {
  const StudiedDesign r = studyOf(GetParam(), true);
  const ControllerResult& c = *r.study->find(GetParam().controller);
  ASSERT_TRUE(c.ok() && c.tracking);
  const ControllerExport e = controllerExport(*r.study, c.spec.name, r.source.text);
  std::string log;
  const auto driver = compileExport(e, ExportPrecision::Double, &log);
  ASSERT_FALSE(driver.empty()) << log;
  const Design& d = r.source.design;
  const SampledTrajectory ref = triangleWave(d.scenario.trajectory, d.samplingHz);
  // The ZOH plant in the coordinates simulation.hpp states, x_p = [y, ẏ] = T x with T = [C; CA]:
  // a reset loop is sensitive to the last bit of e_k at a zero crossing, so the plant must round
  // as the simulated one does for the runs to stay sample for sample alike.
  const StateSpace continuous = ss(r.study->simulated->model.transferFunction());
  const DiscreteStateSpace zoh = c2dZoh(continuous, 1.0 / d.samplingHz);
  Eigen::MatrixXd t(2, 2);
  t.row(0) = continuous.C;
  t.row(1) = continuous.C * continuous.A;
  const Eigen::MatrixXd a = t * zoh.A * Eigen::FullPivLU<Eigen::MatrixXd>(t).inverse();
  const Eigen::MatrixXd b = t * zoh.B;
  const Eigen::Index n = a.rows();
  std::string input = "closed " + std::to_string(ref.size()) + " " + std::to_string(n) + "\n";
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) input += exact(a(i, j)) + " ";
  for (Eigen::Index i = 0; i < n; ++i) input += exact(b(i, 0)) + " ";
  for (Eigen::Index i = 0; i < n; ++i) input += (i == 0 ? "1 " : "0 ");
  input += "\n";
  for (std::size_t k = 0; k < ref.size(); ++k)
    input += exact(ref.position[k]) + " " + exact(ref.position[k]) + " " + exact(ref.velocity[k]) + " " +
             exact(ref.acceleration[k]) + "\n";
  const auto rows = runDriver(driver, input);
  ASSERT_EQ(rows.size(), ref.size());
  double sum = 0.0;
  for (std::size_t k = ref.firstMoveEnd; k <= ref.lastMoveEnd; ++k) {
    const double err = ref.position[k] - rows[k][0];
    sum += err * err;
  }
  const double rms = std::sqrt(sum / static_cast<double>(ref.lastMoveEnd - ref.firstMoveEnd + 1));
  EXPECT_NEAR(rms, c.tracking->rms, 1e-9 * c.tracking->rms);
  std::cout << "[ measured ] " << c.spec.name << " closed loop: tracking RMS " << rms * 1e9 << " nm, analyze "
            << c.tracking->rms * 1e9 << " nm, relative difference " << std::abs(rms - c.tracking->rms) / c.tracking->rms
            << "\n";
}

INSTANTIATE_TEST_SUITE_P(
    EveryStructure, ExportedC,
    ::testing::Values(ExportCase{"", "pid"}, ExportCase{"", "reset_a"}, ExportCase{"", "reset_b"},
                      ExportCase{"structures_design.json", "reset_after"},
                      ExportCase{"structures_design.json", "reset_shaped"},
                      ExportCase{"structures_design.json", "cglp"}, ExportCase{"structures_design.json", "clegg"},
                      ExportCase{"structures_design.json", "pci"}, ExportCase{"structures_design.json", "blocks"},
                      ExportCase{"remedy_design.json", "reset_a_shaped"},
                      ExportCase{"export_design.json", "partial"},
                      ExportCase{"export_design.json", "partial_gamma"},
                      ExportCase{"higs_design.json", "higs_pid"}, ExportCase{"higs_design.json", "higs_lead"}),
    testing::CaseNames());

}  // namespace
}  // namespace resetlab
