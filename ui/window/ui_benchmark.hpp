// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file ui_benchmark.hpp
/// The window's update latency, for `resetlab bench` (DESIGN §7: p95 ≤ 16 ms). A benchmark, not
/// a test: it measures, it asserts nothing.
namespace resetlab::ui {

struct UiLatency {
  double p50Ms;
  double p95Ms;
  int samples;
};

/// Creates the design window on the current Qt platform (offscreen if there is no display and no
/// platform is chosen), scripts `moves` slider moves cycling through γ of Reset PID A (automatic γ
/// off), α and the crossover of Reset PID A, and measures, for each, the time from the slider's
/// value change to the end of the repaint of every plot with the result of that move (the fast
/// part; the identification sweep and the landscape stream afterwards and are not waited for).
/// Uses the existing QApplication or creates one. Autosave and recent files are not touched.
UiLatency measureUiUpdateLatency(int moves);

}  // namespace resetlab::ui
