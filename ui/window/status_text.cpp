// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/status_text.hpp"

#include <QFontMetrics>
#include <QPainter>

namespace resetlab::ui {

namespace {
constexpr int kMargin = 2;  // px left and right of the text
}

StatusText::StatusText(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
}

void StatusText::setText(const QString& text) {
  if (text == text_) return;
  text_ = text;
  setAccessibleName(text_);
  updateToolTip();
  update();
}

QSize StatusText::sizeHint() const { return {0, fontMetrics().height() + 2}; }

QSize StatusText::minimumSizeHint() const { return sizeHint(); }

void StatusText::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setPen(palette().color(QPalette::WindowText));
  const QRect line = rect().adjusted(kMargin, 0, -kMargin, 0);
  painter.drawText(line, Qt::AlignLeft | Qt::AlignVCenter, fontMetrics().elidedText(text_, Qt::ElideRight, line.width()));
}

void StatusText::resizeEvent(QResizeEvent*) { updateToolTip(); }

void StatusText::updateToolTip() {
  const bool elided = fontMetrics().horizontalAdvance(text_) > width() - 2 * kMargin;
  setToolTip(elided ? text_ : QString());
}

}  // namespace resetlab::ui
