// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/plot_style.hpp"

#include <array>
#include <string>

namespace resetlab::ui {

QColor referenceLineColor() { return QColor(120, 120, 120); }
QColor referenceSignalColor() { return QColor(150, 150, 150); }

QFont plotFont(const QCustomPlot& plot, double points, bool bold) {
  QFont f = plot.font();
  f.setPointSizeF(points);
  f.setBold(bold);
  f.setStyleStrategy(QFont::PreferNoShaping);  // no ligatures: exported text stays searchable
  return f;
}

void styleAxis(QCPAxis* axis) {
  QCustomPlot& plot = *axis->parentPlot();
  axis->setTickLabelFont(plotFont(plot, kTickFontPt));
  axis->setLabelFont(plotFont(plot, kLabelFontPt));
  axis->setBasePen(QPen(QColor(60, 60, 60), 1));
  axis->setTickPen(QPen(QColor(60, 60, 60), 1));
  axis->setSubTickPen(QPen(QColor(90, 90, 90), 1));
  axis->setTickLengthIn(4);
  axis->setSubTickLengthIn(2);
  axis->grid()->setPen(QPen(QColor(205, 205, 205), 1, Qt::SolidLine));
  axis->grid()->setZeroLinePen(Qt::NoPen);
  axis->setLabelPadding(3);
}

QPen curvePen(const QColor& color, double width, Qt::PenStyle style) {
  QPen pen(color, width, style);
  pen.setJoinStyle(Qt::RoundJoin);
  pen.setCapStyle(Qt::FlatCap);
  return pen;
}

QColor controllerColor(const std::string& name, int index) {
  static const QColor pid(45, 45, 45);       // PID: dark grey
  static const QColor resetA(31, 95, 191);   // Reset PID A: blue
  static const QColor resetB(224, 82, 28);   // Reset PID B: red-orange
  if (name == "pid") return pid;
  if (name == "reset_a") return resetA;
  if (name == "reset_b") return resetB;
  // Any other controller takes a colour none of the paper's three has, so that a design that
  // mixes them with new structures never draws two controllers alike; the fourth controller of a
  // design is green.
  static const std::array<QColor, 4> palette = {QColor(46, 139, 60), QColor(142, 68, 173), QColor(140, 86, 75),
                                                QColor(23, 150, 170)};
  const int n = static_cast<int>(palette.size());
  return palette[static_cast<std::size_t>((((index - 3) % n) + n) % n)];
}

}  // namespace resetlab::ui
