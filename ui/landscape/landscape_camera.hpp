// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file landscape_camera.hpp
/// Orbit camera of the design-landscape view and the matrices both front ends draw with.
/// Matrices are column-major (OpenGL convention); window pixels have their origin at the top
/// left with y growing downwards (QImage and widget convention).
#include <array>

namespace resetlab::ui {

/// Camera orbiting the centre of the axis box (model space, z up; see surface_mesh.hpp).
struct Camera {
  double azimuthDeg = -60.0;    ///< Angle of the eye around z, from +x towards +y [deg].
  double elevationDeg = 28.0;   ///< Angle of the eye above the floor plane [deg], |·| < 90.
  double distance = 2.9;        ///< Eye distance from the box centre [model units], > 0.
  double fieldOfViewDeg = 30.0; ///< Vertical field of view [deg].
};

/// A camera with every field clamped to its valid range (elevation to ±89°, distance to
/// [1.2, 10], field of view to [5°, 90°]); non-finite fields take the default.
Camera clampCamera(const Camera& camera);

/// 4×4 matrix, column-major.
using Mat4 = std::array<double, 16>;

/// The matrices of one frame.
struct LandscapeMatrices {
  Mat4 modelView{};            ///< Model space → eye space (a rigid motion).
  Mat4 projection{};           ///< Eye space → clip space (perspective).
  Mat4 modelViewProjection{};  ///< projection · modelView.
};

/// Matrices for a viewport of @p width × @p height pixels (both clamped to ≥ 1).
LandscapeMatrices landscapeMatrices(const Camera& camera, int width, int height);

/// Unit vector from the box centre towards the eye, in model space.
std::array<double, 3> eyeDirection(const Camera& camera);

/// Window position of a model-space point.
struct ScreenPoint {
  double x = 0.0;        ///< Pixels from the left edge; pixel column = floor(x).
  double y = 0.0;        ///< Pixels from the top edge; pixel row = floor(y).
  double depth = 0.0;    ///< Window depth in [0, 1] when visible.
  bool visible = false;  ///< In front of the eye and inside the view volume.
};

/// Projects a model-space point with the same matrices the renderer uses.
ScreenPoint projectPoint(const Camera& camera, int width, int height,
                         const std::array<double, 3>& model);

}  // namespace resetlab::ui
