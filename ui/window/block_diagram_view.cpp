// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/block_diagram_view.hpp"

#include <QPainter>
#include <algorithm>

#include "figures/block_diagram.hpp"

namespace resetlab::ui {

namespace {
constexpr int kMinimumHeight = 70;
constexpr double kMaximumScale = 1.15;  // a one-block PID is not drawn larger than the others
}  // namespace

BlockDiagramView::BlockDiagramView(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Preferred);
  setMinimumHeight(kMinimumHeight);
}

void BlockDiagramView::setController(const Controller& controller, const QColor& accent, const ChainLabels& labels) {
  controller_ = controller;
  accent_ = accent;
  labels_ = labels;
  message_.clear();
  setToolTip(tr("The controller's chain e → C_pre → [R ∥ C_par] → C_pos → u as tuned (blocks equal to 1 or 0 are "
                "wires; C_s, dashed, decides when R resets):\n") +
             chainEquations(controller).join(QLatin1Char('\n')));
  updateGeometry();
  update();
}

void BlockDiagramView::showMessage(const QString& message) {
  controller_.reset();
  message_ = message;
  setToolTip(message);
  update();
}

QSize BlockDiagramView::sizeHint() const { return {300, heightForWidth(300)}; }

int BlockDiagramView::heightForWidth(int width) const {
  if (!controller_) return kMinimumHeight;
  const QSizeF size = chainDiagramSize(*controller_);
  const double scale = std::min(kMaximumScale, width / size.width());
  return std::max(kMinimumHeight, static_cast<int>(size.height() * scale) + 4);
}

void BlockDiagramView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::white);
  if (controller_) {
    drawChainDiagram(p, QRectF(rect()).adjusted(2, 2, -2, -2), *controller_, accent_, kMaximumScale, labels_);
    return;
  }
  p.setPen(QColor(110, 110, 110));
  p.drawText(rect().adjusted(6, 0, -6, 0), Qt::AlignCenter | Qt::TextWordWrap, message_);
}

}  // namespace resetlab::ui
