// SPDX-License-Identifier: GPL-3.0-or-later
#include "surface_mesh.hpp"

#include "colormap.hpp"
#include "resetlab/base/errors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace resetlab::ui {

namespace {

using Vec3 = std::array<double, 3>;

constexpr Rgb kBoxColour{0.30F, 0.30F, 0.30F};
constexpr Rgb kGridColour{0.80F, 0.80F, 0.80F};
constexpr Rgb kHoleColour{0.62F, 0.62F, 0.62F};
constexpr double kMarkerRadius = 0.04;  // model units
constexpr double kHoleLift = -0.002;     // grey floor patches sit just under the floor grid

Rgb markerRgb() {
  return {static_cast<float>(kMarkerColour[0]) / 255.0F,
          static_cast<float>(kMarkerColour[1]) / 255.0F,
          static_cast<float>(kMarkerColour[2]) / 255.0F};
}

bool strictlyIncreasingFinite(const std::vector<double>& v) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || (i > 0 && !(v[i] > v[i - 1]))) {
      return false;
    }
  }
  return true;
}

void pushUnlit(std::vector<float>& out, const Vec3& p, const Rgb& c) {
  for (double x : p) {
    out.push_back(static_cast<float>(x));
  }
  out.insert(out.end(), c.begin(), c.end());
}

void pushLine(std::vector<float>& out, const Vec3& a, const Vec3& b, const Rgb& c) {
  pushUnlit(out, a, c);
  pushUnlit(out, b, c);
}

void pushLit(std::vector<float>& out, const Vec3& p, const Vec3& n, const Rgb& c) {
  for (double x : p) {
    out.push_back(static_cast<float>(x));
  }
  for (double x : n) {
    out.push_back(static_cast<float>(x));
  }
  out.insert(out.end(), c.begin(), c.end());
}

// Regular octahedron around a centre: 8 triangles.
void pushOctahedron(std::vector<float>& out, const Vec3& centre, double r, const Rgb& c) {
  const auto at = [&](double dx, double dy, double dz) {
    return Vec3{centre[0] + dx, centre[1] + dy, centre[2] + dz};
  };
  const std::array<Vec3, 4> ring{at(r, 0, 0), at(0, r, 0), at(-r, 0, 0), at(0, -r, 0)};
  const Vec3 top = at(0, 0, r);
  const Vec3 bottom = at(0, 0, -r);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec3& a = ring[i];
    const Vec3& b = ring[(i + 1) % ring.size()];
    pushUnlit(out, a, c);
    pushUnlit(out, b, c);
    pushUnlit(out, top, c);
    pushUnlit(out, b, c);
    pushUnlit(out, a, c);
    pushUnlit(out, bottom, c);
  }
}

void buildAxes(SurfaceMesh& mesh) {
  const double h = kBoxHeight;
  const std::array<Vec3, 8> corner{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0},
                                   Vec3{0, 0, h}, Vec3{1, 0, h}, Vec3{1, 1, h}, Vec3{0, 1, h}};
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t j = (i + 1) % 4;
    pushLine(mesh.axisLines, corner[i], corner[j], kBoxColour);          // floor rectangle
    pushLine(mesh.axisLines, corner[i + 4], corner[j + 4], kBoxColour);  // top rectangle
    pushLine(mesh.axisLines, corner[i], corner[i + 4], kBoxColour);      // vertical edges
  }
  const LandscapeFrame& f = mesh.frame;
  for (double x : mesh.xTicks) {
    const double u = f.toModel(x, f.yMin, f.zMin)[0];
    pushLine(mesh.axisLines, {u, 0, 0}, {u, 1, 0}, kGridColour);
  }
  for (double y : mesh.yTicks) {
    const double v = f.toModel(f.xMin, y, f.zMin)[1];
    pushLine(mesh.axisLines, {0, v, 0}, {1, v, 0}, kGridColour);
  }
}

}  // namespace

std::array<double, 3> LandscapeFrame::toModel(double x, double y, double z) const {
  const double u = (x - xMin) / (xMax - xMin);
  const double v = (y - yMin) / (yMax - yMin);
  const double w = std::isfinite(z) ? (z - zMin) / (zMax - zMin) * kBoxHeight : 0.0;
  return {u, v, w};
}

bool validateLandscapeGrid(const LandscapeGrid& grid, std::string* error) {
  std::ostringstream message;
  if (grid.xs.size() < 2 || grid.ys.size() < 2) {
    message << "landscape grid needs at least 2 x values and 2 y values, got " << grid.xs.size()
            << " x " << grid.ys.size();
  } else if (!strictlyIncreasingFinite(grid.xs)) {
    message << "landscape grid x values must be finite and strictly increasing";
  } else if (!strictlyIncreasingFinite(grid.ys)) {
    message << "landscape grid y values must be finite and strictly increasing";
  } else if (grid.z.size() != grid.xs.size() * grid.ys.size()) {
    message << "landscape grid z must hold " << grid.xs.size() << " x " << grid.ys.size() << " = "
            << grid.xs.size() * grid.ys.size() << " values, got " << grid.z.size();
  } else if (grid.hasMarker && (!std::isfinite(grid.markerX) || !std::isfinite(grid.markerY))) {
    message << "landscape marker position must be finite, got (" << grid.markerX << ", "
            << grid.markerY << ")";
  } else {
    return true;
  }
  if (error != nullptr) {
    *error = message.str();
  }
  return false;
}

LandscapeFrame landscapeFrame(const LandscapeGrid& grid) {
  std::string error;
  if (!validateLandscapeGrid(grid, &error)) {
    throw InputError(error);
  }
  LandscapeFrame f;
  f.xMin = grid.xs.front();
  f.xMax = grid.xs.back();
  f.yMin = grid.ys.front();
  f.yMax = grid.ys.back();
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (double z : grid.z) {
    if (std::isfinite(z)) {
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
  }
  if (grid.hasMarker && std::isfinite(grid.markerZ)) {
    lo = std::min(lo, grid.markerZ);
    hi = std::max(hi, grid.markerZ);
  }
  if (!(lo <= hi)) {
    lo = 0.0;
    hi = 1.0;
  } else if (!(hi - lo > 1e-12 * std::max(1.0, std::abs(hi)))) {
    lo -= 0.5;
    hi += 0.5;
  }
  f.zMin = lo;
  f.zMax = hi;
  return f;
}

std::vector<double> niceTicks(double lo, double hi, int maxCount) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || maxCount < 2) {
    return ticks;
  }
  const double rough = (hi - lo) / static_cast<double>(maxCount - 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(rough)));
  double step = magnitude * 10.0;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * magnitude >= rough) {
      step = m * magnitude;
      break;
    }
  }
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (double t = first; t <= hi + 1e-9 * step; t += step) {
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  }
  return ticks;
}

SurfaceMesh buildSurfaceMesh(const LandscapeGrid& grid) {
  SurfaceMesh mesh;
  mesh.frame = landscapeFrame(grid);  // validates
  const LandscapeFrame& f = mesh.frame;
  const std::size_t nx = grid.xs.size();
  const std::size_t ny = grid.ys.size();
  const auto value = [&](std::size_t ix, std::size_t iy) { return grid.z[iy * nx + ix]; };

  // Model-space vertices, normals and colours of every grid point.
  std::vector<Vec3> position(nx * ny);
  std::vector<Vec3> normal(nx * ny);
  std::vector<Rgb> colour(nx * ny);
  for (std::size_t iy = 0; iy < ny; ++iy) {
    for (std::size_t ix = 0; ix < nx; ++ix) {
      const std::size_t k = iy * nx + ix;
      position[k] = f.toModel(grid.xs[ix], grid.ys[iy], value(ix, iy));
      colour[k] = viridis(position[k][2] / kBoxHeight);
    }
  }
  // Slope of the model surface along one grid direction, from the finite neighbours.
  const auto slope = [&](std::size_t k, std::size_t kMinus, std::size_t kPlus, bool hasMinus,
                         bool hasPlus, std::size_t axis) {
    hasMinus = hasMinus && std::isfinite(grid.z[kMinus]);
    hasPlus = hasPlus && std::isfinite(grid.z[kPlus]);
    const std::size_t a = hasMinus ? kMinus : k;
    const std::size_t b = hasPlus ? kPlus : k;
    if (a == b) {
      return 0.0;
    }
    return (position[b][2] - position[a][2]) / (position[b][axis] - position[a][axis]);
  };
  for (std::size_t iy = 0; iy < ny; ++iy) {
    for (std::size_t ix = 0; ix < nx; ++ix) {
      const std::size_t k = iy * nx + ix;
      const double dzdx = slope(k, k - (ix > 0 ? 1 : 0), k + (ix + 1 < nx ? 1 : 0), ix > 0,
                                ix + 1 < nx, 0);
      const double dzdy = slope(k, k - (iy > 0 ? nx : 0), k + (iy + 1 < ny ? nx : 0), iy > 0,
                                iy + 1 < ny, 1);
      const double length = std::sqrt(dzdx * dzdx + dzdy * dzdy + 1.0);
      normal[k] = {-dzdx / length, -dzdy / length, 1.0 / length};
    }
  }

  std::vector<std::array<std::size_t, 3>> holes;
  for (std::size_t iy = 0; iy + 1 < ny; ++iy) {
    for (std::size_t ix = 0; ix + 1 < nx; ++ix) {
      const std::size_t k00 = iy * nx + ix;
      const std::size_t k10 = k00 + 1;
      const std::size_t k01 = k00 + nx;
      const std::size_t k11 = k01 + 1;
      for (const auto& tri : {std::array<std::size_t, 3>{k00, k10, k11},
                              std::array<std::size_t, 3>{k00, k11, k01}}) {
        const bool feasible = std::all_of(tri.begin(), tri.end(),
                                          [&](std::size_t k) { return std::isfinite(grid.z[k]); });
        if (!feasible) {
          holes.push_back(tri);
          continue;
        }
        for (std::size_t k : tri) {
          pushLit(mesh.litTriangles, position[k], normal[k], colour[k]);
        }
        ++mesh.surfaceTriangleCount;
      }
    }
  }
  for (const auto& tri : holes) {
    for (std::size_t k : tri) {
      pushLit(mesh.litTriangles, {position[k][0], position[k][1], kHoleLift}, {0, 0, 1},
              kHoleColour);
    }
  }
  mesh.holeTriangleCount = holes.size();

  mesh.xTicks = niceTicks(f.xMin, f.xMax, 6);
  mesh.yTicks = niceTicks(f.yMin, f.yMax, 6);
  mesh.zTicks = niceTicks(f.zMin, f.zMax, 5);
  mesh.xLabel = grid.xLabel;
  mesh.yLabel = grid.yLabel;
  mesh.zLabel = grid.zLabel;
  buildAxes(mesh);

  if (grid.hasMarker) {
    mesh.hasMarker = true;
    mesh.markerModel = f.toModel(grid.markerX, grid.markerY, grid.markerZ);
    const Vec3& m = mesh.markerModel;
    pushOctahedron(mesh.markerTriangles, m, kMarkerRadius, markerRgb());
    pushLine(mesh.markerLines, m, {m[0], m[1], 0.0}, markerRgb());
    // A small cross on the floor under the design point.
    const double c = kMarkerRadius;
    pushLine(mesh.markerLines, {m[0] - c, m[1], 0.0}, {m[0] + c, m[1], 0.0}, markerRgb());
    pushLine(mesh.markerLines, {m[0], m[1] - c, 0.0}, {m[0], m[1] + c, 0.0}, markerRgb());
  }
  return mesh;
}

}  // namespace resetlab::ui
