// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file landscape_renderer.hpp
/// The one OpenGL renderer of the design landscape, shared by the window (LandscapeWidget) and
/// the headless report (renderLandscapeOffscreen). OpenGL 2.1 / GLSL 1.20 with plain vertex
/// buffers, so it runs on desktop GL compatibility contexts and on OSMesa (llvmpipe) alike.
///
/// The surface is lit with ambient + two-sided Lambert shading from a light fixed to the eye;
/// axes and the current-design marker are unlit, and the marker is drawn last without depth test
/// so it stays visible (in exactly kMarkerColour) even when the surface hides the design point.
#include "gl_functions.hpp"
#include "landscape_camera.hpp"
#include "landscape_data.hpp"
#include "surface_mesh.hpp"

#include <optional>
#include <string>

namespace resetlab::ui {

/// Background of the view, 8-bit sRGB (white, to match the report's figures).
inline constexpr std::array<unsigned char, 3> kLandscapeBackground{255, 255, 255};

/// Draws a SurfaceMesh with a given GL function table.
///
/// Every method that touches GL must be called with the table's context current. The
/// destructor does not touch GL: call release() while the context is still current.
class LandscapeRenderer {
public:
  /// @p gl must outlive the renderer and belong to the context used for every call.
  explicit LandscapeRenderer(const gl::Functions& gl);
  ~LandscapeRenderer();
  LandscapeRenderer(const LandscapeRenderer&) = delete;
  LandscapeRenderer& operator=(const LandscapeRenderer&) = delete;

  /// Compiles the shaders and creates the buffers. Returns false with a message on failure.
  bool initialize(std::string* error);
  bool isInitialized() const { return initialized_; }

  /// Builds the mesh of @p grid and uploads it. Returns false with a message if the grid is not
  /// valid (the previous mesh is then dropped) or the renderer is not initialised.
  bool setGrid(const LandscapeGrid& grid, std::string* error);
  /// Uploads a mesh built elsewhere (e.g. off the GUI thread).
  bool setMesh(SurfaceMesh mesh, std::string* error);
  /// The uploaded mesh, if any.
  const SurfaceMesh* mesh() const { return mesh_ ? &*mesh_ : nullptr; }

  /// Clears the viewport (@p width × @p height pixels of the current framebuffer) and draws the
  /// uploaded mesh; @p pixelScale multiplies line widths (device-pixel ratio, supersampling).
  /// Leaves no program, buffer or vertex array bound and the depth test disabled.
  /// Returns false with a message if GL reported an error.
  bool render(const Camera& camera, int width, int height, double pixelScale, std::string* error);

  /// Deletes the GL objects (context must be current). Safe to call twice.
  void release();

private:
  struct Buffer {
    gl::Uint id = 0;
    gl::Sizei vertexCount = 0;
  };
  void upload(Buffer& buffer, const std::vector<float>& data, std::size_t stride);
  void drawUnlit(const Buffer& buffer, gl::Enum mode);

  const gl::Functions& gl_;
  bool initialized_ = false;
  gl::Uint litProgram_ = 0;
  gl::Uint unlitProgram_ = 0;
  Buffer surface_, axes_, markerLines_, markerTriangles_;
  std::optional<SurfaceMesh> mesh_;
};

/// Window pixel of a data point (γ, α, value) of @p mesh's grid: the same projection the renderer
/// draws with (a NaN value projects onto the floor).
ScreenPoint projectDataPoint(const SurfaceMesh& mesh, const Camera& camera, int width, int height,
                             double x, double y, double z);

}  // namespace resetlab::ui
