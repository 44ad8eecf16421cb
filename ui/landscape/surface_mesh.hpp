// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file surface_mesh.hpp
/// Geometry of the design-landscape view, independent of any graphics API: the lit surface, the
/// axis box with its floor grid, and the current-design marker.
///
/// Model space: the grid's bounding box maps to x, y ∈ [0, 1] and z ∈ [0, kBoxHeight]
/// (z up). The camera orbits the centre of that box (see landscape_camera.hpp).
#include "landscape_data.hpp"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace resetlab::ui {

/// Height of the axis box in model units (its floor is the unit square).
inline constexpr double kBoxHeight = 0.6;

/// The marker's colour, 8-bit sRGB: pure magenta, drawn unlit so the pixels are exactly this.
inline constexpr std::array<unsigned char, 3> kMarkerColour{255, 0, 255};

/// Maps data coordinates (γ, α, value) to model space.
struct LandscapeFrame {
  double xMin = 0.0, xMax = 1.0;
  double yMin = 0.0, yMax = 1.0;
  double zMin = 0.0, zMax = 1.0;  ///< Range of the finite values (and of the marker), never empty.

  /// Model-space point of a data point; a NaN z maps to the floor (z = 0).
  std::array<double, 3> toModel(double x, double y, double z) const;
};

/// Checks the preconditions of LandscapeGrid. Returns false and, if @p error is not null, a
/// message naming the field and what was expected.
bool validateLandscapeGrid(const LandscapeGrid& grid, std::string* error);

/// Frame of a valid grid: x, y ranges from the axes, z range from the finite values and the
/// marker. A grid with no finite value, or a constant one, gets a range of width 1 around it.
/// @throws resetlab::InputError if the grid is not valid (see validateLandscapeGrid).
LandscapeFrame landscapeFrame(const LandscapeGrid& grid);

/// About @p maxCount "nice" values (1, 2 or 5 × 10^k steps) inside [lo, hi], ascending.
/// Precondition: lo < hi, both finite.
std::vector<double> niceTicks(double lo, double hi, int maxCount);

/// Vertex layouts (interleaved floats):
/// - lit triangles: position xyz, normal xyz, colour rgb (9 floats per vertex);
/// - unlit primitives: position xyz, colour rgb (6 floats per vertex).
inline constexpr std::size_t kLitStride = 9;
inline constexpr std::size_t kUnlitStride = 6;

/// Everything the renderer uploads for one grid.
struct SurfaceMesh {
  LandscapeFrame frame;
  /// Lit triangles: first the surface (colour = viridis of the normalised value, normals from the
  /// grid's finite differences), then one grey floor triangle under every triangle left out.
  std::vector<float> litTriangles;
  std::size_t surfaceTriangleCount = 0;  ///< Triangles of the surface itself.
  std::size_t holeTriangleCount = 0;     ///< Triangles left out because a corner is NaN.
  std::vector<float> axisLines;          ///< Unlit lines: box edges and floor grid.
  std::vector<float> markerLines;        ///< Unlit lines: marker stem down to the floor.
  std::vector<float> markerTriangles;    ///< Unlit triangles: the marker octahedron.
  std::array<double, 3> markerModel{};   ///< Marker centre in model space (if the grid has one).
  bool hasMarker = false;
  std::vector<double> xTicks, yTicks, zTicks;  ///< Tick values in data units.
  std::string xLabel, yLabel, zLabel;          ///< Axis titles, UTF-8 (copied from the grid).
};

/// Builds the mesh of a grid. Every grid cell is split along its (ix, iy)–(ix+1, iy+1) diagonal
/// into two triangles, so a full grid has 2·(nx−1)·(ny−1) triangles; a triangle with a NaN corner
/// is left out (an interior NaN vertex removes the 6 triangles around it).
/// @throws resetlab::InputError if the grid is not valid (see validateLandscapeGrid).
SurfaceMesh buildSurfaceMesh(const LandscapeGrid& grid);

}  // namespace resetlab::ui
