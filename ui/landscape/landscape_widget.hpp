// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file landscape_widget.hpp
/// Interactive design-landscape view: the shared LandscapeRenderer in a QOpenGLWidget.
/// Drag to rotate (azimuth, elevation), wheel to zoom, double-click to reset the view.
#include "gl_functions.hpp"
#include "landscape_camera.hpp"
#include "landscape_data.hpp"

#include <QtCore/QPointF>
#include <QtCore/QString>
#include <QtOpenGLWidgets/QOpenGLWidget>

#include <memory>

namespace resetlab::ui {

class LandscapeRenderer;

/// QOpenGLWidget showing one LandscapeGrid. The GL functions come from the widget's own
/// QOpenGLContext (a compatibility-profile context is requested, as the renderer uses GL 2.1).
class LandscapeWidget : public QOpenGLWidget {
  Q_OBJECT

public:
  explicit LandscapeWidget(QWidget* parent = nullptr);
  ~LandscapeWidget() override;

  /// Shows @p grid (repaints). An invalid grid shows its error message instead.
  void setGrid(const LandscapeGrid& grid);
  const LandscapeGrid& grid() const { return grid_; }

  void setCamera(const Camera& camera);
  Camera camera() const { return camera_; }

  /// The last GL or grid error, empty when the view draws normally.
  QString errorMessage() const { return error_; }

  QSize sizeHint() const override { return {640, 480}; }
  QSize minimumSizeHint() const override { return {160, 120}; }

public Q_SLOTS:
  /// Back to the default camera.
  void resetView();

Q_SIGNALS:
  /// The user rotated or zoomed the view.
  void cameraChanged();

protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

private:
  void releaseGl();

  gl::Functions gl_;
  std::unique_ptr<LandscapeRenderer> renderer_;
  LandscapeGrid grid_;
  bool gridDirty_ = false;
  Camera camera_;
  QPointF lastMouse_;
  QString error_;
};

}  // namespace resetlab::ui
