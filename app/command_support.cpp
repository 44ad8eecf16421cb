// SPDX-License-Identifier: GPL-3.0-or-later
// What the subcommands share: the design argument and the controller they name.
#include "commands.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"

namespace resetlab::app {

Design designFromArgument(const std::string& path) { return path.empty() ? paperDesign() : loadDesign(path); }

StudyRequest analyzeRequest() {
  StudyRequest request;
  request.harmonics = true;
  request.timeDomain = true;
  request.identification = true;
  return request;
}

const ControllerResult& computedController(const StudyResult& study, const std::string& name) {
  const ControllerResult* c = study.find(name);
  if (!c) throw InputError("the design has no controller named '" + name + "'");
  if (!c->ok()) throw DesignError(*c->error);
  return *c;
}

}  // namespace resetlab::app
