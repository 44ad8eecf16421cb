// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file report_landscape.hpp
/// The design landscapes of a report as images: phase margin and RMS tracking error of each
/// Reset PID over (γ, α), rendered headlessly with OSMesa (ui/landscape).
#include <limits>
#include <vector>

#include <QImage>
#include <QString>

#include "landscape/landscape_data.hpp"
#include "resetlab/study/study.hpp"

namespace resetlab::ui {

/// One rendered design-landscape image and what it shows.
struct LandscapeImage {
  QString title;
  QString caption;
  QString fileStem;
  QImage image;       ///< null if it could not be rendered (see error)
  QString error;
};

/// Which value of a DesignLandscape a grid shows.
enum class LandscapeValue { PhaseMargin, TrackingRms };

/// The landscape as the renderer's grid: x = γ, y = α, z = PM (°) or RMS error (nm), with the
/// design point as marker. RMS values above `clipAt` (nm, if finite) are drawn at `clipAt`.
LandscapeGrid landscapeGrid(const DesignLandscape& landscape, LandscapeValue value, double markerZ,
                            double clipAt = std::numeric_limits<double>::infinity());

/// Pixel size of the landscape images in reports.
inline constexpr int kLandscapeImageWidth = 720;
inline constexpr int kLandscapeImageHeight = 470;

/// Renders the landscape of `study` (two images per Reset PID), with captions.
std::vector<LandscapeImage> renderLandscapeImages(const StudyResult& study);

}  // namespace resetlab::ui
