// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/block_diagram.hpp"

#include <QFont>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <QStringList>
#include <algorithm>
#include <cmath>
#include <optional>

#include "figures/display_format.hpp"
#include "resetlab/lti/state_space.hpp"

namespace resetlab::ui {

namespace {

constexpr double kBoxWidth = 74.0;
constexpr double kBoxHeight = 36.0;
constexpr double kGap = 20.0;      // wire between two boxes
constexpr double kRowStep = 50.0;  // between the rows of C_s, R and C_par
constexpr double kMargin = 6.0;

using Role = ChainBlock::Role;

QString rCaption(const ResetElement& r) {
  const int n = r.order();
  if (n == 1) return QStringLiteral("γ = %1").arg(displayCompact(r.aRho(0, 0), 2));
  return QStringLiteral("%1 of %2 reset").arg(r.resetStateCount()).arg(n);
}

// A HIGS's caption: its sector gain (ω_h is in the chain's equations).
QString higsCaption(const Higs& h) {
  return QStringLiteral("k_h = %1").arg(displayCompact(h.sectorGain, 3));
}

// What each block is in the structure the chain was built as (its labels), else what it is.
QString captionOf(const Controller& c, const ChainLabels& labels, Role role) {
  const std::string* named = role == Role::Pre ? &labels.pre
                             : role == Role::Parallel ? &labels.parallel
                             : role == Role::Post ? &labels.post
                             : nullptr;
  if (named && !named->empty()) return QString::fromStdString(*named);
  if (role == Role::Shaping) return QStringLiteral("trigger");
  if (role == Role::Reset) {
    if (!hasElement(c)) return {};
    const QString own = c.higs ? higsCaption(*c.higs) : rCaption(*c.resetElement);
    if (labels.reset.empty()) return c.higs ? QStringLiteral("HIGS, ") + own : own;
    return QString::fromStdString(labels.reset) + QStringLiteral(", ") + own;
  }
  return QStringLiteral("order %1");
}

TransferFunction baseLinearOf(const ResetElement& r) {
  return minreal(tf(r.baseLinear()));
}

struct Layout {
  std::optional<QRectF> pre, reset, parallel, post, shaping;
  double yMain = 0.0;
  double split = 0.0;  // x of the node where v branches to R and C_par (and to C_s)
  double sum = 0.0;    // x of the summing junction
  QSizeF size;
};

Layout layoutOf(const Controller& c) {
  Layout l;
  const bool hasR = hasElement(c);
  const bool hasPar = hasR && !isZero(c.parallel);
  const bool hasS = hasR && c.shapingFilter.has_value();
  const bool hasPre = !isUnity(c.pre);
  const bool hasPost = !hasR || !isUnity(c.linearPart);
  const double top = kMargin + (hasS ? kRowStep : 0.0);
  l.yMain = top + kBoxHeight / 2.0;
  double x = kMargin + 14.0 + kGap;  // "e" and its wire
  const auto box = [&](double y) { return QRectF(x, y - kBoxHeight / 2.0, kBoxWidth, kBoxHeight); };
  if (hasPre) {
    l.pre = box(l.yMain);
    x += kBoxWidth + kGap;
  }
  if (hasR) {
    l.split = x - kGap / 2.0;
    if (hasPar || hasS) x += 8.0;
    l.reset = box(l.yMain);
    if (hasS) l.shaping = box(l.yMain - kRowStep);
    if (hasPar) l.parallel = box(l.yMain + kRowStep);
    x += kBoxWidth + kGap;
    if (hasPar) {
      l.sum = x;
      x += 2.0 * 6.0 + kGap;
    }
  }
  if (hasPost) {
    l.post = box(l.yMain);
    x += kBoxWidth + kGap;
  }
  const double bottom = (hasPar ? l.yMain + kRowStep : l.yMain) + kBoxHeight / 2.0 + kMargin;
  l.size = QSizeF(x + 14.0 + kMargin, bottom);
  return l;
}

void arrow(QPainter& p, QPointF from, QPointF to) {
  p.drawLine(from, to);
  const QPointF d = to - from;
  const double len = std::hypot(d.x(), d.y());
  if (len < 1e-9) return;
  const QPointF u = d / len, n(-u.y(), u.x());
  QPainterPath head;
  head.moveTo(to);
  head.lineTo(to - 6.0 * u + 3.0 * n);
  head.lineTo(to - 6.0 * u - 3.0 * n);
  head.closeSubpath();
  p.fillPath(head, p.pen().color());
}

// "C_pre" as C with the subscript "pre".
void drawSymbol(QPainter& p, const QRectF& r, const QString& symbol) {
  const int underscore = symbol.indexOf(QLatin1Char('_'));
  const QString main = underscore < 0 ? symbol : symbol.left(underscore);
  const QString sub = underscore < 0 ? QString() : symbol.mid(underscore + 1);
  QFont big = p.font();
  big.setBold(true);
  big.setPixelSize(13);
  QFont small = big;
  small.setPixelSize(9);
  const double wMain = QFontMetricsF(big).horizontalAdvance(main);
  const double wSub = sub.isEmpty() ? 0.0 : QFontMetricsF(small).horizontalAdvance(sub);
  const double x0 = r.center().x() - (wMain + wSub) / 2.0;
  const double baseline = r.top() + 16.0;
  p.setFont(big);
  p.drawText(QPointF(x0, baseline), main);
  if (!sub.isEmpty()) {
    p.setFont(small);
    p.drawText(QPointF(x0 + wMain, baseline + 3.0), sub);
  }
}

void drawBox(QPainter& p, const QRectF& r, const ChainBlock& b, const QColor& edge, const QColor& fill, bool dashed) {
  p.setPen(QPen(edge, 1.3, dashed ? Qt::DashLine : Qt::SolidLine));
  p.setBrush(fill);
  p.drawRoundedRect(r, 4.0, 4.0);
  p.setPen(QColor(30, 30, 30));
  drawSymbol(p, r, b.symbol);
  QFont f = p.font();
  f.setBold(false);
  f.setItalic(false);
  f.setPixelSize(9);
  p.setFont(f);
  p.setPen(QColor(70, 70, 70));
  const QString caption = QFontMetricsF(f).elidedText(b.caption, Qt::ElideRight, r.width() - 4.0);
  p.drawText(QRectF(r.left() + 2.0, r.top() + 20.0, r.width() - 4.0, 14.0), Qt::AlignHCenter | Qt::AlignTop, caption);
}

const ChainBlock* blockOf(const std::vector<ChainBlock>& blocks, Role role) {
  for (const ChainBlock& b : blocks)
    if (b.role == role) return &b;
  return nullptr;
}

}  // namespace

std::vector<ChainBlock> chainBlocks(const Controller& c, const ChainLabels& labels) {
  std::vector<ChainBlock> out;
  const Layout l = layoutOf(c);
  const auto add = [&](Role role, const char* symbol, const TransferFunction& g) {
    QString caption = captionOf(c, labels, role);
    if (caption == QStringLiteral("order %1")) caption = caption.arg(g.order());
    out.push_back({role, QString::fromLatin1(symbol), caption, g});
  };
  if (l.pre) add(Role::Pre, "C_pre", c.pre);
  if (l.shaping) add(Role::Shaping, "C_s", *c.shapingFilter);
  if (l.reset) add(Role::Reset, "R", baseLinearOf(elementBaseLinear(c)));
  if (l.parallel) add(Role::Parallel, "C_par", c.parallel);
  if (l.post) add(Role::Post, "C_pos", c.linearPart);
  return out;
}

QSizeF chainDiagramSize(const Controller& c) { return layoutOf(c).size; }

void drawChainDiagram(QPainter& p, const QRectF& area, const Controller& c, const QColor& accent, double maxScale,
                      const ChainLabels& labels) {
  const Layout l = layoutOf(c);
  const std::vector<ChainBlock> blocks = chainBlocks(c, labels);
  const double scale = std::min({maxScale, area.width() / l.size.width(), area.height() / l.size.height()});
  if (!(scale > 0.0)) return;
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  p.translate(area.center().x() - scale * l.size.width() / 2.0, area.center().y() - scale * l.size.height() / 2.0);
  p.scale(scale, scale);

  const QColor wire(60, 60, 60);
  const QColor linearFill(242, 242, 242);
  QColor resetFill = accent;
  resetFill.setAlpha(45);
  QFont f = p.font();
  f.setPixelSize(11);
  f.setItalic(true);

  // Signals and wires, left to right.
  const double y = l.yMain;
  p.setPen(QPen(wire, 1.2));
  p.setFont(f);
  p.drawText(QPointF(kMargin, y + 4.0), QStringLiteral("e"));
  double x = kMargin + 12.0;
  const auto wireTo = [&](double toX) {
    arrow(p, QPointF(x, y), QPointF(toX, y));
  };
  if (l.pre) {
    wireTo(l.pre->left());
    x = l.pre->right();
  }
  if (l.reset) {
    const double node = l.split;
    if (l.parallel || l.shaping) {
      p.drawLine(QPointF(x, y), QPointF(node, y));
      p.setBrush(wire);
      p.drawEllipse(QPointF(node, y), 2.2, 2.2);
      p.setBrush(Qt::NoBrush);
      x = node;
    }
    wireTo(l.reset->left());
    if (l.shaping) {
      p.drawLine(QPointF(node, y), QPointF(node, l.shaping->center().y()));
      arrow(p, QPointF(node, l.shaping->center().y()), QPointF(l.shaping->left(), l.shaping->center().y()));
      p.save();
      p.setPen(QPen(accent, 1.3, Qt::DashLine));
      arrow(p, QPointF(l.shaping->center().x(), l.shaping->bottom()), QPointF(l.reset->center().x(), l.reset->top()));
      p.restore();
    }
    x = l.reset->right();
    if (l.parallel) {
      const double yp = l.parallel->center().y();
      p.drawLine(QPointF(node, y), QPointF(node, yp));
      arrow(p, QPointF(node, yp), QPointF(l.parallel->left(), yp));
      const double r = 6.0;
      arrow(p, QPointF(x, y), QPointF(l.sum - r, y));
      p.drawLine(QPointF(l.parallel->right(), yp), QPointF(l.sum, yp));
      arrow(p, QPointF(l.sum, yp), QPointF(l.sum, y + r));
      p.drawEllipse(QPointF(l.sum, y), r, r);
      p.drawLine(QPointF(l.sum - r * 0.55, y), QPointF(l.sum + r * 0.55, y));
      p.drawLine(QPointF(l.sum, y - r * 0.55), QPointF(l.sum, y + r * 0.55));
      x = l.sum + r;
    }
  }
  if (l.post) {
    wireTo(l.post->left());
    x = l.post->right();
  }
  arrow(p, QPointF(x, y), QPointF(l.size.width() - kMargin - 12.0, y));
  p.drawText(QPointF(l.size.width() - kMargin - 9.0, y + 4.0), QStringLiteral("u"));

  // The blocks on top of the wires.
  const auto draw = [&](const std::optional<QRectF>& r, Role role) {
    const ChainBlock* b = blockOf(blocks, role);
    if (!r || !b) return;
    const bool reset = role == Role::Reset || role == Role::Shaping;
    drawBox(p, *r, *b, reset ? accent : wire, reset ? resetFill : linearFill, role == Role::Shaping);
  };
  draw(l.pre, Role::Pre);
  draw(l.shaping, Role::Shaping);
  draw(l.reset, Role::Reset);
  draw(l.parallel, Role::Parallel);
  draw(l.post, Role::Post);
  p.restore();
}

QImage chainDiagramImage(const Controller& c, const QColor& accent, double scale, const ChainLabels& labels) {
  const QSizeF size = chainDiagramSize(c) * scale;
  QImage image(static_cast<int>(std::ceil(size.width())), static_cast<int>(std::ceil(size.height())), QImage::Format_ARGB32);
  image.fill(Qt::white);
  QPainter p(&image);
  drawChainDiagram(p, QRectF(QPointF(0, 0), size), c, accent, scale, labels);
  return image;
}

QString displayResetMatrix(const ResetElement& r) {
  const Eigen::MatrixXd& a = r.aRho;
  if (a.rows() == 1 && a.cols() == 1) return displayCompact(a(0, 0), 4);
  const bool diagonal = (a - Eigen::MatrixXd(a.diagonal().asDiagonal())).cwiseAbs().maxCoeff() == 0.0;
  QStringList parts;
  if (diagonal) {
    for (Eigen::Index i = 0; i < a.rows(); ++i) parts << displayCompact(a(i, i), 4);
    return QStringLiteral("diag(%1)").arg(parts.join(QStringLiteral(", ")));
  }
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    QStringList row;
    for (Eigen::Index j = 0; j < a.cols(); ++j) row << displayCompact(a(i, j), 4);
    parts << row.join(QStringLiteral(", "));
  }
  return QStringLiteral("[%1]").arg(parts.join(QStringLiteral("; ")));
}

QStringList chainEquations(const Controller& c) {
  QStringList lines;
  for (const ChainBlock& b : chainBlocks(c)) {
    const QString name = b.symbol;
    switch (b.role) {
      case Role::Reset:
        if (c.higs) {
          lines << QStringLiteral("R: HIGS (1 state, no jump): integrator mode u̇ = ω_h v (R_bl(s) = %1) while u stays in the "
                                  "sector [0, k_h v], gain mode u = k_h v otherwise; ω_h = %2 rad/s, k_h = %3")
                       .arg(displayTransferFunction(b.transferFunction), displayCompact(c.higs->integratorGain, 6),
                            displayCompact(c.higs->sectorGain, 4));
          break;
        }
        lines << QStringLiteral("R: %1 %2, base linear R_bl(s) = %3, reset x⁺ = A_ρ x with A_ρ = %4")
                     .arg(QString::number(c.resetElement->order()),
                          c.resetElement->order() == 1 ? QStringLiteral("state") : QStringLiteral("states"),
                          displayTransferFunction(b.transferFunction), displayResetMatrix(*c.resetElement));
        break;
      case Role::Shaping:
        lines << QStringLiteral("C_s(s) = %1 (R resets when C_s·v crosses zero)").arg(displayTransferFunction(b.transferFunction));
        break;
      default: lines << QStringLiteral("%1(s) = %2").arg(name, displayTransferFunction(b.transferFunction)); break;
    }
  }
  return lines;
}

}  // namespace resetlab::ui
