// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file landscape_labels.hpp
/// Axis titles and tick values of the design landscape, painted with QPainter over the GL image
/// at the positions the renderer's projection gives (see projectPoint).
#include "landscape_camera.hpp"
#include "surface_mesh.hpp"

#include <QtCore/QSize>

class QPainter;

namespace resetlab::ui {

/// Paints tick values along the front floor edges and the z axis, the x and y titles beside
/// their edges and the z title in the top-left corner. @p size is the paint device's size in
/// logical pixels (the image the GL pass drew, scaled to it). Needs a QGuiApplication (fonts).
void paintLandscapeLabels(QPainter& painter, const SurfaceMesh& mesh, const Camera& camera,
                          QSize size);

}  // namespace resetlab::ui
