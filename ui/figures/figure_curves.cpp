// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/figure_curves.hpp"

#include <algorithm>
#include <cmath>

#include "figures/figure_helpers.hpp"
#include "resetlab/units.hpp"

namespace resetlab::ui {

namespace {

void setBode(const std::vector<double>& hz, const std::vector<Complex>& values, CurvePoints& db, CurvePoints& deg) {
  const BodeData b = bodeData(hz, values);
  db = curvePoints(b.hz, b.magnitudeDb);
  deg = curvePoints(b.hz, b.phaseDeg);
}

void addLoopCurves(ControllerCurves& out, const StudyResult& study, const ControllerResult& c) {
  const std::vector<double> hz = hzGrid(figureStartHz(), figureStopHz(study.design), kLoopGridPoints);
  std::vector<Complex> loop(hz.size());
  std::vector<double> s(hz.size()), t(hz.size());
  for (std::size_t i = 0; i < hz.size(); ++i) {
    const double w = hzToRadPerSec(hz[i]);
    loop[i] = controllerResponse(c.controller, w) * study.plant.at(w);
    s[i] = toDb(std::abs(1.0 / (1.0 + loop[i])));
    t[i] = toDb(std::abs(loop[i] / (1.0 + loop[i])));
  }
  setBode(hz, loop, out.openLoopDb, out.openLoopDeg);
  out.sensitivityDb = curvePoints(hz, s);
  out.complementaryDb = curvePoints(hz, t);
}

void addLeadCurves(ControllerCurves& out, const StudyResult& study, const ControllerResult& c) {
  const std::vector<double> hz = hzGrid(figureStartHz(), figureStopHz(study.design), kLeadGridPoints);
  std::vector<Complex> lead(hz.size());
  if (c.resetPid) {
    const ResetPidParameters& p = *c.resetPid;
    const ResetElement sigmaR = gfore(p.alpha * p.derivativeCorner, p.gamma);
    const TransferFunction zeroPart = zero(p.derivativeCorner);
    const TransferFunction base = lowPass(p.alpha * p.derivativeCorner) * zeroPart;
    std::vector<Complex> withoutReset(hz.size());
    std::vector<double> h3(hz.size());
    for (std::size_t i = 0; i < hz.size(); ++i) {
      const double w = hzToRadPerSec(hz[i]);
      lead[i] = describingFunction(sigmaR, w) * zeroPart.at(w);
      withoutReset[i] = base.at(w);
      h3[i] = toDb(std::abs(sidf(sigmaR, w, 3) * zeroPart.at(3.0 * w)));
    }
    setBode(hz, lead, out.leadDb, out.leadDeg);
    setBode(hz, withoutReset, out.withoutResetDb, out.withoutResetDeg);
    out.thirdHarmonicDb = curvePoints(hz, h3);
  } else if (c.pid) {
    const TransferFunction l = resetlab::lead(c.pid->derivativeCorner, c.pid->tamingCorner);
    for (std::size_t i = 0; i < hz.size(); ++i) lead[i] = l.at(hzToRadPerSec(hz[i]));
    setBode(hz, lead, out.leadDb, out.leadDeg);
  }
}

}  // namespace

ControllerCurves frequencyCurves(const StudyResult& study, const ControllerResult& controller) {
  ControllerCurves out;
  addLoopCurves(out, study, controller);
  addLeadCurves(out, study, controller);
  return out;
}

void addTrackingCurves(ControllerCurves& curves, const SimulationResult& tracking) {
  curves.referenceNm = curvePoints(tracking.t, tracking.r, 1e9);
  curves.trackingErrorNm = curvePoints(tracking.t, tracking.e, 1e9);
}

void addNoiseCurves(ControllerCurves& curves, const SimulationResult& noise) {
  curves.noiseErrorNm = curvePoints(noise.t, noise.e, 1e9);
  curves.noisePeakNm = 0.0;
  for (double e : noise.e) curves.noisePeakNm = std::max(curves.noisePeakNm, std::abs(e) * 1e9);
}

std::shared_ptr<const ControllerCurves> computeCurves(const StudyResult& study, const ControllerResult& controller,
                                                      const SimulationResult* tracking, const SimulationResult* noise) {
  auto out = std::make_shared<ControllerCurves>(frequencyCurves(study, controller));
  if (tracking) addTrackingCurves(*out, *tracking);
  if (noise) addNoiseCurves(*out, *noise);
  return out;
}

const SimulationResult* runOf(const RunsByController& runs, const std::string& name) {
  const auto it = runs.find(name);
  return it == runs.end() || !it->second || it->second->t.empty() ? nullptr : it->second.get();
}

std::shared_ptr<const ControllerCurves> curvesOf(const FigureData& data, const ControllerResult& controller) {
  const std::string& name = controller.spec.name;
  if (const auto it = data.curves.find(name); it != data.curves.end() && it->second) return it->second;
  return computeCurves(*data.study, controller, runOf(data.tracking, name), runOf(data.noise, name));
}

}  // namespace resetlab::ui
