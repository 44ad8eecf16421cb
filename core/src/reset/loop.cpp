// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/reset/loop.hpp"

#include "resetlab/base/errors.hpp"

namespace resetlab {

const char* toString(ResponseKind k) {
  switch (k) {
    case ResponseKind::Controller: return "controller";
    case ResponseKind::Loop: return "loop";
    case ResponseKind::Sensitivity: return "sensitivity";
    case ResponseKind::Complementary: return "complementary";
  }
  return "?";
}

ResponseKind parseResponseKind(const std::string& name) {
  for (ResponseKind k : {ResponseKind::Controller, ResponseKind::Loop, ResponseKind::Sensitivity,
                         ResponseKind::Complementary}) {
    if (name == toString(k)) return k;
  }
  throw InputError("response must be one of controller, loop, sensitivity, complementary; got '" + name + "'");
}

Complex response(ResponseKind kind, const Controller& c, const PlantResponse& plant, double omega, int order) {
  if (order != 1 && (kind == ResponseKind::Sensitivity || kind == ResponseKind::Complementary))
    throw InputError(std::string("--order applies to the controller and loop responses, not to ") + toString(kind));
  const Complex controller = controllerResponse(c, omega, order);
  if (kind == ResponseKind::Controller) return controller;
  const Complex loop = controller * plant.at(order * omega);
  switch (kind) {
    case ResponseKind::Loop: return loop;
    case ResponseKind::Sensitivity: return 1.0 / (1.0 + loop);
    case ResponseKind::Complementary: return loop / (1.0 + loop);
    case ResponseKind::Controller: break;
  }
  return controller;
}

}  // namespace resetlab
