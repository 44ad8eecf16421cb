// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/plot_pane.hpp"

#include <QGridLayout>
#include <algorithm>

#include "window/plot_view.hpp"
#include "window/recompute_engine.hpp"
#include "window/session.hpp"

namespace resetlab::ui {

PlotPane::PlotPane(Session* session, QWidget* parent) : QWidget(parent), session_(session) {
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setSpacing(4);
  for (std::size_t i = 0; i < views_.size(); ++i) views_[i] = new PlotView(kPlotGridFigures[i], this);
  // Frequency domain on top (Bode, S/T, then the metrics), time domain and Fig. 6 below.
  grid->addWidget(view(FigureKind::OpenLoopBode), 0, 0);
  grid->addWidget(view(FigureKind::Sensitivity), 0, 1);
  grid->addWidget(view(FigureKind::ResetElementDf), 1, 0);
  grid->addWidget(view(FigureKind::Tracking), 1, 1);
  grid->addWidget(view(FigureKind::Noise), 1, 2);
  grid->setRowStretch(0, 1);
  grid->setRowStretch(1, 1);
  for (int c = 0; c < 3; ++c) grid->setColumnStretch(c, 1);
  for (std::size_t i = 0; i < views_.size(); ++i)
    connect(views_[i], &PlotView::painted, this, [this, i] {
      if (!waitingForPaint_) return;
      painted_[i] = true;
      if (std::all_of(painted_.begin(), painted_.end(), [](bool b) { return b; })) {
        waitingForPaint_ = false;
        Q_EMIT allPainted();
      }
    });
  streamTimer_.setSingleShot(true);
  streamTimer_.setInterval(kStreamIntervalMs);
  connect(&streamTimer_, &QTimer::timeout, this, [this] {
    if (!data_) return;
    view(FigureKind::Sensitivity)->setDraft(true);
    view(FigureKind::Sensitivity)->showData(*data_);
    refineTimer_.start();
  });
  refineTimer_.setSingleShot(true);
  refineTimer_.setInterval(kRefineAfterMs);
  connect(&refineTimer_, &QTimer::timeout, this, [this] {
    for (PlotView* v : views_) v->refine();
  });

  connect(session_, &Session::resultShown, this, &PlotPane::showResult);
  connect(session_, &Session::shownChanged, this, &PlotPane::redraw);
  connect(session_, &Session::overlaysChanged, this, [this] {
    const std::vector<std::string>& framed = session_->highlightedFigures();
    for (PlotView* v : views_) {
      const std::string stem = figureFileStem(v->kind()).toStdString();
      v->setHighlighted(std::find(framed.begin(), framed.end(), stem) != framed.end());
    }
    redraw();
  });
  connect(session_, &Session::identifiedPointAdded, this, &PlotPane::identifiedPointsAdded);
  connect(this, &PlotPane::allPainted, this, [this] {
    if (const LiveResult* result = session_->currentResult()) session_->engine()->markPainted(result->generation);
  });
  if (session_->currentResult()) showResult();
}

void PlotPane::showResult() {
  const LiveResult& result = *session_->currentResult();
  if (result.error) showMessage(tr("This design cannot be computed:\n%1").arg(QString::fromStdString(*result.error)));
  else showData(&session_->figureData());
}

void PlotPane::redraw() {
  const LiveResult* result = session_->currentResult();
  if (result && !result->error) showData(&session_->figureData());
}

void PlotPane::setSideWidget(QWidget* widget) {
  static_cast<QGridLayout*>(layout())->addWidget(widget, 0, 2);
}

PlotView* PlotPane::view(FigureKind kind) const {
  for (PlotView* v : views_)
    if (v->kind() == kind) return v;
  return nullptr;
}

void PlotPane::showData(const FigureData* figureData) {
  streamTimer_.stop();
  data_ = figureData;
  for (PlotView* v : views_) {
    v->setDraft(true);
    v->showData(*figureData);
  }
  refineTimer_.start();
  expectPaint();
}

void PlotPane::showMessage(const QString& message) {
  streamTimer_.stop();
  data_ = nullptr;
  for (PlotView* v : views_) v->showMessage(message);
  expectPaint();
}

void PlotPane::expectPaint() {
  painted_.fill(false);
  waitingForPaint_ = isVisible();
  if (!waitingForPaint_) Q_EMIT allPainted();  // nothing will paint while hidden
}

void PlotPane::identifiedPointsAdded() {
  if (data_ && !streamTimer_.isActive()) streamTimer_.start();
}

void PlotPane::setErrorReporter(const std::function<void(const QString&)>& reporter) {
  for (PlotView* v : views_) v->setErrorReporter(reporter);
}

void PlotPane::resetViews() {
  for (PlotView* v : views_) v->resetView();
}

}  // namespace resetlab::ui
