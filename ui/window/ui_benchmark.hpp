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

/// The streamed parts (DESIGN §7: finished within 500 ms of the slider move): medians over the
/// moves of the time from the value change to the engine's `finished` signal, with the Plots tab
/// shown (identification sweep of S and T) and with the Design landscape tab shown (the sweep and
/// the landscape of Reset PID A). The moves are of A's γ, then of A's crossover (the landscape
/// over (γ, α) does not change with γ and would come from its cache). Each move waits for the
/// last one's streamed parts to finish.
struct StreamLatency {
  double sweepMs;
  double landscapeMs;
  int samples;
};
StreamLatency measureStreamLatency(int moves);

}  // namespace resetlab::ui
