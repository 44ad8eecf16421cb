// SPDX-License-Identifier: GPL-3.0-or-later
// resetlab tune [DESIGN] --controller NAME --objective tracking|precision|weighted …: the automatic
// tuner (DESIGN §3.15, §6.1). Writes the tuned design atomically, prints a summary or the
// resetlab.tune/1 JSON; exit 3 when no candidate satisfies the constraints.
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "resetlab/tuning/autotune.hpp"
#include "resetlab/tuning/autotune_export.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "tune_summary.hpp"

namespace resetlab::app {

namespace {

struct TuneOptions {
  std::string design, controller, objective, precision, vary, pareto, output;
  std::optional<double> weight;
  std::vector<std::string> bounds, constraints;
  std::optional<std::uint64_t> seed;
  std::optional<int> budget;
  bool json = false;
};

double boundNumber(const std::string& text, const std::string& option) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || !end || *end != '\0')
    throw InputError("--bounds '" + option + "': '" + text + "' is not a number; expected NAME=LOW:HIGH, e.g. gamma=-0.5:0.9");
  return v;
}

// "gamma=-0.5:0.9" → (gamma, [−0.5, 0.9]).
std::pair<TuningVariable, VariableBounds> parseBounds(const std::string& text) {
  const std::size_t eq = text.find('=');
  const std::size_t colon = eq == std::string::npos ? std::string::npos : text.find(':', eq + 1);
  if (eq == std::string::npos || colon == std::string::npos)
    throw InputError("--bounds '" + text + "': expected NAME=LOW:HIGH, e.g. gamma=-0.5:0.9 or crossover=100:400");
  TuningVariable v{};
  try {
    v = parseTuningVariable(text.substr(0, eq));
  } catch (const InputError& e) {
    throw InputError("--bounds '" + text + "': " + e.what());
  }
  return {v, {boundNumber(text.substr(eq + 1, colon - eq - 1), text), boundNumber(text.substr(colon + 1), text)}};
}

// The design's `tuning` object, overridden by what the command line gives.
TuningSettings settingsFrom(const TuneOptions& o, const Design& design) {
  TuningSettings s = design.tuning.value_or(TuningSettings{});
  if (!o.controller.empty() && o.controller != s.controller) {
    s.controller = o.controller;
    s.vary.clear();  // the file's variables and bounds were for another controller
    s.bounds.clear();
  }
  if (s.controller.empty()) throw InputError("--controller: name the controller to tune (e.g. --controller reset_b)");
  if (!o.objective.empty()) s.objective = parseTuningObjective(o.objective);
  if (!o.precision.empty()) s.precision = parsePrecisionMeasure(o.precision);
  if (o.weight) {
    if (s.objective != TuningObjective::Weighted)
      throw InputError("--weight: the weight applies to --objective weighted, not " + std::string(toString(s.objective)));
    s.trackingWeight = *o.weight;
  }
  if (!o.vary.empty()) {
    s.vary = parseTuningVariables(o.vary);
    std::erase_if(s.bounds, [&](const auto& b) { return std::find(s.vary.begin(), s.vary.end(), b.first) == s.vary.end(); });
  }
  for (const std::string& text : o.bounds) {
    const auto [v, b] = parseBounds(text);
    if (s.vary.empty() && design.find(s.controller)) s.vary = defaultVariables(*design.find(s.controller));
    if (std::find(s.vary.begin(), s.vary.end(), v) == s.vary.end())
      throw InputError("--bounds '" + text + "': " + v + " is not varied; add it to --vary");
    s.bounds[v] = b;
  }
  if (!o.constraints.empty()) {
    s.constraints.clear();
    for (const std::string& c : o.constraints) s.constraints.push_back(parseConstraint(c));
  }
  if (o.seed) s.seed = *o.seed;
  if (o.budget) s.budget = *o.budget;
  validateTuningSettings(s, design, "");
  return s;
}

}  // namespace

void addTuneCommand(CLI::App& app, Action& action) {
  auto o = std::make_shared<TuneOptions>();
  CLI::App* cmd = app.add_subcommand(
      "tune", "Tune one controller on the sampled loop: search its design parameters for the lowest tracking or "
              "precision error under constraints, and write the tuned design");
  cmd->add_option("design", o->design, "Design file (default: the built-in paper design); its `tuning` object, if "
                                       "any, gives the defaults of the options below");
  cmd->add_option("--controller", o->controller, "Controller to tune, e.g. reset_b");
  cmd->add_option("--objective", o->objective,
                  "tracking: RMS tracking error; precision: error under measurement noise; weighted (default): "
                  "W·tracking/tracking₀ + (1 − W)·precision/precision₀, normalised by the starting design")
      ->check(CLI::IsMember({"tracking", "precision", "weighted"}));
  cmd->add_option("--precision", o->precision, "How the precision error is measured: rms (default) or max")
      ->check(CLI::IsMember({"rms", "max"}));
  cmd->add_option("--weight", o->weight, "W, the tracking weight of --objective weighted, in [0, 1] (default 0.5)");
  cmd->add_option("--vary", o->vary,
                  "Variables, comma-separated: gamma, alpha, crossover, integrator_ratio, derivative_ratio, "
                  "lowpass_ratio, phase_margin, and for a controller with a reset element reset_band (δ) and dwell (Δ, s) "
                  "of its reset law (default gamma,alpha,crossover for a Reset PID; crossover,phase_margin "
                  "for a PID). Varying phase_margin keeps γ \"auto\", solved for it");
  cmd->add_option("--bounds", o->bounds,
                  "NAME=LOW:HIGH for a varied variable, repeatable (crossover in Hz, phase_margin in degrees); "
                  "defaults: γ −0.9:0.9, α 0.3:2, f_c and ratios from half to twice the start, PM 30:70");
  cmd->add_option("--constraint", o->constraints,
                  "EXPR, repeatable: pm>=DEG, gm_db>=DB, peak_s_db<=DB, peak_s_inf_db<=DB, bandwidth_hz>=HZ, "
                  "tracking_rms_nm<=NM, precision_rms_nm<=NM (…_max_nm too), or no_divergence, base_linear_stable, "
                  "h_beta (default: pm>=40 and peak_s_db<=6)");
  cmd->add_option("--seed", o->seed, "Seed of the search's sample (default 1): the same seed gives the same result");
  cmd->add_option("--budget", o->budget, "Candidate evaluations, the start included (default 3000)");
  cmd->add_option("--pareto", o->pareto, "Also write the Pareto front of tracking RMS against precision RMS as CSV");
  cmd->add_option("-o,--output", o->output, "Where to write the tuned design (written atomically)")->required();
  cmd->add_flag("--json", o->json, "Print the resetlab.tune/1 JSON document (result and search) instead of a summary");
  cmd->callback([o, &action] {
    action = [o] {
      const Design design = designFromArgument(o->design);
      const TuningSettings settings = settingsFrom(*o, design);
      const AutotuneResult r = autotune(design, settings);
      if (r.found) {
        saveDesign(r.tuned, o->output);
        if (!o->pareto.empty()) writeFileAtomically(o->pareto, paretoCsv(r));
      }
      if (o->json) std::cout << autotuneJson(r);
      else printTuneSummary(r, r.found ? o->output : "", o->pareto, std::cout);
      if (!r.found) {
        std::cout.flush();
        throw DesignError("no candidate satisfied every constraint in " + std::to_string(r.evaluations.size()) +
                          " evaluations; at the best one " + describeCandidate(r, r.best) + ": " +
                          describeFailedConstraints(r.bestEvaluation()) + ". Nothing was written");
      }
      return kExitOk;
    };
  });
}

}  // namespace resetlab::app
