// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file plot_pane.hpp
/// The window's figures in a 3 × 2 grid (the sixth cell holds the metrics): open-loop DF Bode, S and T with identified points,
/// tracking error, error under noise and the reset element's DF (paper Fig. 6), of the session's
/// result on screen with its shown controllers and overlays. One rebuild and one queued replot
/// per plot per result; identified points arriving during the sweep refresh only the S/T plot, at
/// most every kStreamIntervalMs. Updates are drawn in draft quality and refined when they stop
/// (PlotView::setDraft). Once every plot has painted a result, the session's recompute is told,
/// so that the streamed parts may take the cores.
#include <QTimer>
#include <QWidget>
#include <array>
#include <functional>

#include "figures/figures.hpp"

namespace resetlab::ui {

class PlotView;
class Session;

class PlotPane : public QWidget {
  Q_OBJECT

public:
  static constexpr int kStreamIntervalMs = 40;
  /// Figures are drawn in draft quality while results arrive and redrawn in full quality once
  /// none came for this long, ms.
  static constexpr int kRefineAfterMs = 300;

  explicit PlotPane(Session* session, QWidget* parent = nullptr);

  /// Puts `widget` (the metrics table) next to the figures, top right.
  void setSideWidget(QWidget* widget);

  PlotView* view(FigureKind kind) const;
  std::array<PlotView*, 5> views() const { return views_; }

  /// Rebuilds every figure from `data` (which must stay alive until the next call).
  void showData(const FigureData* figureData);
  /// Every figure shows `message` instead of curves.
  void showMessage(const QString& message);
  /// New identified points are in the data passed to showData: refresh S/T soon.
  void identifiedPointsAdded();

  void setErrorReporter(const std::function<void(const QString&)>& reporter);

public Q_SLOTS:
  void resetViews();

Q_SIGNALS:
  /// Every figure has painted itself since the last showData() or showMessage().
  void allPainted();

private:
  /// Draws the session's result on screen, or why it cannot be.
  void showResult();
  /// Draws the session's figure data again (shown controllers or overlays changed).
  void redraw();

  Session* session_;
  std::array<PlotView*, 5> views_{};
  const FigureData* data_ = nullptr;
  QTimer streamTimer_;
  QTimer refineTimer_;
  std::array<bool, 5> painted_{};
  bool waitingForPaint_ = false;
  void expectPaint();
};

}  // namespace resetlab::ui
