// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/plot_view.hpp"

#include <QFileDialog>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QMouseEvent>
#include <QToolTip>
#include <QVBoxLayout>

#include "figures/figure_helpers.hpp"
#include "figures/plot_annotations.hpp"
#include "figures/plot_hover.hpp"
#include "figures/plot_layout.hpp"
#include "window/plot_export.hpp"

namespace resetlab::ui {

namespace {

std::vector<QCPAxis*> allAxes(const QCustomPlot& plot) {
  std::vector<QCPAxis*> axes;
  for (QCPAxisRect* rect : plot.axisRects())
    for (QCPAxis* axis : rect->axes()) axes.push_back(axis);
  return axes;
}

}  // namespace

PlotView::PlotView(FigureKind kind, QWidget* parent)
    : QWidget(parent), kind_(kind), plot_(new QCustomPlot(this)), readout_(new QLabel(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->setSpacing(0);
  auto* title = new QLabel(figureTitle(kind), this);
  QFont bold = title->font();
  bold.setBold(true);
  title->setFont(bold);
  title->setToolTip(figureHelp(kind));
  layout->addWidget(title);
  layout->addWidget(plot_, 1);
  readout_->setMinimumHeight(readout_->fontMetrics().height());
  readout_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);  // the text never resizes the plot
  readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  readout_->setToolTip(tr("Nearest point under the cursor. Wheel: zoom, drag: pan, double-click: reset view, "
                          "right-click: export."));
  layout->addWidget(readout_);
  plot_->setObjectName(figureFileStem(kind));
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  // Thick polylines drawn the fast way (joins slightly rougher; exports draw them the exact way):
  // a replot of a 10⁴-point error curve takes ~2 ms instead of ~60 ms.
  plot_->setPlottingHint(QCP::phFastPolylines, true);
  // A replot marks the widget for the next paint instead of painting at once (QCustomPlot's
  // default): the five plots of a result then paint, with the rest of the window, in one pass.
  plot_->setPlottingHint(QCP::phImmediateRefresh, false);
  reuseLayoutBetweenBuilds(*plot_);
  plot_->setContextMenuPolicy(Qt::CustomContextMenu);
  plot_->setMinimumSize(200, 150);
  plot_->installEventFilter(this);
  connect(plot_, &QCustomPlot::customContextMenuRequested, this, &PlotView::showContextMenu);
  connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] { resetView(); });
  connect(plot_, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) { updateReadout(e->position()); });
  connect(plot_, &QCustomPlot::mouseWheel, this, [this] { userView_ = true; });
  connect(plot_, &QCustomPlot::mouseRelease, this, [this] {
    std::vector<QCPRange> now;
    saveRanges(&now);
    if (now.size() != defaultRanges_.size()) return;
    for (std::size_t i = 0; i < now.size(); ++i)
      if (now[i] != defaultRanges_[i]) userView_ = true;
  });
  connect(plot_, &QCustomPlot::afterReplot, this, &PlotView::replotted);
  reportError_ = [this](const QString& text) { QMessageBox::critical(this, tr("Export failed"), text); };
}

void PlotView::setHighlighted(bool highlighted) {
  if (highlighted == highlighted_) return;
  highlighted_ = highlighted;
  setObjectName(highlighted ? QStringLiteral("highlightedPlot") : QString());
  setStyleSheet(highlighted ? QStringLiteral("QWidget#highlightedPlot { border: 3px solid #e0a000; }") : QString());
  setAttribute(Qt::WA_StyledBackground, highlighted);
}

void PlotView::setDraft(bool draft) {
  if (draft == draft_) return;
  draft_ = draft;
  plot_->setNotAntialiasedElements(draft ? QCP::aePlottables | QCP::aeItems | QCP::aeGrid | QCP::aeSubGrid | QCP::aeZeroLine
                                         : QCP::aeNone);
  setThinCurves(draft);
  // 1 px curves go through Qt's cosmetic stroker, which draws a whole polyline faster than the
  // segment-by-segment lines of phFastPolylines (made for wider pens): replots ~10 % faster.
  plot_->setPlottingHint(QCP::phFastPolylines, !draft);
}

namespace {
constexpr char kFullWidthProperty[] = "resetlab.fullPenWidth";
}

void PlotView::setThinCurves(bool thin) {
  // Qt draws a pen up to 1 px wide with its cosmetic line rasteriser, a wider one through the
  // general stroker: thin curves halve the cost of a replot while a slider moves.
  for (int i = 0; i < plot_->graphCount(); ++i) {
    QCPGraph* g = plot_->graph(i);
    QPen pen = g->pen();
    const QVariant full = g->property(kFullWidthProperty);
    if (thin && pen.widthF() > 1.0) {
      g->setProperty(kFullWidthProperty, pen.widthF());
      pen.setWidthF(1.0);
    } else if (!thin && full.isValid()) {
      pen.setWidthF(full.toDouble());
      g->setProperty(kFullWidthProperty, QVariant());
    } else {
      continue;
    }
    g->setPen(pen);
  }
}

void PlotView::refine() {
  if (!draft_) return;
  setDraft(false);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void PlotView::showData(const FigureData& figureData) {
  data_ = &figureData;
  if (userView_) saveRanges(&userRanges_);
  building_ = true;
  buildFigure(kind_, *plot_, figureData);
  if (draft_) setThinCurves(true);
  building_ = false;
  message_.clear();
  afterBuild();
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void PlotView::showMessage(const QString& message) {
  data_ = nullptr;
  building_ = true;
  resetPlot(*plot_, 1);
  showPlotMessage(*plot_, message);
  building_ = false;
  message_ = message;
  saveRanges(&defaultRanges_);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void PlotView::afterBuild() {
  const QList<QCPAxisRect*> rects = plot_->axisRects();
  for (QCPAxisRect* rect : rects) {
    rect->setRangeDragAxes(rect->axes(QCPAxis::atBottom | QCPAxis::atTop), rect->axes(QCPAxis::atLeft | QCPAxis::atRight));
    rect->setRangeZoomAxes(rect->axes(QCPAxis::atBottom | QCPAxis::atTop), rect->axes(QCPAxis::atLeft | QCPAxis::atRight));
  }
  // Stacked panels share the frequency or time axis: pan and zoom them together.
  for (QCPAxisRect* rect : rects) {
    QCPAxis* x = rect->axis(QCPAxis::atBottom);
    disconnect(x, nullptr, this, nullptr);  // a reused axis keeps its connection of the last build
    connect(x, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this, [this, x](const QCPRange& range) {
      if (building_) return;
      for (QCPAxisRect* other : plot_->axisRects())
        if (QCPAxis* ox = other->axis(QCPAxis::atBottom); ox != x && ox->range() != range) ox->setRange(range);
    });
  }
  saveRanges(&defaultRanges_);
  if (userView_ && userRanges_.size() == defaultRanges_.size()) applyRanges(userRanges_);
  else userView_ = false;
}

void PlotView::saveRanges(std::vector<QCPRange>* out) const {
  out->clear();
  for (QCPAxis* axis : allAxes(*plot_)) out->push_back(axis->range());
}

void PlotView::applyRanges(const std::vector<QCPRange>& ranges) {
  const std::vector<QCPAxis*> axes = allAxes(*plot_);
  building_ = true;
  for (std::size_t i = 0; i < axes.size() && i < ranges.size(); ++i) axes[i]->setRange(ranges[i]);
  building_ = false;
}

void PlotView::resetView() {
  applyRanges(defaultRanges_);
  userView_ = false;
  userRanges_.clear();
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

QString PlotView::readoutText() const { return readout_->text(); }

void PlotView::updateReadout(const QPointF& pixel) {
  const NearestPoint near = nearestPoint(*plot_, pixel);
  QString text = near.text;
  // On a pseudo-sensitivity curve: the harmonics it sums, at that frequency.
  if (near.graph && data_ && data_->study) {
    const QVariant name = near.graph->property(kHarmonicsProperty);
    const ControllerResult* c = name.isValid() ? data_->study->find(name.toString().toStdString()) : nullptr;
    if (c && c->harmonics) {
      const QString harmonics = harmonicsReadout(*c->harmonics, near.key);
      text += QStringLiteral("  —  ") + harmonics;
      // The line under the plot is short of room: the harmonics also in a tooltip, one per line.
      QString lines = near.text + QLatin1Char('\n') + harmonics;
      lines.replace(QStringLiteral(", |S"), QStringLiteral("\n|S")).replace(QStringLiteral("; "), QStringLiteral("\n"));
      QToolTip::showText(plot_->mapToGlobal(pixel.toPoint()) + QPoint(14, 14), lines, plot_);
    }
  }
  if (text.isEmpty()) {
    for (QCPAxisRect* rect : plot_->axisRects()) {
      if (!rect->rect().contains(pixel.toPoint())) continue;
      QCPAxis* x = rect->axis(QCPAxis::atBottom);
      QCPAxis* y = rect->axis(QCPAxis::atLeft);
      text = QStringLiteral("%1 = %2,  %3 = %4")
                 .arg(x->label().section(QLatin1Char('['), 0, 0).trimmed(), QString::number(x->pixelToCoord(pixel.x()), 'g', 4),
                      y->label().section(QLatin1Char('['), 0, 0).trimmed(), QString::number(y->pixelToCoord(pixel.y()), 'g', 4));
    }
  }
  readout_->setText(text);
}

bool PlotView::eventFilter(QObject* watched, QEvent* event) {
  if (watched == plot_ && event->type() == QEvent::Leave) readout_->clear();
  if (watched == plot_ && event->type() == QEvent::Paint) {
    // Let the plot paint first, so `painted` marks the end of the repaint.
    const bool handled = static_cast<QObject*>(plot_)->event(event);
    Q_EMIT painted();
    return handled;
  }
  return QWidget::eventFilter(watched, event);
}

void PlotView::showContextMenu(const QPoint& pos) {
  QMenu menu(this);
  menu.addAction(tr("Reset view"), this, &PlotView::resetView);
  menu.addSeparator();
  menu.addAction(tr("Export as PNG…"), this, [this] { exportInteractively(QStringLiteral("png"), tr("PNG image (*.png)")); });
  menu.addAction(tr("Export as PDF…"), this, [this] { exportInteractively(QStringLiteral("pdf"), tr("PDF document (*.pdf)")); });
  menu.addAction(tr("Export as SVG…"), this, [this] { exportInteractively(QStringLiteral("svg"), tr("SVG drawing (*.svg)")); });
  menu.exec(plot_->mapToGlobal(pos));
}

void PlotView::exportInteractively(const QString& suffix, const QString& filter) {
  QString path = QFileDialog::getSaveFileName(this, tr("Export figure"), figureFileStem(kind_) + QLatin1Char('.') + suffix, filter);
  if (path.isEmpty()) return;
  if (!path.endsWith(QLatin1Char('.') + suffix, Qt::CaseInsensitive)) path += QLatin1Char('.') + suffix;
  exportTo(path);
}

bool PlotView::exportTo(const QString& path) {
  QString error;
  const bool draft = draft_;
  setDraft(false);
  plot_->setPlottingHint(QCP::phFastPolylines, false);
  const bool ok = exportPlot(*plot_, path, &error);
  plot_->setPlottingHint(QCP::phFastPolylines, true);
  setDraft(draft);
  if (ok) return true;
  if (reportError_) reportError_(error);
  return false;
}

}  // namespace resetlab::ui
