// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/plot_layout.hpp"

#include <algorithm>

#include <QFontMetricsF>

namespace resetlab::ui {

namespace {

constexpr char kReuseLayoutProperty[] = "resetlab.reuseLayout";
constexpr char kOwnRectProperty[] = "resetlab.rect";  // set up by resetPlot (not QCustomPlot's default)

void removeLegend(QCustomPlot& plot) {
  if (!plot.legend) return;
  if (QCPLayout* host = plot.legend->layout()) host->remove(plot.legend);  // deletes it
  else delete plot.legend;
  plot.legend = nullptr;
}

// The axis rects of the previous build if there are `rows` of them and nothing else.
std::vector<QCPAxisRect*> reusableRects(QCustomPlot& plot, int rows) {
  if (!plot.property(kReuseLayoutProperty).toBool()) return {};
  QCPLayoutGrid* grid = plot.plotLayout();
  grid->simplify();  // drops the emptied legend row
  if (grid->rowCount() != rows || grid->columnCount() != 1) return {};
  std::vector<QCPAxisRect*> rects;
  for (int i = 0; i < rows; ++i) {
    auto* rect = qobject_cast<QCPAxisRect*>(grid->element(i, 0));
    if (!rect || !rect->property(kOwnRectProperty).toBool() || rect->axisCount(QCPAxis::atBottom) != 1 || rect->axisCount(QCPAxis::atLeft) != 1 ||
        rect->axisCount(QCPAxis::atTop) != 1 || rect->axisCount(QCPAxis::atRight) != 1 ||
        rect->insetLayout()->elementCount() != 0)
      return {};
    rects.push_back(rect);
  }
  return rects;
}

// An axis as a new QCPAxisRect has it, in ResetLab's style: every property a builder sets.
void restoreAxis(QCPAxis* axis) {
  const bool primary = axis->axisType() == QCPAxis::atBottom || axis->axisType() == QCPAxis::atLeft;
  styleAxis(axis);
  axis->setVisible(primary);
  axis->setScaleType(QCPAxis::stLinear);
  axis->setTicker(QSharedPointer<QCPAxisTicker>::create());
  axis->setLabel(QString());
  axis->setTickLabels(true);
  axis->setLabelColor(Qt::black);
  axis->setTickLabelColor(Qt::black);
  axis->setRangeReversed(false);
  axis->setRange(0.0, 5.0);
  axis->grid()->setVisible(primary);
  axis->grid()->setSubGridVisible(false);
}

}  // namespace

void reuseLayoutBetweenBuilds(QCustomPlot& plot) { plot.setProperty(kReuseLayoutProperty, true); }

std::vector<QCPAxisRect*> resetPlot(QCustomPlot& plot, int rows) {
  plot.clearItems();
  plot.clearPlottables();
  removeLegend(plot);
  plot.setBackground(Qt::white);
  plot.setAutoAddPlottableToLegend(true);
  rows = std::max(rows, 1);
  std::vector<QCPAxisRect*> rects = reusableRects(plot, rows);
  if (!rects.empty()) {
    for (QCPAxisRect* rect : rects)
      for (QCPAxis* axis : rect->axes()) restoreAxis(axis);
  } else {
    plot.plotLayout()->clear();
    plot.plotLayout()->simplify();
    auto* group = new QCPMarginGroup(&plot);
    for (int i = 0; i < rows; ++i) {
      auto* rect = new QCPAxisRect(&plot, true);
      plot.plotLayout()->addElement(i, 0, rect);
      rect->setMarginGroup(QCP::msLeft | QCP::msRight, group);
      // Room above and on the right for the end tick labels (QCustomPlot drops labels that would
      // be cut off).
      rect->setMinimumMargins(QMargins(0, 8, 20, 0));
      rect->setProperty(kOwnRectProperty, true);
      for (QCPAxis* axis : rect->axes()) {
        styleAxis(axis);
        // A new axis rect puts its grids on the current layer ("main"), above the reference lines,
        // bands and markers of the "grid" layer: a crossover marker at 100 Hz disappeared under
        // the decade's grid line.
        axis->grid()->setLayer(QStringLiteral("grid"));
      }
      rect->axis(QCPAxis::atTop)->setVisible(false);
      rect->axis(QCPAxis::atRight)->setVisible(false);
      rects.push_back(rect);
    }
  }
  plot.plotLayout()->setRowSpacing(4);
  plot.legend = new QCPLegend;
  rects.front()->insetLayout()->addElement(plot.legend, Qt::AlignTop | Qt::AlignRight);
  plot.legend->setLayer(QStringLiteral("legend"));
  plot.legend->setFont(plotFont(plot, kLegendFontPt));
  plot.legend->setBrush(QColor(255, 255, 255, 235));
  plot.legend->setBorderPen(QPen(QColor(170, 170, 170), 1));
  plot.legend->setRowSpacing(-2);
  plot.legend->setIconSize(22, 10);
  plot.legend->setVisible(true);
  return rects;
}

void placeLegendBelow(QCustomPlot& plot, int columns, double usableWidth) {
  if (!plot.legend) return;
  QCPLayoutElement* host = plot.legend->layout();
  if (auto* inset = qobject_cast<QCPLayoutInset*>(host)) inset->take(plot.legend);
  auto* grid = plot.plotLayout();
  const int row = grid->rowCount();
  grid->addElement(row, 0, plot.legend);
  grid->setRowStretchFactor(row, 0.001);
  // As many columns (up to `columns`) as entries of the widest width fit in a report-sized plot.
  const QFontMetricsF metrics(plot.legend->font());
  double widest = 0.0;
  for (int i = 0; i < plot.legend->itemCount(); ++i)
    if (auto* item = qobject_cast<QCPPlottableLegendItem*>(plot.legend->item(i)))
      widest = std::max(widest, metrics.horizontalAdvance(item->plottable()->name()) + plot.legend->iconSize().width() + 16.0);
  if (widest > 0.0) columns = std::clamp(static_cast<int>(usableWidth / widest), 1, columns);
  plot.legend->setWrap(columns);
  plot.legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);  // `columns` per row; re-lays out the items
  plot.legend->setBorderPen(Qt::NoPen);
  plot.legend->setMargins(QMargins(4, 0, 4, 2));
  plot.legend->setMaximumSize(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
}

void addLegendEntry(QCustomPlot& plot, const QPen& pen, const QCPScatterStyle& scatter, const QString& name) {
  if (!plot.axisRect()) return;
  QCPGraph* g = plot.addGraph(plot.axisRect()->axis(QCPAxis::atBottom), plot.axisRect()->axis(QCPAxis::atLeft));
  g->setPen(pen);
  g->setScatterStyle(scatter);
  if (pen.style() == Qt::NoPen) g->setLineStyle(QCPGraph::lsNone);
  g->setName(name);
}

}  // namespace resetlab::ui
