// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/ui_benchmark.hpp"

#include <QApplication>
#include <QCheckBox>
#include <QElapsedTimer>
#include <QSlider>
#include <QTabWidget>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <cmath>
#include <memory>
#include <vector>

#include "headless.hpp"
#include "window/autosave.hpp"
#include "window/landscape_pane.hpp"
#include "window/main_window.hpp"
#include "window/parameter_panel.hpp"
#include "window/plot_pane.hpp"
#include "window/plot_view.hpp"
#include "window/recompute_engine.hpp"
#include "window/session.hpp"
#include "window/slider_spin.hpp"

namespace resetlab::ui {

namespace {

// Processes events until `done` or `timeoutMs`; returns done(). Sleeps between events as the
// application's own event loop does: processEvents(flags, maxtime) would poll without sleeping and
// take a core from the recompute threads.
template <typename F>
bool waitFor(F done, int timeoutMs) {
  QElapsedTimer timer;
  timer.start();
  QTimer tick;  // wakes the wait now and then to check the timeout
  tick.start(20);
  while (!done()) {
    if (timer.elapsed() > timeoutMs) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents);
  }
  return true;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1;
  return v[std::min(k, v.size() - 1)];
}

// The application the measurements run in: the existing one, or one made here.
std::unique_ptr<QApplication> ensureApplication() {
  static int argc = 1;
  static char name[] = "resetlab";
  static char* argv[] = {name, nullptr};
  if (QCoreApplication::instance()) return nullptr;
  useOffscreenPlatformWithoutDisplay();
  return std::make_unique<QApplication>(argc, argv);
}

// A window on the paper design with A selected and its γ fixed (its slider live), up to date.
void prepareWindow(MainWindow& window) {
  Session& session = *window.session();
  session.autosave()->setEnabled(false);
  window.setSavePrompt([] { return QMessageBox::Discard; });
  window.show();
  waitFor([&] { return session.isUpToDate(); }, 30000);
  window.parameterPanel()->selectController("reset_a");
  window.parameterPanel()->autoBox("gamma")->setChecked(false);
  waitFor([&] { return session.isUpToDate(); }, 30000);
}

}  // namespace

UiLatency measureUiUpdateLatency(int moves) {
  const std::unique_ptr<QApplication> ownApp = ensureApplication();
  UiLatency out{0.0, 0.0, 0};
  {
    MainWindow window;
    prepareWindow(window);
    Session& session = *window.session();
    if (!session.isUpToDate()) return out;
    ParameterPanel* panel = window.parameterPanel();
    const std::vector<QSlider*> sliders = {panel->control("gamma")->slider(), panel->control("alpha")->slider(),
                                           panel->crossoverControl("reset_a")->slider()};

    // Paint bookkeeping: which plots have painted since the result arrived.
    const auto views = window.plotPane()->views();
    std::vector<char> painted(views.size(), 0);
    bool armed = false;
    for (std::size_t i = 0; i < views.size(); ++i)
      QObject::connect(views[i], &PlotView::painted, &window, [&painted, &armed, i] {
        if (armed) painted[i] = 1;
      });
    quint64 awaited = 0;
    double shownAtMs = 0.0;
    QElapsedTimer clock;
    QObject::connect(&session, &Session::resultShown, &window, [&](quint64 generation) {
      if (generation != awaited) return;
      shownAtMs = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
      std::fill(painted.begin(), painted.end(), 0);
      armed = true;
    });

    // Trace only: figure resizes during the run (each one costs a full replot).
    struct ResizeCounter : QObject {
      int count = 0;
      bool eventFilter(QObject*, QEvent* e) override {
        if (e->type() == QEvent::Resize) ++count;
        return false;
      }
    } resizes;
    for (PlotView* v : views) v->plot()->installEventFilter(&resizes);
    std::vector<double> samples;
    for (int i = 0; i < moves; ++i) {
      QSlider* slider = sliders[static_cast<std::size_t>(i) % sliders.size()];
      // Small back-and-forth moves around the paper's design, as a hand on a slider makes.
      const int step = ((i / static_cast<int>(sliders.size())) % 10) - 5;
      const int target = std::clamp(slider->value() + (step >= 0 ? 3 : -3), slider->minimum(), slider->maximum());
      if (target == slider->value()) continue;
      armed = false;
      clock.start();
      slider->setValue(target);
      awaited = session.engine()->latestGeneration();
      const bool ok = waitFor(
          [&] { return armed && std::all_of(painted.begin(), painted.end(), [](char c) { return c != 0; }); }, 10000);
      if (ok) samples.push_back(static_cast<double>(clock.nsecsElapsed()) * 1e-6);
      if (ok && qEnvironmentVariableIsSet("RESETLAB_BENCH_TRACE")) {
        std::fprintf(stderr, "move %d: %.2f ms (compute %.2f ms, result on screen after %.2f ms, %d resizes so far; replots", i,
                     samples.back(), session.currentResult()->computeMs, shownAtMs, resizes.count);
        for (PlotView* v : views) std::fprintf(stderr, " %.2f", v->plot()->replotTime());
        std::fprintf(stderr, " ms)\n");
      }
    }
    for (PlotView* v : views) v->plot()->removeEventFilter(&resizes);
    out.p50Ms = percentile(samples, 0.50);
    out.p95Ms = percentile(samples, 0.95);
    out.samples = static_cast<int>(samples.size());
    // Destroyed without close(): a clean-exit mark would remove the user's own autosave.
  }
  return out;
}

StreamLatency measureStreamLatency(int moves) {
  const std::unique_ptr<QApplication> ownApp = ensureApplication();
  StreamLatency out{0.0, 0.0, 0};
  MainWindow window;
  prepareWindow(window);
  if (!window.session()->isUpToDate()) return out;
  RecomputeEngine* engine = window.session()->engine();
  if (!waitFor([&] { return !engine->busy(); }, 30000)) return out;
  QSlider* slider = nullptr;
  quint64 awaited = 0;
  double finishedAtMs = -1.0;
  QElapsedTimer clock;
  QObject::connect(engine, &RecomputeEngine::finished, &window, [&](quint64 generation) {
    if (generation == awaited) finishedAtMs = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
  });
  const auto timeMoves = [&] {
    std::vector<double> ms;
    for (int i = 0; i < moves; ++i) {
      finishedAtMs = -1.0;
      clock.start();
      slider->setValue(slider->value() + 3);  // never back to a value seen, which a cache could answer
      awaited = engine->latestGeneration();
      if (waitFor([&] { return finishedAtMs >= 0.0; }, 10000)) ms.push_back(finishedAtMs);
    }
    return ms;
  };
  // γ changes the sweep; the landscape over (γ, α) is cached by the rest of the design, so its
  // moves are of A's crossover, which changes it.
  slider = window.parameterPanel()->control("gamma")->slider();
  const std::vector<double> sweep = timeMoves();
  window.tabs()->setCurrentWidget(window.landscapePane());
  waitFor([&] { return !engine->busy(); }, 30000);
  slider = window.parameterPanel()->crossoverControl("reset_a")->slider();
  const std::vector<double> landscape = timeMoves();
  out.sweepMs = percentile(sweep, 0.5);
  out.landscapeMs = percentile(landscape, 0.5);
  out.samples = static_cast<int>(std::min(sweep.size(), landscape.size()));
  return out;
}

}  // namespace resetlab::ui
