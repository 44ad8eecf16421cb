// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file plot_view.hpp
/// One figure of the window: a QCustomPlot filled by the shared figure builder, with a hover
/// read-out (nearest point: frequency or time and value), wheel zoom, drag pan, reset view
/// (double-click or the context menu) and export to PNG, PDF or SVG from the context menu.
/// A user's zoom survives recomputes until the view is reset.
#include <QWidget>
#include <functional>
#include <vector>

#include "figures/figures.hpp"
#include "figures/qcustomplot_include.hpp"

class QLabel;

namespace resetlab::ui {

class PlotView : public QWidget {
  Q_OBJECT

public:
  explicit PlotView(FigureKind kind, QWidget* parent = nullptr);

  FigureKind kind() const { return kind_; }
  QCustomPlot* plot() const { return plot_; }

  /// Rebuilds the figure from `data` (which must stay alive until the next call: the hover
  /// read-out reads it) and queues one replot.
  void showData(const FigureData& figureData);
  /// Replaces the figure by a message (the design cannot be computed) and queues one replot.
  void showMessage(const QString& message);
  /// The message shown instead of curves, empty when curves are shown.
  const QString& message() const { return message_; }
  /// The hover read-out shown under the plot.
  QString readoutText() const;

  /// Draft quality (no antialiasing of curves, items and grid; curves 1 px wide) replots ~3×
  /// faster: used while results keep coming; refine() redraws in full quality once they stop.
  /// Exports are always drawn in full quality.
  void setDraft(bool draft);
  bool isDraft() const { return draft_; }
  /// Back to full quality, with one queued replot (nothing if already there).
  void refine();

  /// Frames the figure (a tour step talks about it) or removes the frame.
  void setHighlighted(bool highlighted);
  bool isHighlighted() const { return highlighted_; }

  /// Where export errors go (a message box by default).
  void setErrorReporter(std::function<void(const QString&)> reporter) { reportError_ = std::move(reporter); }
  /// Exports to `path` (format from the suffix); reports and returns false on failure.
  bool exportTo(const QString& path);

public Q_SLOTS:
  void resetView();

Q_SIGNALS:
  /// The plot finished a replot into its buffer.
  void replotted();
  /// The plot widget finished painting itself on screen (used to measure the update latency).
  void painted();

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void afterBuild();
  void setThinCurves(bool thin);
  void saveRanges(std::vector<QCPRange>* out) const;
  void applyRanges(const std::vector<QCPRange>& ranges);
  void showContextMenu(const QPoint& pos);
  void exportInteractively(const QString& suffix, const QString& filter);
  void updateReadout(const QPointF& pixel);

  FigureKind kind_;
  const FigureData* data_ = nullptr;
  QCustomPlot* plot_;
  QLabel* readout_;
  QString message_;
  std::vector<QCPRange> defaultRanges_;
  std::vector<QCPRange> userRanges_;
  bool userView_ = false;
  bool highlighted_ = false;
  bool building_ = false;
  bool draft_ = false;
  std::function<void(const QString&)> reportError_;
};

}  // namespace resetlab::ui
