// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file osmesa_render.hpp
/// Headless rendering of the design landscape with OSMesa (no display, no GPU), for the report.
#include "landscape_camera.hpp"
#include "landscape_data.hpp"

#include <QtGui/QImage>

#include <string>

namespace resetlab::ui {

/// Options of renderLandscapeOffscreen.
struct OffscreenOptions {
  /// Render at this many times the size and scale down smoothly (anti-aliasing); 1 disables it.
  /// Lowered automatically when the enlarged image would exceed 8192 pixels on a side.
  int supersample = 2;
  /// Paint axis titles and tick values (needs a QGuiApplication; skipped without one).
  bool labels = true;
};

/// Largest width or height renderLandscapeOffscreen accepts [pixels].
inline constexpr int kMaxOffscreenSize = 8192;

/// Renders @p grid as seen by @p camera into a @p width × @p height image (top row first,
/// QImage::Format_RGBA8888) with a private OSMesa context; every GL entry point is fetched with
/// OSMesaGetProcAddress. Pixel (⌊p.x⌋, ⌊p.y⌋) of projectPoint(camera, width, height, …) is where
/// a model point lands. A Qt OpenGL context current on the calling thread is released for the
/// call and made current again afterwards.
///
/// Calls are serialised by a mutex, so any thread may call it. Never throws: on failure (bad
/// grid, size outside [1, kMaxOffscreenSize], OSMesa or GL failure) it returns a null QImage and,
/// if @p error is not null, a message.
QImage renderLandscapeOffscreen(const LandscapeGrid& grid, const Camera& camera, int width,
                                int height, std::string* error,
                                const OffscreenOptions& options = {});

}  // namespace resetlab::ui
