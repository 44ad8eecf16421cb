// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/bench/benchmarks.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "resetlab/tuning/autotune.hpp"
#include "resetlab/harmonics/closed_loop_harmonics.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/lti/loop_metrics.hpp"
#include "resetlab/plant/measured_frf.hpp"
#include "resetlab/plant/vector_fit.hpp"
#include "resetlab/simulation/measurement_noise.hpp"
#include "resetlab/reset/reset_element.hpp"
#include "resetlab/simulation/simulation.hpp"
#include "resetlab/structures/structure_registry.hpp"
#include "resetlab/study/study.hpp"
#include "resetlab/stability/h_beta_lmi.hpp"

namespace resetlab {

namespace {

void requireRepeats(int repeats) {
  if (repeats < 1) throw InputError("benchmark repeats must be >= 1, got " + std::to_string(repeats));
}

template <typename F>
double medianRate(int repeats, double itemsPerRun, F&& body) {
  std::vector<double> rates;
  rates.reserve(static_cast<std::size_t>(repeats));
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    body();
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    rates.push_back(itemsPerRun / std::max(elapsed.count(), 1e-12));
  }
  return median(std::move(rates));
}

// The paper's Reset PID A, tuned on the default stage.
ControllerResult paperResetA() {
  StudyRequest request;
  request.only = {"reset_a"};
  const std::shared_ptr<const StudyResult> study = runStudy(paperDesign(), request);
  const ControllerResult* a = study->find("reset_a");
  if (!a || !a->ok()) throw DesignError("the paper design's 'reset_a' could not be tuned");
  return *a;
}

// A controller of a structure with every default, tuned on the default stage.
ControllerResult paperStageController(const std::string& kind) {
  Design design = paperDesign();
  design.controllers = {structureOf(kind).defaults(kind, kind)};
  StudyRequest request;
  request.only = {kind};
  const std::shared_ptr<const StudyResult> study = runStudy(design, request);
  const ControllerResult* c = study->find(kind);
  if (!c || !c->ok()) throw DesignError("a " + kind + " with its defaults could not be tuned on the default stage");
  return *c;
}

// The sampled-loop rate of `controller` with `options` on the default stage (see
// measureSimulationSamplesPerSecond).
double simulationRate(const Controller& controller, int repeats, std::size_t samples,
                      const SimulationOptions& options = {}) {
  requireRepeats(repeats);
  if (samples < 1) throw InputError("benchmark samples must be >= 1");
  const Design design = paperDesign();
  SimulationInput in;
  in.reference.resize(samples);
  for (std::size_t k = 0; k < samples; ++k)
    in.reference[k] = 400e-9 * std::sin(hzToRadPerSec(50.0) * static_cast<double>(k) / design.samplingHz);
  in.noise = uniformWhiteNoise(samples, 50e-9, 1);
  // One untimed run sizes (and touches) the recording buffers that the timed runs reuse.
  SimulationResult r;
  simulateClosedLoop(controller, design.plant.model, design.samplingHz, in, options, r);
  volatile double sink = 0.0;
  return medianRate(repeats, static_cast<double>(samples), [&] {
    simulateClosedLoop(controller, design.plant.model, design.samplingHz, in, options, r);
    sink = sink + (r.y.empty() ? 0.0 : r.y.back());
  });
}

}  // namespace

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  return values.size() % 2 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

double measureHigsSimulationSamplesPerSecond(const std::string& kind, int repeats, std::size_t samples) {
  requireRepeats(repeats);
  const ControllerResult c = paperStageController(kind);
  if (!c.controller.higs) throw InputError("benchmark: the structure '" + kind + "' has no HIGS");
  return simulationRate(c.controller, repeats, samples);
}

double measureSimulationSamplesPerSecond(int repeats, std::size_t samples) {
  return simulationRate(paperResetA().controller, repeats, samples);
}

double measureRigSimulationSamplesPerSecond(int repeats, std::size_t samples) {
  Controller a = paperResetA().controller;
  a.resetLaw.band = 10e-9;
  SimulationOptions options;
  options.rig = Rig{1e-9, 10.0, 16, 1};
  return simulationRate(a, repeats, samples, options);
}

double measureDescribingFunctionPointsPerSecond(int repeats, std::size_t points) {
  requireRepeats(repeats);
  if (points < 2) throw InputError("benchmark points must be >= 2");
  const ResetElement element = gfore(hzToRadPerSec(100.0), 0.5);
  const std::vector<double> omega = logspace(hzToRadPerSec(0.1), hzToRadPerSec(1e5), static_cast<int>(points));
  std::vector<Complex> out(points);
  volatile double sink = 0.0;
  return medianRate(repeats, static_cast<double>(points), [&] {
    sidf(element, omega, 1, out);
    sink = sink + out.back().real();
  });
}

double measurePseudoSensitivityMs(int repeats) {
  requireRepeats(repeats);
  const LureLoop loop = lureForm(paperResetA().controller, PlantResponse(paperDesign().plant.model.transferFunction()));
  const std::vector<double> omega = logspace(hzToRadPerSec(1.0), hzToRadPerSec(2000.0), 200);
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(repeats));
  volatile double sink = 0.0;
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const ClosedLoopHarmonics h = closedLoopHarmonics(loop, omega, 15);
    const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
    sink = sink + h.pseudoSensitivity.back();
    times.push_back(elapsed.count());
  }
  return median(std::move(times));
}

double measureLmiCertificateMs(int repeats) {
  requireRepeats(repeats);
  StudyRequest request;
  request.only = {"reset_a", "reset_b"};
  const std::shared_ptr<const StudyResult> study = runStudy(paperDesign(), request);
  const TransferFunction plant = paperDesign().plant.model.transferFunction();
  HBetaLmiOptions options;
  options.solveUnstable = true;
  double worst = 0.0;
  volatile double sink = 0.0;
  for (const char* name : {"reset_a", "reset_b"}) {
    const ControllerResult* c = study->find(name);
    if (!c || !c->ok()) throw DesignError(std::string("the paper design's '") + name + "' could not be tuned");
    std::vector<double> times;
    for (int i = 0; i < repeats; ++i) {
      const auto start = std::chrono::steady_clock::now();
      const HBetaLmi r = hBetaLmi(c->controller, plant, options);
      const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
      sink = sink + r.margin.value_or(0.0);
      times.push_back(elapsed.count());
    }
    worst = std::max(worst, median(std::move(times)));
  }
  return worst;
}

double measureAnalyzeFrfMs(int repeats) {
  requireRepeats(repeats);
  Design design = paperDesign();
  constexpr double kDelay = 1e-4;
  auto frf = std::make_shared<MeasuredFrf>();
  frf->source = "the default stage, 5000 points";
  frf->omega = logspace(hzToRadPerSec(1.0), hzToRadPerSec(1e4), 5000);
  const TransferFunction stage = design.plant.model.transferFunction();
  for (double w : frf->omega) frf->response.push_back(stage.at(w) * std::exp(Complex(0.0, -w * kDelay)));
  design.plant.kind = PlantKind::MeasuredFrf;
  design.plant.frf = std::move(frf);
  design.plant.frfFile = "default_stage.csv";
  StudyRequest request;
  request.harmonics = true;
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(repeats));
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const std::shared_ptr<const StudyResult> study = runStudy(design, request);
    const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
    if (study->stageError || !study->fit) throw DesignError("analyze_frf_ms: the 5000-point FRF did not fit");
    times.push_back(elapsed.count());
  }
  return median(std::move(times));
}

double measureVectorFitMs(int repeats) {
  requireRepeats(repeats);
  PoleResidueModel stage;
  const double modes[][3] = {{55.5, 0.02, 1.0 / 1.759}, {800.0, 0.01, -1.0 / 0.2}, {1600.0, 0.015, 1.0 / 0.6},
                             {3100.0, 0.02, -1.0 / 0.9}, {6000.0, 0.02, 1.0 / 1.5}};
  for (const auto& [hz, zeta, inverseMass] : modes) {
    const double w = hzToRadPerSec(hz);
    const Complex p(-zeta * w, w * std::sqrt(1.0 - zeta * zeta));
    stage.poles.push_back(p);
    stage.residues.push_back(inverseMass / Complex(0.0, 2.0 * p.imag()));
  }
  MeasuredFrf frf;
  frf.source = "a 10-state stage, 4000 points";
  frf.omega = logspace(hzToRadPerSec(1.0), hzToRadPerSec(1e4), 4000);
  for (double w : frf.omega) frf.response.push_back(stage.at(w));
  FullOrderFitOptions options;
  options.order = 10;
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(repeats));
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const FullOrderFit fit = fitFullOrderModel(frf, 0.0, 75.0, 400.0, options);
    const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
    if (!(fit.all.magnitudeDb < 1e-3)) throw DesignError("vector_fit_ms: the order-10 fit missed its own stage");
    times.push_back(elapsed.count());
  }
  return median(std::move(times));
}

double measureTuneEvaluationsPerSecond(int repeats, int budget) {
  requireRepeats(repeats);
  if (budget < 10) throw InputError("benchmark budget must be >= 10, got " + std::to_string(budget));
  const Design design = paperDesign();
  TuningSettings settings;
  settings.controller = "reset_b";
  settings.budget = budget;
  std::vector<double> rates;
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const AutotuneResult r = autotune(design, settings);
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    rates.push_back(static_cast<double>(r.evaluations.size()) / std::max(elapsed.count(), 1e-12));
  }
  return median(std::move(rates));
}

}  // namespace resetlab
