// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/report_data.hpp"

#include <atomic>
#include <cstdlib>
#include <functional>
#include <optional>
#include <thread>

#include "figures/figure_curves.hpp"
#include "report/report_landscape.hpp"
#include "resetlab/time_domain.hpp"

namespace resetlab::ui {

namespace {

// Runs the tasks on up to hardware_concurrency threads, the calling thread included.
void runParallel(std::vector<std::function<void()>>& tasks) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < tasks.size(); i = next++) tasks[i]();
  };
  const unsigned n = std::max(1u, std::min<unsigned>(std::thread::hardware_concurrency(),
                                                    static_cast<unsigned>(tasks.size())));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

QDateTime reportDate(const ReportOptions& options) {
  if (options.date) return *options.date;
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH"); epoch && *epoch) {
    char* end = nullptr;
    const long long seconds = std::strtoll(epoch, &end, 10);
    if (end && *end == '\0') return QDateTime::fromSecsSinceEpoch(seconds, Qt::UTC);
  }
  return QDateTime::currentDateTime();
}

}  // namespace

LandscapeGridSpec reportLandscapeGrid() { return {}; }

std::unique_ptr<ReportData> computeReportData(const ReportSource& source, const ReportOptions& options) {
  auto data = std::make_unique<ReportData>();
  data->source = source;
  data->options = options;
  data->date = reportDate(options);
  data->digest = sha256Hex(source.text);
  data->study = tuneAndAnalyse(source.design);
  data->figures.study = &data->study;
  StudyResult& study = data->study;

  const std::size_t n = study.controllers.size();
  std::optional<TimeDomainInputs> inputs;
  std::string inputsError;
  try {
    inputs = timeDomainInputs(study.design);
    data->figures.firstMoveEnd = inputs->firstMoveEnd;
  } catch (const std::exception& e) {
    inputsError = e.what();
  }
  std::vector<RunOutcome> tracking(n), noise(n);
  std::vector<std::optional<IdentificationResult>> identified(n);
  std::vector<std::string> identificationError(n);
  std::vector<std::shared_ptr<const DesignLandscape>> landscapes(n);
  std::vector<std::string> landscapeError(n);

  std::vector<std::function<void()>> tasks;
  // Longest first: the landscape (of the first Reset PID), identification sweeps, then single runs.
  for (std::size_t i = 0; i < n && options.landscape; ++i) {
    const ControllerResult& c = study.controllers[i];
    if (!c.ok() || c.spec.kind != ControllerKind::ResetPid) continue;
    tasks.emplace_back([&, i] {
      try {
        LandscapeOptions lo;
        lo.threads = 1;
        landscapes[i] = cachedDesignLandscape(study, study.controllers[i].spec.name, reportLandscapeGrid(), lo);
      } catch (const std::exception& e) {
        landscapeError[i] = e.what();
      }
    });
    break;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!study.controllers[i].ok()) continue;
    tasks.emplace_back([&, i] {
      try {
        IdentificationOptions io;
        io.threads = 1;
        identified[i] = identify(study, study.controllers[i], io);
      } catch (const std::exception& e) {
        identificationError[i] = e.what();
      }
    });
  }
  for (std::size_t i = 0; i < n && inputs; ++i) {
    if (!study.controllers[i].ok()) continue;
    tasks.emplace_back([&, i] { noise[i] = trySimulate(study, study.controllers[i], SimulationCase::Noise, *inputs); });
    tasks.emplace_back(
        [&, i] { tracking[i] = trySimulate(study, study.controllers[i], SimulationCase::Tracking, *inputs); });
  }
  runParallel(tasks);

  for (std::size_t i = 0; i < n; ++i) {
    ControllerResult& c = study.controllers[i];
    if (!c.ok()) continue;
    const std::string& name = c.spec.name;
    if (!inputs) {
      c.timeDomainError = name + ": " + inputsError;
    } else {
      summariseRuns(c, tracking[i], noise[i], inputs->firstMoveEnd, study.design.scenario.noise.window);
      // Diverged runs are kept: the report shows them up to the divergence.
      if (tracking[i].result) data->figures.tracking[name] = std::make_shared<const SimulationResult>(std::move(*tracking[i].result));
      if (noise[i].result) data->figures.noise[name] = std::make_shared<const SimulationResult>(std::move(*noise[i].result));
    }
    if (identified[i]) {
      IdentifiedPoints p;
      std::size_t diverged = 0;
      for (std::size_t k = 0; k < identified[i]->omega.size(); ++k) {
        p.hz.push_back(radPerSecToHz(identified[i]->omega[k]));
        p.sensitivity.push_back(identified[i]->sensitivity[k]);
        p.complementary.push_back(identified[i]->complementary[k]);
        if (identified[i]->diverged[k]) ++diverged;
      }
      data->identificationDiverged[name] = diverged;
      data->figures.identified[name] = std::move(p);
    }
    if (landscapes[i]) data->landscapes[name] = landscapes[i];
    data->figures.curves[name] = computeCurves(study, c, runOf(data->figures.tracking, name), runOf(data->figures.noise, name));
  }
  if (options.landscape) data->landscapeImages = renderLandscapeImages(*data);
  return data;
}

}  // namespace resetlab::ui
