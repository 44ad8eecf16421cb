// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/plot_style.hpp"

#include "figures/dashed_graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QFontMetricsF>

namespace resetlab::ui {

namespace {

QFont fontOf(const QCustomPlot& plot, double points, bool bold = false) {
  QFont f = plot.font();
  f.setPointSizeF(points);
  f.setBold(bold);
  f.setStyleStrategy(QFont::PreferNoShaping);  // no ligatures: exported text stays searchable
  return f;
}

// Decade ticks labelled without exponents: 0.1, 1, 10, 100, 1k, 10k, 100k.
class HzTicker : public QCPAxisTickerLog {
protected:
  QString getTickLabel(double tick, const QLocale& locale, QChar formatChar, int precision) override {
    (void)locale;
    (void)formatChar;
    (void)precision;
    if (tick >= 1e3) return QString::number(tick / 1e3, 'g', 4) + QStringLiteral("k");
    return QString::number(tick, 'g', 4);
  }
};

void styleAxis(QCPAxis* axis) {
  QCustomPlot& plot = *axis->parentPlot();
  axis->setTickLabelFont(fontOf(plot, kTickFontPt));
  axis->setLabelFont(fontOf(plot, kLabelFontPt));
  axis->setBasePen(QPen(QColor(60, 60, 60), 1));
  axis->setTickPen(QPen(QColor(60, 60, 60), 1));
  axis->setSubTickPen(QPen(QColor(90, 90, 90), 1));
  axis->setTickLengthIn(4);
  axis->setSubTickLengthIn(2);
  axis->grid()->setPen(QPen(QColor(205, 205, 205), 1, Qt::SolidLine));
  axis->grid()->setZeroLinePen(Qt::NoPen);
  axis->setLabelPadding(3);
}

QString unitOf(const QCPAxis* axis) {
  const QString label = axis->label();
  const qsizetype open = label.lastIndexOf(QLatin1Char('['));
  const qsizetype close = label.lastIndexOf(QLatin1Char(']'));
  if (open < 0 || close <= open) return {};
  return label.mid(open + 1, close - open - 1);
}

}  // namespace

QColor referenceLineColor() { return QColor(120, 120, 120); }
QColor referenceSignalColor() { return QColor(150, 150, 150); }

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
      for (QCPAxis* axis : rect->axes()) styleAxis(axis);
      rect->axis(QCPAxis::atTop)->setVisible(false);
      rect->axis(QCPAxis::atRight)->setVisible(false);
      rects.push_back(rect);
    }
  }
  plot.plotLayout()->setRowSpacing(4);
  plot.legend = new QCPLegend;
  rects.front()->insetLayout()->addElement(plot.legend, Qt::AlignTop | Qt::AlignRight);
  plot.legend->setLayer(QStringLiteral("legend"));
  plot.legend->setFont(fontOf(plot, kLegendFontPt));
  plot.legend->setBrush(QColor(255, 255, 255, 235));
  plot.legend->setBorderPen(QPen(QColor(170, 170, 170), 1));
  plot.legend->setRowSpacing(-2);
  plot.legend->setIconSize(22, 10);
  plot.legend->setVisible(true);
  return rects;
}

void setupFrequencyAxis(QCPAxis* axis, double fromHz, double toHz, bool withTitle) {
  styleAxis(axis);
  axis->setScaleType(QCPAxis::stLogarithmic);
  auto ticker = QSharedPointer<HzTicker>::create();
  ticker->setLogBase(10.0);
  ticker->setSubTickCount(8);
  ticker->setTickCount(12);
  axis->setTicker(ticker);
  axis->grid()->setSubGridVisible(true);
  axis->grid()->setSubGridPen(QPen(QColor(232, 232, 232), 1, Qt::SolidLine));
  // A hair wider than asked, so that ticks exactly at the ends (1 Hz, 10 kHz) are drawn and labelled.
  axis->setRange(fromHz * (1.0 - 1e-9), toHz * (1.0 + 1e-9));
  axis->setLabel(withTitle ? QStringLiteral("Frequency [Hz]") : QString());
  axis->setTickLabels(true);
}

void setupLinearAxis(QCPAxis* axis, const QString& title) {
  styleAxis(axis);
  axis->setScaleType(QCPAxis::stLinear);
  axis->setTicker(QSharedPointer<QCPAxisTicker>::create());
  axis->setLabel(title);
  axis->setVisible(true);
}

void setupPhaseAxis(QCPAxis* axis, const QString& title, double stepDeg) {
  setupLinearAxis(axis, title);
  auto ticker = QSharedPointer<QCPAxisTickerFixed>::create();
  ticker->setTickStep(stepDeg);
  ticker->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
  ticker->setTickCount(6);
  axis->setTicker(ticker);
}

void fitValueAxis(QCPAxisRect* rect, double step, double minSpan, double floor) {
  QCPAxis* keyAxis = rect->axis(QCPAxis::atBottom);
  QCPAxis* valueAxis = rect->axis(QCPAxis::atLeft);
  const QCPRange keys = keyAxis->range();
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (QCPGraph* g : rect->graphs()) {
    if (!g->visible() || g->valueAxis() != valueAxis) continue;
    // The keys are sorted: only the points in the key range are visited.
    const auto data = g->data();
    const auto end = data->findEnd(keys.upper, false);
    for (auto it = data->findBegin(keys.lower, false); it != end; ++it) {
      const double v = it->value;
      if (!std::isfinite(v)) continue;
      lo = v < lo ? v : lo;
      hi = v > hi ? v : hi;
    }
  }
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    valueAxis->setRange(-1.0, 1.0);
    return;
  }
  lo = std::max(lo, floor);
  hi = std::max(hi, lo);
  double a = std::floor(lo / step) * step;
  double b = std::ceil(hi / step) * step;
  if (b - a < minSpan) {
    const double mid = 0.5 * (a + b);
    a = std::floor((mid - 0.5 * minSpan) / step) * step;
    b = a + std::ceil(minSpan / step) * step;
  }
  if (b <= a) b = a + step;
  valueAxis->setRange(a, b);
}

QPen curvePen(const QColor& color, double width, Qt::PenStyle style) {
  QPen pen(color, width, style);
  pen.setJoinStyle(Qt::RoundJoin);
  pen.setCapStyle(Qt::FlatCap);
  return pen;
}

CurvePoints curvePoints(std::span<const double> x, std::span<const double> y, double yScale) {
  const std::size_t n = std::min(x.size(), y.size());
  QVector<QCPGraphData> points(static_cast<qsizetype>(n));
  QCPGraphData* out0 = points.data();
  QCPGraphData* end = out0;
  bool sorted = true;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = yScale * y[i];
    if (!std::isfinite(x[i]) || !std::isfinite(v)) continue;
    sorted = sorted && (end == out0 || end[-1].key <= x[i]);
    *end++ = QCPGraphData(x[i], v);
  }
  points.resize(end - out0);
  auto out = CurvePoints::create();
  out->set(points, sorted);
  return out;
}

QCPGraph* addCurve(QCPAxisRect* rect, std::span<const double> x, std::span<const double> y, const QPen& pen,
                   const QString& name, bool legend) {
  return addCurve(rect, curvePoints(x, y), pen, name, legend);
}

QCPGraph* addCurve(QCPAxisRect* rect, const CurvePoints& points, const QPen& pen, const QString& name, bool legend) {
  QCustomPlot& plot = *rect->parentPlot();
  QCPAxis* keyAxis = rect->axis(QCPAxis::atBottom);
  QCPAxis* valueAxis = rect->axis(QCPAxis::atLeft);
  // A graph registers itself with the plot (and its legend), as addGraph's do.
  QCPGraph* g = pen.style() == Qt::SolidLine ? plot.addGraph(keyAxis, valueAxis) : new DashedGraph(keyAxis, valueAxis);
  if (points) g->setData(points);
  g->setPen(pen);
  g->setName(name);
  g->setAdaptiveSampling(true);
  if (!legend) g->removeFromLegend();
  return g;
}

QCPGraph* addPoints(QCPAxisRect* rect, std::span<const double> x, std::span<const double> y, const QColor& color,
                    QCPScatterStyle::ScatterShape shape, const QString& name, bool legend, double size) {
  QCPGraph* g = addCurve(rect, x, y, QPen(color, 1.2), name, legend);
  g->setLineStyle(QCPGraph::lsNone);
  g->setScatterStyle(QCPScatterStyle(shape, QPen(color, 1.3), QBrush(Qt::white), size));
  return g;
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

void addVerticalMarker(QCPAxisRect* rect, double x, const QColor& color, const QString& label, Qt::PenStyle style,
                       int labelRow) {
  if (!std::isfinite(x)) return;
  QCustomPlot& plot = *rect->parentPlot();
  QCPAxis* xa = rect->axis(QCPAxis::atBottom);
  QCPAxis* ya = rect->axis(QCPAxis::atLeft);
  auto* line = new QCPItemStraightLine(&plot);
  line->setClipAxisRect(rect);
  for (QCPItemPosition* p : {line->point1, line->point2}) p->setAxes(xa, ya);
  line->point1->setCoords(x, 0.0);
  line->point2->setCoords(x, 1.0);
  line->setPen(QPen(color, 1.1, style));
  line->setLayer(QStringLiteral("grid"));
  if (label.isEmpty()) return;
  auto* text = new QCPItemText(&plot);
  text->setClipAxisRect(rect);
  text->position->setAxes(xa, ya);
  text->position->setAxisRect(rect);
  text->position->setTypeX(QCPItemPosition::ptPlotCoords);
  text->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
  if (labelRow >= 0) {
    text->position->setCoords(x, 0.02 + 0.075 * labelRow);
    text->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
  } else {
    text->position->setCoords(x, 0.98 - 0.075 * (-labelRow - 1));
    text->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
  }
  text->setPadding(QMargins(3, 1, 3, 1));
  text->setText(label);
  text->setColor(color);
  text->setFont(fontOf(plot, kNoteFontPt));
}

void addHorizontalLine(QCPAxisRect* rect, double y, const QColor& color, Qt::PenStyle style) {
  QCustomPlot& plot = *rect->parentPlot();
  auto* line = new QCPItemStraightLine(&plot);
  line->setClipAxisRect(rect);
  for (QCPItemPosition* p : {line->point1, line->point2}) p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  const QCPRange keys = rect->axis(QCPAxis::atBottom)->range();
  line->point1->setCoords(keys.lower, y);
  line->point2->setCoords(keys.upper, y);
  line->setPen(QPen(color, 1.0, style));
  line->setLayer(QStringLiteral("grid"));
}

void addPointMarker(QCPAxisRect* rect, double x, double y, const QColor& color, const QString& label,
                    Qt::Alignment labelSide) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  const double xs[] = {x};
  const double ys[] = {y};
  QCPGraph* g = addCurve(rect, xs, ys, QPen(color), QString(), false);
  g->setLineStyle(QCPGraph::lsNone);
  g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(Qt::white, 1.2), QBrush(color), 8));
  if (label.isEmpty()) return;
  QCustomPlot& plot = *rect->parentPlot();
  auto* text = new QCPItemText(&plot);
  text->setClipAxisRect(rect);
  text->position->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  text->position->setCoords(x, y);
  text->setPositionAlignment(labelSide);
  text->setPadding(QMargins(5, 2, 5, 2));
  text->setText(label);
  text->setColor(color);
  text->setFont(fontOf(plot, kNoteFontPt));
}

QCPItemText* addNote(QCPAxisRect* rect, double fx, double fy, const QString& text, Qt::Alignment alignment,
                     const QColor& color) {
  QCustomPlot& plot = *rect->parentPlot();
  auto* item = new QCPItemText(&plot);
  item->setClipAxisRect(rect);
  item->position->setType(QCPItemPosition::ptAxisRectRatio);
  item->position->setAxisRect(rect);
  item->position->setCoords(fx, fy);
  item->setPositionAlignment(alignment);
  item->setTextAlignment(Qt::AlignLeft);
  item->setPadding(QMargins(4, 2, 4, 2));
  item->setBrush(QColor(255, 255, 255, 215));
  item->setText(text);
  item->setColor(color);
  item->setFont(fontOf(plot, kNoteFontPt));
  item->setLayer(QStringLiteral("legend"));
  return item;
}

void addBand(QCPAxisRect* rect, double x0, double x1, const QColor& fill) {
  QCustomPlot& plot = *rect->parentPlot();
  auto* band = new QCPItemRect(&plot);
  band->setClipAxisRect(rect);
  for (QCPItemPosition* p : {band->topLeft, band->bottomRight}) {
    p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    p->setAxisRect(rect);
    p->setTypeX(QCPItemPosition::ptPlotCoords);
    p->setTypeY(QCPItemPosition::ptAxisRectRatio);
  }
  band->topLeft->setCoords(x0, 0.0);
  band->bottomRight->setCoords(x1, 1.0);
  band->setPen(Qt::NoPen);
  band->setBrush(fill);
  band->setLayer(QStringLiteral("grid"));
}

void showPlotMessage(QCustomPlot& plot, const QString& message) {
  QCPAxisRect* rect = plot.axisRect();
  if (!rect) rect = resetPlot(plot, 1).front();
  QCPItemText* note = addNote(rect, 0.5, 0.5, message, Qt::AlignCenter, QColor(150, 30, 30));
  QFont f = note->font();
  f.setPointSizeF(kLabelFontPt);
  note->setFont(f);
  note->setTextAlignment(Qt::AlignCenter);
  note->setPen(QPen(QColor(150, 30, 30), 1));
  note->setPadding(QMargins(8, 6, 8, 6));
}

QString nearestPointText(const QCustomPlot& plot, const QPointF& pixel, double radius) {
  double best = radius;
  QString text;
  for (QCPAxisRect* rect : plot.axisRects()) {
    if (!rect->rect().contains(pixel.toPoint())) continue;
    for (QCPGraph* g : rect->graphs()) {
      if (!g->visible() || g->data()->isEmpty() || g->name().isEmpty()) continue;
      const double key = g->keyAxis()->pixelToCoord(pixel.x());
      auto it = g->data()->findBegin(key, true);
      for (int k = 0; k < 2 && it != g->data()->constEnd(); ++k, ++it) {
        const double px = g->keyAxis()->coordToPixel(it->key);
        const double py = g->valueAxis()->coordToPixel(it->value);
        const double d = std::hypot(px - pixel.x(), py - pixel.y());
        if (d >= best) continue;
        best = d;
        const QString xu = unitOf(g->keyAxis());
        const QString yu = unitOf(g->valueAxis());
        text = QStringLiteral("%1: %2%3, %4%5")
                   .arg(g->name(), QString::number(it->key, 'g', 4),
                        xu.isEmpty() ? QString() : QStringLiteral(" ") + xu, formatNumber(it->value, 2),
                        yu.isEmpty() ? QString() : (yu == QStringLiteral("°") ? yu : QStringLiteral(" ") + yu));
      }
    }
  }
  return text;
}

std::vector<double> hzGrid(double fromHz, double toHz, int count) {
  std::vector<double> v(static_cast<std::size_t>(std::max(count, 2)));
  const double a = std::log10(fromHz);
  const double b = std::log10(toHz);
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i] = std::pow(10.0, a + (b - a) * static_cast<double>(i) / static_cast<double>(v.size() - 1));
  return v;
}

QString formatNumber(double value, int decimals) {
  if (!std::isfinite(value)) return QStringLiteral("n/a");
  if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;  // no "−0.0"
  QString s = QString::number(value, 'f', decimals);
  if (s.startsWith(QLatin1Char('-'))) s.replace(0, 1, QChar(0x2212));
  return s;
}

QString formatScientific(double value, int significant) {
  if (!std::isfinite(value)) return QStringLiteral("n/a");
  if (value == 0.0) return QStringLiteral("0");
  const int exponent = static_cast<int>(std::floor(std::log10(std::abs(value))));
  const double mantissa = value / std::pow(10.0, exponent);
  if (exponent >= -2 && exponent <= 3) return formatNumber(value, std::max(0, significant - 1 - exponent));
  static const char16_t* superscripts[] = {u"⁰", u"¹", u"²", u"³", u"⁴", u"⁵", u"⁶", u"⁷", u"⁸", u"⁹"};
  QString exp;
  const QString digits = QString::number(std::abs(exponent));
  if (exponent < 0) exp += QChar(0x207B);
  for (QChar c : digits) exp += QString::fromUtf16(superscripts[c.digitValue()]);
  return formatNumber(mantissa, significant - 1) + QStringLiteral("·10") + exp;
}

}  // namespace resetlab::ui
