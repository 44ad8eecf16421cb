// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/report_landscape.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "figures/display_format.hpp"
#include "figures/figure_helpers.hpp"
#include "landscape/osmesa_render.hpp"
#include "resetlab/structures/structure_registry.hpp"
#include "resetlab/study/design_landscape.hpp"

namespace resetlab::ui {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Range {
  double lo = kNaN, hi = kNaN;
  std::size_t finite = 0;
};

Range rangeOf(const std::vector<double>& v) {
  Range r;
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    r.lo = r.finite ? std::min(r.lo, x) : x;
    r.hi = r.finite ? std::max(r.hi, x) : x;
    ++r.finite;
  }
  return r;
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return kNaN;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

LandscapeGrid landscapeGrid(const DesignLandscape& landscape, LandscapeValue value, double markerZ, double clipAt) {
  LandscapeGrid g;
  g.xs = landscape.gamma;
  g.ys = landscape.alpha;
  g.xLabel = "γ";
  g.yLabel = "α";
  if (value == LandscapeValue::PhaseMargin) {
    g.z = landscape.phaseMarginDeg;
    g.zLabel = "phase margin [°]";
  } else {
    g.z.resize(landscape.trackingRms.size());
    std::transform(landscape.trackingRms.begin(), landscape.trackingRms.end(), g.z.begin(),
                   [clipAt](double m) { return std::isfinite(m) ? std::min(m * 1e9, clipAt) : kNaN; });
    g.zLabel = "RMS tracking error [nm]";
    markerZ = std::min(markerZ, clipAt);
  }
  g.markerX = landscape.designGamma;
  g.markerY = landscape.designAlpha;
  g.markerZ = markerZ;
  g.hasMarker = true;
  return g;
}

std::vector<LandscapeImage> renderLandscapeImages(const StudyResult& study) {
  std::vector<LandscapeImage> images;
  if (study.landscape) {
    const DesignLandscape& l = *study.landscape;
    const ControllerResult& c = *study.find(l.controller);
    const QString label = controllerLabel(c);
    const QString stem = QString::fromStdString(c.spec.name);
    const double fc = radPerSecToHz(l.crossover);
    const std::size_t total = l.phaseMarginDeg.size();
    const QString marker = QStringLiteral("γ = %1, α = %2").arg(displayFixed(l.designGamma, 3), displayFixed(l.designAlpha, 2));
    const QString rule = !structureOf(c.spec).reference(c.spec).empty()
                             ? QStringLiteral("Kp raised to the reference PID's high-frequency gain")
                             : QStringLiteral("Kp set so that |L_DF(j2π·%1 Hz)| = 1").arg(displayFixed(fc, 0));
    Camera camera;

    {
      LandscapeImage img;
      img.title = QStringLiteral("Design landscape of %1: phase margin over (γ, α)").arg(label);
      img.fileStem = QStringLiteral("landscape_%1_phase_margin").arg(stem);
      const double pm = c.metrics.phaseMarginDeg.value_or(kNaN);
      const Range r = rangeOf(l.phaseMarginDeg);
      std::string error;
      img.image = renderLandscapeOffscreen(landscapeGrid(l, LandscapeValue::PhaseMargin, pm), camera,
                                           kLandscapeImageWidth, kLandscapeImageHeight, &error);
      img.error = QString::fromStdString(error);
      img.caption = QStringLiteral("Phase margin of the DF loop at its first gain crossover, for every γ and α of a %1 × %2 grid, "
                                   "each point with %3. It spans %4° to %5° (%6 of %7 points have a crossover; grey floor "
                                   "patches have none). The magenta marker is the design: %8, PM %9°.")
                        .arg(QString::number(l.gamma.size()), QString::number(l.alpha.size()), rule, displayFixed(r.lo, 1),
                             displayFixed(r.hi, 1), QString::number(r.finite), QString::number(total), marker,
                             displayFixed(pm, 1));
      images.push_back(std::move(img));
    }
    if (!l.trackingRms.empty()) {
      LandscapeImage img;
      img.title = QStringLiteral("Design landscape of %1: RMS tracking error over (γ, α)").arg(label);
      img.fileStem = QStringLiteral("landscape_%1_tracking_rms").arg(stem);
      const double rms = c.tracking ? c.tracking->rms * 1e9 : kNaN;
      const double med = median(l.trackingRms) * 1e9;
      const double clip = std::isfinite(med) ? 3.0 * med : std::numeric_limits<double>::infinity();
      std::size_t clipped = 0;
      for (double v : l.trackingRms)
        if (std::isfinite(v) && v * 1e9 > clip) ++clipped;
      const Range r = rangeOf(l.trackingRms);
      std::string error;
      img.image = renderLandscapeOffscreen(landscapeGrid(l, LandscapeValue::TrackingRms, rms, clip), camera,
                                           kLandscapeImageWidth, kLandscapeImageHeight, &error);
      img.error = QString::fromStdString(error);
      img.caption = QStringLiteral("RMS tracking error (from the end of the first move to the end of the last) of the simulated %9 kHz loop on the triangular "
                                   "reference, same grid and tuning rule. It spans %1 nm to %2 nm; %3 of %4 points diverged "
                                   "or could not be simulated (grey floor patches); %5 points above %6 nm (3 × the median) are "
                                   "drawn at %6 nm. The magenta marker is the design: %7, RMS %8 nm.")
                        .arg(displayFixed(r.lo * 1e9, 1), displayFixed(r.hi * 1e9, 1), QString::number(total - r.finite),
                             QString::number(total), QString::number(clipped), displayFixed(clip, 0), marker,
                             displayFixed(rms, 1), displayFixed(study.design.samplingHz / 1e3, 0));
      images.push_back(std::move(img));
    }
  }
  return images;
}

}  // namespace resetlab::ui
