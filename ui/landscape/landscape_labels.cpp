// SPDX-License-Identifier: GPL-3.0-or-later
#include "landscape_labels.hpp"

#include <QtCore/QRectF>
#include <QtCore/QString>
#include <QtGui/QColor>
#include <QtGui/QFont>
#include <QtGui/QFontMetricsF>
#include <QtGui/QPainter>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace resetlab::ui {

namespace {

using Vec3 = std::array<double, 3>;

QString tickText(double v) { return QString::number(v, 'g', 4); }

// Draws @p text centred at @p p, pushed away from @p anchor by half its size in that direction
// so it never overlaps the box edge it labels. A label that would overlap one already drawn
// (listed in @p taken) is left out.
void drawAway(QPainter& painter, const ScreenPoint& p, const ScreenPoint& anchor,
              const QString& text, std::vector<QRectF>& taken) {
  if (!p.visible || text.isEmpty()) {
    return;
  }
  const QFontMetricsF metrics(painter.font());
  const QSizeF s(metrics.horizontalAdvance(text), metrics.height());
  double dx = p.x - anchor.x;
  double dy = p.y - anchor.y;
  const double length = std::hypot(dx, dy);
  if (length > 1e-9) {
    dx /= length;
    dy /= length;
  }
  const QPointF centre(p.x + 0.5 * s.width() * dx, p.y + 0.5 * s.height() * dy);
  const QRectF box(centre.x() - 0.5 * s.width(), centre.y() - 0.5 * s.height(), s.width(),
                   s.height());
  for (const QRectF& other : taken) {
    if (other.intersects(box)) {
      return;
    }
  }
  taken.push_back(box);
  painter.drawText(box, Qt::AlignCenter, text);
}

}  // namespace

void paintLandscapeLabels(QPainter& painter, const SurfaceMesh& mesh, const Camera& camera,
                          QSize size) {
  const int w = std::max(size.width(), 1);
  const int h = std::max(size.height(), 1);
  const LandscapeFrame& f = mesh.frame;
  const Vec3 eye = eyeDirection(camera);
  const auto project = [&](const Vec3& m) { return projectPoint(camera, w, h, m); };

  painter.save();
  painter.setRenderHint(QPainter::TextAntialiasing);
  QFont font = painter.font();
  font.setPixelSize(std::clamp(h / 30, 10, 16));
  painter.setFont(font);
  painter.setPen(QColor(40, 40, 40));
  std::vector<QRectF> taken;

  // Front floor edges: the x ticks run along y = yEdge, the y ticks along x = xEdge.
  const double yEdge = eye[1] < 0.0 ? 0.0 : 1.0;
  const double xEdge = eye[0] < 0.0 ? 0.0 : 1.0;
  const double yOut = yEdge == 0.0 ? -1.0 : 1.0;
  const double xOut = xEdge == 0.0 ? -1.0 : 1.0;
  constexpr double kTickGap = 0.04;
  constexpr double kTitleGap = 0.16;
  for (double x : mesh.xTicks) {
    const double u = f.toModel(x, f.yMin, f.zMin)[0];
    drawAway(painter, project({u, yEdge + yOut * kTickGap, 0}), project({u, yEdge, 0}),
             tickText(x), taken);
  }
  for (double y : mesh.yTicks) {
    const double v = f.toModel(f.xMin, y, f.zMin)[1];
    drawAway(painter, project({xEdge + xOut * kTickGap, v, 0}), project({xEdge, v, 0}),
             tickText(y), taken);
  }
  drawAway(painter, project({0.5, yEdge + yOut * kTitleGap, 0}), project({0.5, yEdge, 0}),
           QString::fromStdString(mesh.xLabel), taken);
  drawAway(painter, project({xEdge + xOut * kTitleGap, 0.5, 0}), project({xEdge, 0.5, 0}),
           QString::fromStdString(mesh.yLabel), taken);

  // z ticks on the vertical edge that appears furthest left.
  const std::array<Vec3, 4> corners{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{1, 1, 0}};
  const Vec3 left = *std::min_element(corners.begin(), corners.end(), [&](auto& a, auto& b) {
    return project(a).x < project(b).x;
  });
  const double cx = left[0] + (left[0] == 0.0 ? -1.0 : 1.0) * kTickGap;
  const double cy = left[1] + (left[1] == 0.0 ? -1.0 : 1.0) * kTickGap;
  for (double z : mesh.zTicks) {
    const double m = f.toModel(f.xMin, f.yMin, z)[2];
    drawAway(painter, project({cx, cy, m}), project({left[0], left[1], m}), tickText(z), taken);
  }
  const QString zTitle = QString::fromStdString(mesh.zLabel);
  if (!zTitle.isEmpty()) {
    painter.drawText(QRectF(6, 4, w - 12, h - 8), Qt::AlignLeft | Qt::AlignTop, zTitle);
  }
  painter.restore();
}

}  // namespace resetlab::ui
