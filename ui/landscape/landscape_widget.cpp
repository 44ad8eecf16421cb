// SPDX-License-Identifier: GPL-3.0-or-later
#include "landscape_widget.hpp"

#include "landscape_labels.hpp"
#include "landscape_renderer.hpp"

#include <QtGui/QMouseEvent>
#include <QtGui/QOpenGLContext>
#include <QtGui/QPainter>
#include <QtGui/QSurfaceFormat>
#include <QtGui/QWheelEvent>

#include <cmath>
#include <string>

namespace resetlab::ui {

namespace {

constexpr double kDegreesPerPixel = 0.4;
constexpr double kZoomPerWheelStep = 0.9;

gl::Proc qtLoader(const char* name) {
  QOpenGLContext* context = QOpenGLContext::currentContext();
  return context != nullptr ? context->getProcAddress(name) : nullptr;
}

}  // namespace

LandscapeWidget::LandscapeWidget(QWidget* parent) : QOpenGLWidget(parent) {
  QSurfaceFormat f = format();
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setProfile(QSurfaceFormat::CompatibilityProfile);
  f.setVersion(2, 1);
  f.setDepthBufferSize(24);
  f.setSamples(4);
  setFormat(f);
  setMinimumSize(minimumSizeHint());
}

LandscapeWidget::~LandscapeWidget() { releaseGl(); }

void LandscapeWidget::setGrid(const LandscapeGrid& grid) {
  grid_ = grid;
  gridDirty_ = true;
  update();
}

void LandscapeWidget::setCamera(const Camera& camera) {
  camera_ = clampCamera(camera);
  update();
}

void LandscapeWidget::resetView() {
  camera_ = Camera{};
  update();
  Q_EMIT cameraChanged();
}

void LandscapeWidget::initializeGL() {
  // A new context (first show, or after a reparent): drop objects of the old one.
  renderer_.reset();
  std::string message;
  if (!gl::loadFunctions(gl_, &qtLoader, &message)) {
    error_ = QString::fromStdString(message);
    return;
  }
  auto renderer = std::make_unique<LandscapeRenderer>(gl_);
  if (!renderer->initialize(&message)) {
    error_ = QString::fromStdString(message);
    return;
  }
  renderer_ = std::move(renderer);
  gridDirty_ = true;
  error_.clear();
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &LandscapeWidget::releaseGl,
          Qt::UniqueConnection);
}

void LandscapeWidget::releaseGl() {
  if (!renderer_) {
    return;
  }
  makeCurrent();
  renderer_->release();
  renderer_.reset();
  doneCurrent();
}

void LandscapeWidget::paintGL() {
  const double ratio = devicePixelRatioF();
  const int w = static_cast<int>(std::lround(width() * ratio));
  const int h = static_cast<int>(std::lround(height() * ratio));
  if (renderer_) {
    std::string message;
    bool ok = true;
    if (gridDirty_) {
      gridDirty_ = false;
      ok = renderer_->setGrid(grid_, &message);
    }
    if (ok) {
      ok = renderer_->render(camera_, w, h, ratio, &message);
    } else {
      renderer_->render(camera_, w, h, ratio, nullptr);  // clears to the background
    }
    error_ = ok ? QString() : QString::fromStdString(message);
  }
  QPainter painter(this);
  if (renderer_ && renderer_->mesh() != nullptr && error_.isEmpty()) {
    paintLandscapeLabels(painter, *renderer_->mesh(), camera_, size());
  }
  if (!error_.isEmpty()) {
    if (!renderer_) {
      painter.fillRect(rect(), Qt::white);
    }
    painter.setPen(QColor(160, 0, 0));
    painter.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap, error_);
  }
}

void LandscapeWidget::mousePressEvent(QMouseEvent* event) {
  lastMouse_ = event->position();
  event->accept();
}

void LandscapeWidget::mouseMoveEvent(QMouseEvent* event) {
  if (!event->buttons().testFlag(Qt::LeftButton)) {
    return;
  }
  const QPointF delta = event->position() - lastMouse_;
  lastMouse_ = event->position();
  Camera c = camera_;
  c.azimuthDeg -= kDegreesPerPixel * delta.x();
  c.elevationDeg += kDegreesPerPixel * delta.y();
  camera_ = clampCamera(c);
  update();
  Q_EMIT cameraChanged();
  event->accept();
}

void LandscapeWidget::mouseDoubleClickEvent(QMouseEvent* event) {
  resetView();
  event->accept();
}

void LandscapeWidget::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0.0) {
    return;
  }
  Camera c = camera_;
  c.distance *= std::pow(kZoomPerWheelStep, steps);
  camera_ = clampCamera(c);
  update();
  Q_EMIT cameraChanged();
  event->accept();
}

}  // namespace resetlab::ui
