// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/figure_curves.hpp"

#include <algorithm>
#include <cmath>

#include "figures/figure_helpers.hpp"
#include "resetlab/harmonics/closed_loop_harmonics.hpp"
#include "resetlab/study/controller_responses.hpp"

namespace resetlab::ui {

namespace {

std::vector<double> hzOf(const std::vector<double>& omega) {
  std::vector<double> hz(omega.size());
  std::transform(omega.begin(), omega.end(), hz.begin(), radPerSecToHz);
  return hz;
}

void setBode(const std::vector<double>& hz, const std::vector<Complex>& values, CurvePoints& db, CurvePoints& deg) {
  const BodeData b = bodeData(hz, values);
  db = curvePoints(b.hz, b.magnitudeDb);
  deg = curvePoints(b.hz, b.phaseDeg);
}

CurvePoints magnitudeDb(const std::vector<double>& hz, const std::vector<Complex>& values) {
  std::vector<double> db(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) db[i] = toDb(std::abs(values[i]));
  return curvePoints(hz, db);
}

void addResponseCurves(ControllerCurves& out, const ControllerResponses& r) {
  const std::vector<double> loopHz = hzOf(r.loopOmega);
  setBode(loopHz, r.loop, out.openLoopDb, out.openLoopDeg);
  out.sensitivityDb = magnitudeDb(loopHz, r.sensitivity);
  out.complementaryDb = magnitudeDb(loopHz, r.complementary);
  const std::vector<double> leadHz = hzOf(r.leadOmega);
  setBode(leadHz, r.lead, out.leadDb, out.leadDeg);
  if (!r.leadWithoutReset.empty()) setBode(leadHz, r.leadWithoutReset, out.withoutResetDb, out.withoutResetDeg);
  if (!r.leadThirdHarmonic.empty()) out.thirdHarmonicDb = magnitudeDb(leadHz, r.leadThirdHarmonic);
}

}  // namespace

std::shared_ptr<const ControllerCurves> computeCurves(const StudyResult& study, const ControllerResult& c) {
  auto out = std::make_shared<ControllerCurves>();
  out->responses = c.responses ? c.responses
                               : std::make_shared<const ControllerResponses>(controllerResponses(c, study.design, study.plant));
  addResponseCurves(*out, *out->responses);
  out->harmonics = c.harmonics;
  if (c.harmonics) {
    std::vector<double> db(c.harmonics->pseudoSensitivity.size());
    for (std::size_t i = 0; i < db.size(); ++i) db[i] = toDb(c.harmonics->pseudoSensitivity[i]);
    out->pseudoSensitivityDb = curvePoints(hzOf(c.harmonics->omega), db);
  }
  out->trackingRun = c.trackingRun;
  out->noiseRun = c.noiseRun;
  if (const SimulationResult* tracking = runOf(c, SimulationCase::Tracking)) {
    out->referenceNm = curvePoints(tracking->t, tracking->r, 1e9);
    out->trackingErrorNm = curvePoints(tracking->t, tracking->e, 1e9);
  }
  if (const SimulationResult* noise = runOf(c, SimulationCase::Noise)) {
    out->noiseErrorNm = curvePoints(noise->t, noise->e, 1e9);
    for (double e : noise->e) out->noisePeakNm = std::max(out->noisePeakNm, std::abs(e) * 1e9);
  }
  return out;
}

bool curvesMatch(const ControllerCurves& curves, const ControllerResult& c) {
  return c.responses && curves.responses == c.responses && curves.harmonics == c.harmonics &&
         curves.trackingRun == c.trackingRun && curves.noiseRun == c.noiseRun;
}

std::shared_ptr<const ControllerCurves> curvesOf(const FigureData& data, const ControllerResult& controller) {
  if (const auto it = data.curves.find(controller.spec.name); it != data.curves.end() && it->second) return it->second;
  return computeCurves(*data.study, controller);
}

}  // namespace resetlab::ui
