// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/plot_annotations.hpp"

#include <algorithm>
#include <cmath>

#include "figures/display_format.hpp"
#include "figures/plot_curves.hpp"
#include "figures/plot_layout.hpp"

namespace resetlab::ui {

namespace {

// `text` broken at spaces into lines no wider than `width` pixels in `font` (a word wider than
// that stands on a line of its own); its own line breaks stay.
QString wrapped(const QString& text, const QFont& font, int width) {
  const QFontMetrics metrics(font);
  QStringList lines;
  for (const QString& paragraph : text.split(QLatin1Char('\n'))) {
    QString line;
    for (const QString& word : paragraph.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
      const QString longer = line.isEmpty() ? word : line + QLatin1Char(' ') + word;
      if (!line.isEmpty() && metrics.horizontalAdvance(longer) > width) {
        lines << line;
        line = word;
      } else {
        line = longer;
      }
    }
    lines << line;
  }
  return lines.join(QLatin1Char('\n'));
}

// Keeps the label of a vertical marker at plot x whole within its rect, once the layout has sized
// it: read from x towards the side `left` names where it fits there, else ending at the rect's
// edge on that side, and broken into lines where it is wider than the rect. Its row (as
// addVerticalMarker's labelRow) lies 7.5 % of the rect's height from the next, or one line where
// that is less, so that stacked labels do not overlap in a short plot. The connection ends with
// the label.
void keepWithinRect(QCPItemText* label, double x, bool left, int row) {
  const QString text = label->text();
  QObject::connect(label->parentPlot(), &QCustomPlot::afterLayout, label, [label, x, left, row, text] {
    const QCPAxisRect* area = label->clipAxisRect();
    QCPAxis* keys = label->position->keyAxis();
    if (!area || !keys || area->height() <= 0) return;
    const QMargins padding = label->padding();
    const int room = area->width() - padding.left() - padding.right() - 4;
    const QFontMetrics metrics(label->font());
    const QString shown = room > 0 && metrics.horizontalAdvance(text) > room ? wrapped(text, label->font(), room) : text;
    label->setText(shown);
    const double width = metrics.size(0, shown).width() + padding.left() + padding.right();
    const double px = keys->coordToPixel(x);
    const bool fits = left ? px - width >= area->left() : px + width <= area->right();
    const double edge = left ? area->left() + 1.0 : area->right() - 1.0;
    const Qt::Alignment vertical = label->positionAlignment() & Qt::AlignVertical_Mask;
    // Ending at the far edge reads the other way from it.
    label->setPositionAlignment(((left == fits) ? Qt::AlignRight : Qt::AlignLeft) | vertical);
    const double h = area->height();
    const double pitch = std::max(0.075 * h, static_cast<double>(metrics.lineSpacing() + padding.top() + padding.bottom()));
    const double fromEdge = (0.02 * h + (row >= 0 ? row : -row - 1) * pitch) / h;
    label->position->setCoords(fits ? x : keys->pixelToCoord(edge), row >= 0 ? fromEdge : 1.0 - fromEdge);
  });
}

}  // namespace

QCPItemText* addVerticalMarker(QCPAxisRect* rect, double x, const QColor& color, const QString& label,
                               Qt::PenStyle style, int labelRow, bool labelLeft) {
  if (!std::isfinite(x)) return nullptr;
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
  if (label.isEmpty()) return nullptr;
  auto* text = new QCPItemText(&plot);
  text->setClipAxisRect(rect);
  text->position->setAxes(xa, ya);
  text->position->setAxisRect(rect);
  text->position->setTypeX(QCPItemPosition::ptPlotCoords);
  text->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
  if (labelRow >= 0) {
    text->position->setCoords(x, 0.02 + 0.075 * labelRow);
    text->setPositionAlignment((labelLeft ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignTop);
  } else {
    text->position->setCoords(x, 0.98 - 0.075 * (-labelRow - 1));
    text->setPositionAlignment((labelLeft ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignBottom);
  }
  text->setPadding(QMargins(3, 1, 3, 1));
  text->setText(label);
  text->setColor(color);
  text->setFont(plotFont(plot, kNoteFontPt));
  keepWithinRect(text, x, labelLeft, labelRow);
  return text;
}

void addCrossoverMarkers(const std::vector<QCPAxisRect*>& rects, const std::vector<CrossoverMark>& marks, bool labelled) {
  int row = 0;
  std::vector<double> labelledHz;
  for (const CrossoverMark& m : marks) {
    const bool seen = std::any_of(labelledHz.begin(), labelledHz.end(),
                                  [hz = m.hz](double x) { return std::abs(x / hz - 1.0) < 1e-9; });
    const bool label = labelled && !seen;
    for (std::size_t i = 0; i < rects.size(); ++i)
      addVerticalMarker(rects[i], m.hz, m.color,
                        i == 0 && label ? QStringLiteral("f_c %1 Hz").arg(displayFixed(m.hz, 0)) : QString(), Qt::DashLine,
                        i == 0 && label ? -1 - row++ : 0);
    labelledHz.push_back(m.hz);
  }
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
  text->setFont(plotFont(plot, kNoteFontPt));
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
  item->setFont(plotFont(plot, kNoteFontPt));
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

void wrapWithinRect(QCPItemText* note, const QString& text) {
  // The note is clipped to its rect, whose width is known once the layout has sized it. The
  // connection ends with the note.
  QObject::connect(note->parentPlot(), &QCustomPlot::afterLayout, note, [note, text] {
    const QCPAxisRect* area = note->clipAxisRect();  // null once the rect is gone
    if (!area) return;
    const QMargins padding = note->padding();
    const int width = area->width() - padding.left() - padding.right() - 8;
    note->setText(width > 0 ? wrapped(text, note->font(), width) : text);
  });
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
  wrapWithinRect(note, message);  // whole in a narrow plot too
}

}  // namespace resetlab::ui
