// SPDX-License-Identifier: GPL-3.0-or-later
// resetlab simulate [DESIGN] --controller NAME --case tracking|noise → CSV t,r,y,e,u,reset
// (SI units: s, m, m, m, N; reset is 1 at the samples where the reset fired).
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/simulation/time_domain.hpp"

namespace resetlab::app {

void addSimulateCommand(CLI::App& app, Action& action) {
  struct Options {
    std::string design, controller, which = "tracking";
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("simulate", "Simulate the sampled closed loop (20 kHz by default) and print "
                                                 "CSV t,r,y,e,u,reset in SI units (s, m, m, m, N, 0/1)");
  cmd->add_option("design", o->design, "Design file (default: the built-in paper design)");
  cmd->add_option("--controller", o->controller, "Controller name, e.g. pid, reset_a, reset_b")->required();
  cmd->add_option("--case", o->which, "tracking: the triangular reference with feedforward; noise: r = 0 with "
                                      "uniform measurement noise")
      ->check(CLI::IsMember({"tracking", "noise"}))
      ->capture_default_str();
  cmd->callback([o, &action] {
    action = [o] {
      const SimulationCase which = parseSimulationCase(o->which);
      StudyRequest request;
      request.only = {o->controller};
      request.timeDomain = true;
      const std::shared_ptr<const StudyResult> study = runStudy(designFromArgument(o->design), request);
      const ControllerResult& c = computedController(*study, o->controller);
      if (study->inputsError) throw InputError(*study->inputsError);
      const std::shared_ptr<const SimulationResult> recorded = which == SimulationCase::Tracking ? c.trackingRun : c.noiseRun;
      if (!recorded) throw DesignError(c.timeDomainError.value_or(o->controller + ": the simulation did not run"));
      const SimulationResult& run = *recorded;
      std::printf("t,r,y,e,u,reset\n");
      for (std::size_t k = 0; k < run.t.size(); ++k)
        std::printf("%.8g,%.10g,%.10g,%.10g,%.10g,%d\n", run.t[k], run.r[k], run.y[k], run.e[k], run.u[k],
                    static_cast<int>(run.reset[k]));
      if (run.diverged) {
        std::fflush(stdout);
        throw DesignError(divergedMessage(o->controller, which, run) + "; the rows above stop there");
      }
      return kExitOk;
    };
  });
}

}  // namespace resetlab::app
