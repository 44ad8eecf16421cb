// SPDX-License-Identifier: GPL-3.0-or-later
#include "landscape_camera.hpp"

#include "surface_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace resetlab::ui {

namespace {

using Vec3 = std::array<double, 3>;

constexpr double kDegree = std::numbers::pi / 180.0;

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3 normalised(const Vec3& v) {
  const double n = std::sqrt(dot(v, v));
  return {v[0] / n, v[1] / n, v[2] / n};
}

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 c{};
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k) {
        s += a[static_cast<std::size_t>(k * 4 + row)] * b[static_cast<std::size_t>(col * 4 + k)];
      }
      c[static_cast<std::size_t>(col * 4 + row)] = s;
    }
  }
  return c;
}

// gluLookAt.
Mat4 lookAt(const Vec3& eye, const Vec3& centre, const Vec3& up) {
  const Vec3 f = normalised({centre[0] - eye[0], centre[1] - eye[1], centre[2] - eye[2]});
  const Vec3 s = normalised(cross(f, up));
  const Vec3 u = cross(s, f);
  return {s[0], u[0], -f[0], 0.0,  //
          s[1], u[1], -f[1], 0.0,  //
          s[2], u[2], -f[2], 0.0,  //
          -dot(s, eye), -dot(u, eye), dot(f, eye), 1.0};
}

// gluPerspective.
Mat4 perspective(double fovyDeg, double aspect, double zNear, double zFar) {
  const double f = 1.0 / std::tan(0.5 * fovyDeg * kDegree);
  Mat4 m{};
  m[0] = f / aspect;
  m[5] = f;
  m[10] = (zFar + zNear) / (zNear - zFar);
  m[11] = -1.0;
  m[14] = 2.0 * zFar * zNear / (zNear - zFar);
  return m;
}

Vec3 boxCentre() { return {0.5, 0.5, 0.5 * kBoxHeight}; }

}  // namespace

Camera clampCamera(const Camera& camera) {
  const Camera defaults;
  Camera c = camera;
  if (!std::isfinite(c.azimuthDeg)) {
    c.azimuthDeg = defaults.azimuthDeg;
  }
  c.azimuthDeg = std::remainder(c.azimuthDeg, 360.0);
  c.elevationDeg = std::isfinite(c.elevationDeg) ? std::clamp(c.elevationDeg, -89.0, 89.0)
                                                 : defaults.elevationDeg;
  c.distance = std::isfinite(c.distance) ? std::clamp(c.distance, 1.2, 10.0) : defaults.distance;
  c.fieldOfViewDeg = std::isfinite(c.fieldOfViewDeg) ? std::clamp(c.fieldOfViewDeg, 5.0, 90.0)
                                                     : defaults.fieldOfViewDeg;
  return c;
}

std::array<double, 3> eyeDirection(const Camera& camera) {
  const Camera c = clampCamera(camera);
  const double az = c.azimuthDeg * kDegree;
  const double el = c.elevationDeg * kDegree;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

LandscapeMatrices landscapeMatrices(const Camera& camera, int width, int height) {
  const Camera c = clampCamera(camera);
  const Vec3 centre = boxCentre();
  const Vec3 d = eyeDirection(c);
  const Vec3 eye{centre[0] + c.distance * d[0], centre[1] + c.distance * d[1],
                 centre[2] + c.distance * d[2]};
  LandscapeMatrices m;
  m.modelView = lookAt(eye, centre, {0.0, 0.0, 1.0});
  // The box fits in a sphere of radius ~0.8 around its centre.
  const double zNear = std::max(0.05, c.distance - 1.0);
  const double zFar = c.distance + 1.0;
  const double aspect = static_cast<double>(std::max(width, 1)) / std::max(height, 1);
  m.projection = perspective(c.fieldOfViewDeg, aspect, zNear, zFar);
  m.modelViewProjection = multiply(m.projection, m.modelView);
  return m;
}

ScreenPoint projectPoint(const Camera& camera, int width, int height,
                         const std::array<double, 3>& model) {
  const LandscapeMatrices m = landscapeMatrices(camera, width, height);
  const Mat4& a = m.modelViewProjection;
  std::array<double, 4> clip{};
  for (std::size_t row = 0; row < 4; ++row) {
    clip[row] = a[row] * model[0] + a[4 + row] * model[1] + a[8 + row] * model[2] + a[12 + row];
  }
  ScreenPoint p;
  if (!(clip[3] > 0.0)) {
    return p;
  }
  const double nx = clip[0] / clip[3];
  const double ny = clip[1] / clip[3];
  const double nz = clip[2] / clip[3];
  const int w = std::max(width, 1);
  const int h = std::max(height, 1);
  p.x = 0.5 * (nx + 1.0) * w;
  p.y = 0.5 * (1.0 - ny) * h;
  p.depth = 0.5 * (nz + 1.0);
  p.visible = std::abs(nx) <= 1.0 && std::abs(ny) <= 1.0 && std::abs(nz) <= 1.0;
  return p;
}

}  // namespace resetlab::ui
