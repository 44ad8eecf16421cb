// SPDX-License-Identifier: GPL-3.0-or-later
// resetlab frf [DESIGN] --controller NAME --response KIND (--hz F,… | --range START:STOP:N)
//              [--order N] [--identified]
// CSV hz,re,im,mag_db,phase_deg (the phase unwrapped along the listed frequencies; --response
// plant needs no controller and prints the stage, delay included; plant_model the model the time
// domain runs, delay included), with
// peak_db,resets_per_period appended for --identified; for --response pseudo_sensitivity CSV
// hz,mag_db,sigma2,resets_per_period (DESIGN §6.1).
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "resetlab/harmonics/closed_loop_harmonics.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/simulation/identification.hpp"
#include "resetlab/reset/loop.hpp"
#include "resetlab/lti/loop_metrics.hpp"

namespace resetlab::app {

namespace {

double parseNumber(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw InputError(what + " must be a number, got '" + text + "'");
  return v;
}

std::vector<double> parseHzList(const std::string& list) {
  std::vector<double> hz;
  std::stringstream s(list);
  std::string item;
  while (std::getline(s, item, ',')) {
    const double f = parseNumber(item, "--hz entry");
    if (!(f > 0.0)) throw InputError("--hz entries must be > 0 Hz, got " + item);
    hz.push_back(f);
  }
  if (hz.empty()) throw InputError("--hz needs at least one frequency, e.g. --hz 10,150,1000");
  return hz;
}

std::vector<double> parseRange(const std::string& range) {
  std::vector<std::string> parts;
  std::stringstream s(range);
  std::string item;
  while (std::getline(s, item, ':')) parts.push_back(item);
  if (parts.size() != 3) throw InputError("--range must be START:STOP:N (Hz, Hz, count), got '" + range + "'");
  const double start = parseNumber(parts[0], "--range START"), stop = parseNumber(parts[1], "--range STOP");
  const double n = parseNumber(parts[2], "--range N");
  if (!(start > 0.0) || !(stop > start)) throw InputError("--range needs 0 < START < STOP, got '" + range + "'");
  if (n < 2 || n > 1e6 || n != std::floor(n)) throw InputError("--range N must be a whole number in [2, 1e6], got " + parts[2]);
  return logspace(start, stop, static_cast<int>(n));  // log-spaced, both ends included
}

// hz,re,im,mag_db,phase_deg for each frequency; `extra` appends columns to a row (its values
// begin with a comma).
void printResponse(const std::vector<double>& hz, const std::vector<Complex>& values,
                   const std::function<std::string(std::size_t)>& extra = {}) {
  const std::vector<double> phase = unwrappedPhase(values);
  for (std::size_t i = 0; i < hz.size(); ++i) {
    const Complex v = values[i];
    const std::string more = extra ? extra(i) : std::string();
    if (!std::isfinite(v.real()) || !std::isfinite(v.imag())) {
      std::printf("%.10g,,,,%s\n", hz[i], more.c_str());  // no value (e.g. a diverged identification point)
      continue;
    }
    const double mag = std::abs(v);
    if (mag == 0.0) {
      std::printf("%.10g,0,0,,%s\n", hz[i], more.c_str());  // even harmonics: exactly zero, no dB or phase
      continue;
    }
    std::printf("%.10g,%.10g,%.10g,%.10g,%.10g%s\n", hz[i], v.real(), v.imag(), toDb(mag), radToDeg(phase[i]),
                more.c_str());
  }
}

// ,peak_db,resets_per_period of an identified point (empty fields where it diverged).
std::string identifiedColumns(const IdentificationResult& id, std::size_t i) {
  if (id.resetsPerPeriod[i] < 0 || !std::isfinite(id.peak[i])) return ",,";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, ",%.10g,%d", toDb(id.peak[i]), id.resetsPerPeriod[i]);
  return buffer;
}

void printPseudoSensitivity(const std::vector<double>& hz, const ClosedLoopHarmonics& h) {
  std::printf("hz,mag_db,sigma2,resets_per_period\n");
  for (std::size_t i = 0; i < hz.size(); ++i)
    std::printf("%.10g,%.10g,%.10g,%d\n", hz[i], toDb(h.pseudoSensitivity[i]), h.sigma2[i],
                h.predictedResetsPerPeriod[i]);
}

}  // namespace

void addFrfCommand(CLI::App& app, Action& action) {
  struct Options {
    std::string design, controller, response = "loop", hz, range;
    int order = 0;  // 0: 1 for the SIDF responses, kHarmonicOrder for the pseudo-sensitivity
    bool identified = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "frf", "Print a frequency response as CSV hz,re,im,mag_db,phase_deg (describing function, a higher-order "
             "SIDF, or the simulated closed-loop identification), or the pseudo-sensitivity of the closed-loop "
             "harmonics as hz,mag_db,sigma2,resets_per_period");
  cmd->add_option("design", o->design, "Design file (default: the built-in paper design)");
  cmd->add_option("--controller", o->controller, "Controller name, e.g. pid, reset_a, reset_b (not for the plant)");
  cmd->add_option("--response", o->response,
                  "controller | loop | sensitivity | complementary | pseudo_sensitivity | plant (the stage, its delay "
                  "included: reads back as a measured FRF) | plant_model (the model the time domain runs, its delay "
                  "included: for a measured stage its full-order fit)")
      ->check(CLI::IsMember(
          {"controller", "loop", "sensitivity", "complementary", "pseudo_sensitivity", "plant", "plant_model"}))
      ->capture_default_str();
  auto* hzOption = cmd->add_option("--hz", o->hz, "Comma-separated frequencies in Hz, e.g. 10,150,1000");
  auto* rangeOption = cmd->add_option("--range", o->range, "START:STOP:N — N log-spaced frequencies in Hz, ends included");
  hzOption->excludes(rangeOption);
  rangeOption->excludes(hzOption);
  cmd->add_option("--order", o->order, "SIDF order n (1 = describing function; odd n ≥ 3 higher harmonics; "
                                       "controller and loop responses only); for pseudo_sensitivity the highest "
                                       "odd harmonic N (default 15)")
      ->check(CLI::Range(1, 99));
  cmd->add_flag("--identified", o->identified,
                "Simulate the closed-loop identification (sine at the sensor) instead of the describing function; "
                "appends the peak |y + n|/a (dB) and the resets counted per period");
  cmd->callback([o, &action] {
    action = [o] {
      if (o->hz.empty() && o->range.empty()) throw InputError("frf needs --hz F1,F2,… or --range START:STOP:N");
      const std::vector<double> hz = o->hz.empty() ? parseRange(o->range) : parseHzList(o->hz);
      if (o->response == "plant") {
        if (o->identified || o->order)
          throw InputError("--response plant prints the stage as the design gives it; drop --identified and --order");
        const std::shared_ptr<const StudyResult> study = runStudy(designFromArgument(o->design));
        std::vector<Complex> values(hz.size());
        for (std::size_t i = 0; i < hz.size(); ++i) values[i] = study->plant.at(hzToRadPerSec(hz[i]));
        std::printf("hz,re,im,mag_db,phase_deg\n");
        printResponse(hz, values);
        return kExitOk;
      }
      if (o->response == "plant_model") {
        if (o->identified || o->order)
          throw InputError("--response plant_model prints the time domain's stage model; drop --identified and --order");
        const std::shared_ptr<const StudyResult> study = runStudy(designFromArgument(o->design));
        if (!study->simulated) throw DesignError(study->stageError.value_or("the stage has no time-domain model"));
        std::vector<Complex> values(hz.size());
        for (std::size_t i = 0; i < hz.size(); ++i) values[i] = study->simulated->at(hzToRadPerSec(hz[i]));
        std::printf("hz,re,im,mag_db,phase_deg\n");
        printResponse(hz, values);
        return kExitOk;
      }
      if (o->controller.empty()) throw InputError("frf --response " + o->response + " needs --controller NAME");
      const bool pseudo = o->response == "pseudo_sensitivity";
      if (pseudo && o->identified)
        throw InputError("--identified measures the sampled loop; the pseudo-sensitivity is the harmonics' prediction: "
                         "ask for one of them");
      StudyRequest request;
      request.only = {o->controller};
      if (pseudo) {
        request.harmonics = true;
        request.harmonicOrder = o->order ? o->order : kHarmonicOrder;
        request.harmonicsHz = hz;
        const std::shared_ptr<const StudyResult> study = runStudy(designFromArgument(o->design), request);
        const ControllerResult& c = computedController(*study, o->controller);
        if (!c.harmonics)
          throw InputError(o->controller + " is linear: it has no higher harmonics, so no pseudo-sensitivity (ask for "
                                           "--response sensitivity)");
        printPseudoSensitivity(hz, *c.harmonics);
        return kExitOk;
      }
      const int order = o->order ? o->order : 1;
      const ResponseKind kind = parseResponseKind(o->response);
      if (o->identified && order != 1) throw InputError("--identified measures the first harmonic only; drop --order");
      if (order != 1 && (kind == ResponseKind::Sensitivity || kind == ResponseKind::Complementary))
        throw InputError("--order applies to the controller and loop responses only");
      if (o->identified) {
        request.identification = true;
        request.identificationHz = hz;
      }
      const std::shared_ptr<const StudyResult> study = runStudy(designFromArgument(o->design), request);
      const ControllerResult& c = computedController(*study, o->controller);
      if (o->identified) {
        if (!c.identification) throw DesignError(c.identificationError.value_or(o->controller + ": not identified"));
        std::printf("hz,re,im,mag_db,phase_deg,peak_db,resets_per_period\n");
        const IdentificationResult& id = *c.identification;
        printResponse(hz, identifiedResponse(id, kind, plantResponse(*study->simulated)),
                      [&id](std::size_t i) { return identifiedColumns(id, i); });
        return kExitOk;
      }
      std::vector<Complex> values(hz.size());
      for (std::size_t i = 0; i < hz.size(); ++i)
        values[i] = response(kind, c.controller, study->plant, hzToRadPerSec(hz[i]), order);
      std::printf("hz,re,im,mag_db,phase_deg\n");
      printResponse(hz, values);
      return kExitOk;
    };
  });
}

}  // namespace resetlab::app
