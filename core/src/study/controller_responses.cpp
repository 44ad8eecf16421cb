// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/study/controller_responses.hpp"

#include <algorithm>

#include "resetlab/base/errors.hpp"

namespace resetlab {

double responseStartHz() { return 1.0; }

double responseStopHz(const Design& design) { return std::min(1.0e4, 0.5 * design.samplingHz); }

std::pair<double, double> responseRange(const Design& design, const PlantResponse& plant) {
  return {std::max(hzToRadPerSec(responseStartHz()), plant.lowestOmega()),
          std::min(hzToRadPerSec(responseStopHz(design)), plant.highestOmega())};
}

namespace {

// The lead of a block with a reset element: its DF, its base linear twin (A_ρ = I) and its third
// harmonic, on r.leadOmega.
void fillResetLead(const Controller& block, ControllerResponses& r) {
  const Controller linear = baseLinearTwin(block);
  r.leadWithoutReset.resize(r.leadOmega.size());
  r.leadThirdHarmonic.resize(r.leadOmega.size());
  for (std::size_t i = 0; i < r.leadOmega.size(); ++i) {
    const double w = r.leadOmega[i];
    r.lead[i] = controllerResponse(block, w);
    r.leadWithoutReset[i] = controllerResponse(linear, w);
    r.leadThirdHarmonic[i] = controllerResponse(block, w, 3);
  }
}

}  // namespace

ControllerResponses controllerResponses(const ControllerResult& c, const Design& design, const PlantResponse& plant) {
  if (!c.ok()) throw DesignError(*c.error);
  ControllerResponses r;
  const auto [w0, w1] = responseRange(design, plant);
  r.loopOmega = logspace(w0, w1, kLoopResponsePoints);
  r.loop.resize(r.loopOmega.size());
  r.sensitivity.resize(r.loopOmega.size());
  r.complementary.resize(r.loopOmega.size());
  for (std::size_t i = 0; i < r.loopOmega.size(); ++i) {
    const double w = r.loopOmega[i];
    r.loop[i] = controllerResponse(c.controller, w) * plant.at(w);
    r.sensitivity[i] = 1.0 / (1.0 + r.loop[i]);
    r.complementary[i] = r.loop[i] / (1.0 + r.loop[i]);
  }
  r.leadOmega = logspace(w0, w1, kLeadResponsePoints);
  r.lead.resize(r.leadOmega.size());
  if (c.lead.reset) {
    fillResetLead(*c.lead.reset, r);
  } else if (c.lead.linear) {
    for (std::size_t i = 0; i < r.leadOmega.size(); ++i) r.lead[i] = c.lead.linear->at(r.leadOmega[i]);
  }
  return r;
}

}  // namespace resetlab
