// SPDX-License-Identifier: GPL-3.0-or-later
// The benchmarks that need Qt: report_paper_ms (the full --paper PDF of the built-in design, from
// tuning to the written file, with nothing cached) and
// the window's slider-to-repaint latency (p50 and p95 of 300 moves, the median of up to three
// runs), on the offscreen platform unless a display is chosen.
#include "bench_ui.hpp"

#include <QApplication>
#include <QDir>
#include <QProcess>
#include <QTemporaryDir>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "headless.hpp"
#include "report/report.hpp"
#include "resetlab/bench/benchmarks.hpp"
#include "resetlab/design/design_io.hpp"
#include "window/ui_benchmark.hpp"

namespace resetlab::app {

namespace {

// This binary started as `resetlab` with no design, on the offscreen platform, with settings and
// autosave in a fresh folder, until the first result is painted in every plot; the median of the
// runs' wall times, or nothing if no run finished.
std::optional<double> measureColdStartMs(int runs) {
  QTemporaryDir home;
  if (!home.isValid()) return std::nullopt;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
  env.insert(QStringLiteral("RESETLAB_EXIT_AFTER_FIRST_PAINT"), QStringLiteral("1"));
  for (const char* var : {"XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_STATE_HOME", "XDG_CACHE_HOME"})
    env.insert(QString::fromLatin1(var), home.path());
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    QProcess child;
    child.setProcessEnvironment(env);
    child.setProcessChannelMode(QProcess::MergedChannels);  // Qt's notes; shown only if the run fails
    const auto t0 = std::chrono::steady_clock::now();
    child.start(QCoreApplication::applicationFilePath(), {});
    if (!child.waitForFinished(30000) || child.exitStatus() != QProcess::NormalExit || child.exitCode() != 0) {
      child.kill();
      child.waitForFinished(1000);
      std::fprintf(stderr, "resetlab: warning: the cold-start run did not finish: %s\n",
                   child.readAll().trimmed().constData());
      continue;
    }
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  if (ms.empty()) return std::nullopt;
  return median(std::move(ms));
}

}  // namespace

std::vector<std::pair<std::string, double>> measureUiBenchmarks(int argc, char** argv, int repeats) {
  ui::useOffscreenPlatformWithoutDisplay();
  std::unique_ptr<QApplication> app;
  if (!QApplication::instance()) app = std::make_unique<QApplication>(argc, argv);

  std::vector<std::pair<std::string, double>> out;
  QTemporaryDir dir;
  if (dir.isValid()) {
    const DesignSource source = paperDesignSource();
    ui::ReportOptions options;
    options.paper = true;
    std::vector<double> ms;
    for (int i = 0; i < std::max(1, std::min(repeats, 5)); ++i) {
      // Cold every time, as `resetlab report --paper` runs: the report keeps no landscape cache.
      const auto t0 = std::chrono::steady_clock::now();
      ui::writeReport(source, QDir(dir.path()).filePath(QStringLiteral("paper.pdf")).toStdString(), options);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    out.emplace_back("report_paper_ms", median(std::move(ms)));
  }
  // Each run opens a window and moves its sliders 300 times; the median over the runs keeps one
  // run that a busy machine slowed down from deciding the result.
  std::vector<double> p50, p95;
  for (int i = 0; i < std::clamp(repeats, 1, 3); ++i) {
    const ui::UiLatency latency = ui::measureUiUpdateLatency(300);
    if (latency.samples == 0) continue;
    p50.push_back(latency.p50Ms);
    p95.push_back(latency.p95Ms);
  }
  if (p50.empty()) {
    std::fprintf(stderr, "resetlab: warning: the window did not show its results in time; "
                         "ui_update_p50_ms and ui_update_p95_ms are not measured\n");
  } else {
    out.emplace_back("ui_update_p50_ms", median(p50));
    out.emplace_back("ui_update_p95_ms", median(p95));
  }
  const ui::StreamLatency stream = ui::measureStreamLatency(10);
  if (stream.samples > 0) {
    out.emplace_back("ui_sweep_ms", stream.sweepMs);
    out.emplace_back("ui_landscape_ms", stream.landscapeMs);
  }
  if (const std::optional<double> cold = measureColdStartMs(std::clamp(repeats, 1, 3))) out.emplace_back("cold_start_ms", *cold);
  return out;
}

}  // namespace resetlab::app
