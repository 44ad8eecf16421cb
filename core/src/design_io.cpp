// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/design_io.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <unistd.h>

#include "design_tuning_io.hpp"
#include "json_object_reader.hpp"
#include "paper_design_json.hpp"
#include "resetlab/errors.hpp"

namespace resetlab {

using nlohmann::json;
using detail::ObjectReader;
using detail::typeName;

namespace {

ControllerSpec readController(ObjectReader& r) {
  ControllerSpec c;
  c.name = r.requiredString("name");
  c.label = r.string("label", c.name);
  const std::string kind = r.choice("kind", "", {"pid", "reset_pid"});
  c.kind = kind == "pid" ? ControllerKind::Pid : ControllerKind::ResetPid;
  c.crossoverHz = r.number("crossover_hz", c.crossoverHz);
  c.phaseMarginDeg = r.number("phase_margin_deg", c.phaseMarginDeg);
  c.ratios.integrator = r.number("integrator_ratio", c.ratios.integrator);
  c.ratios.lowPass = r.number("lowpass_ratio", c.ratios.lowPass);
  if (c.kind == ControllerKind::ResetPid) {
    c.ratios.derivative = r.number("derivative_ratio", c.ratios.derivative);
    c.alpha = r.number("alpha", c.alpha);
    if (r.has("gamma")) {
      const json& g = r.raw("gamma");
      if (g.is_string() && g.get<std::string>() == "auto") {
        c.gamma.reset();
      } else if (g.is_number()) {
        c.gamma = g.get<double>();
      } else {
        r.error(r.key("gamma"), "a number in (-1, 1] or \"auto\"", g.dump());
      }
    }
    const std::string rule = r.choice("gain_rule", "crossover", {"crossover", "match_pid_hf"});
    c.gainRule = rule == "crossover" ? GainRule::Crossover : GainRule::MatchHighFrequencyGain;
    c.reference = r.string("reference", c.gainRule == GainRule::MatchHighFrequencyGain ? "pid" : "");
  }
  r.finish();
  return c;
}

}  // namespace

Design parseDesign(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // syntax errors, and numbers beyond double's range
    throw InputError(source + ": not valid JSON (" + e.what() + ")");
  }
  Design d;
  ObjectReader root(j, "", source);
  const std::string schema = root.string("schema", "");
  if (schema != kDesignSchema)
    root.error("schema", std::string("\"") + kDesignSchema + "\"", schema.empty() ? "nothing" : "\"" + schema + "\"");
  d.name = root.string("name", "Untitled design");
  {
    ObjectReader p = root.child("plant");
    p.choice("kind", "mass_spring_damper", {"mass_spring_damper"});
    p.string("note", "");
    d.plant.mass = p.number("mass_kg", d.plant.mass);
    d.plant.damping = p.number("damping_ns_per_m", d.plant.damping);
    d.plant.stiffness = p.number("stiffness_n_per_m", d.plant.stiffness);
    p.finish();
  }
  d.samplingHz = root.number("sampling_hz", d.samplingHz);
  if (root.has("controllers")) {
    const json& list = root.raw("controllers");
    if (!list.is_array()) root.error("controllers", "an array of controllers", typeName(list));
    for (std::size_t i = 0; i < list.size(); ++i) {
      ObjectReader c(list[i], "controllers[" + std::to_string(i) + "]", source);
      d.controllers.push_back(readController(c));
    }
  } else {
    d.controllers = paperDesign().controllers;
  }
  {
    ObjectReader s = root.child("scenario");
    {
      ObjectReader t = s.child("trajectory");
      TrajectorySpec& tr = d.scenario.trajectory;
      tr.amplitude = t.number("amplitude_nm", tr.amplitude * 1e9) * 1e-9;
      tr.moves = static_cast<int>(std::clamp<long long>(t.integer("moves", tr.moves), -1, 1000000));
      tr.maxVelocity = t.number("max_velocity", tr.maxVelocity);
      tr.maxAcceleration = t.number("max_acceleration", tr.maxAcceleration);
      tr.maxJerk = t.number("max_jerk", tr.maxJerk);
      tr.maxSnap = t.number("max_snap", tr.maxSnap);
      tr.settle = t.number("settle_s", tr.settle);
      t.finish();
    }
    {
      ObjectReader f = s.child("feedforward");
      const std::string kind = f.choice("kind", "acceleration", {"none", "acceleration", "inverse"});
      d.scenario.feedforward.kind = kind == "none" ? FeedforwardKind::None
                                    : kind == "acceleration" ? FeedforwardKind::Acceleration
                                                             : FeedforwardKind::Inverse;
      d.scenario.feedforward.mismatch = f.number("mismatch", d.scenario.feedforward.mismatch);
      f.finish();
    }
    {
      ObjectReader n = s.child("noise");
      NoiseSpec& ns = d.scenario.noise;
      ns.amplitude = n.number("amplitude_nm", ns.amplitude * 1e9) * 1e-9;
      const long long seed = n.integer("seed", static_cast<long long>(ns.seed));
      if (seed < 0) n.error(n.key("seed"), ">= 0", std::to_string(seed));
      ns.seed = static_cast<std::uint64_t>(seed);
      ns.duration = n.number("duration_s", ns.duration);
      ns.window = n.number("window_s", ns.window);
      n.finish();
    }
    {
      ObjectReader i = s.child("identification");
      IdentificationSpec& id = d.scenario.identification;
      id.startHz = i.number("start_hz", id.startHz);
      id.stopHz = i.number("stop_hz", id.stopHz);
      id.points = static_cast<int>(std::clamp<long long>(i.integer("points", id.points), -1, 1000000));
      id.amplitude = i.number("amplitude_nm", id.amplitude * 1e9) * 1e-9;
      id.settleTime = i.number("settle_s", id.settleTime);
      id.settlePeriods = static_cast<int>(std::clamp<long long>(i.integer("settle_periods", id.settlePeriods), -1, 1000000));
      id.measurePeriods = static_cast<int>(std::clamp<long long>(i.integer("measure_periods", id.measurePeriods), -1, 1000000));
      i.finish();
    }
    s.finish();
  }
  {
    ObjectReader p = root.child("probes");
    d.probes.lowHz = p.number("low_hz", d.probes.lowHz);
    d.probes.highHz = p.number("high_hz", d.probes.highHz);
    p.finish();
  }
  if (root.has("tuning")) {
    ObjectReader t = root.child("tuning");
    d.tuning = detail::readTuning(t);
  }
  root.finish();
  try {
    validate(d);
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
  return d;
}

DesignSource readDesignFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open the design file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path.string() + ": error while reading the design file");
  DesignSource source;
  source.text = text.str();
  source.design = parseDesign(source.text, path.string());
  source.origin = path.string();
  return source;
}

Design loadDesign(const std::filesystem::path& path) { return readDesignFile(path).design; }

const char* paperDesignJson() { return detail::kPaperDesignJson; }

Design paperDesign() { return parseDesign(paperDesignJson(), "built-in paper design"); }

DesignSource paperDesignSource() { return {paperDesign(), paperDesignJson(), "built-in paper design"}; }

namespace {

// Metres → nanometres for the file, without the binary round-off of the product showing
// (400e-9 · 1e9 = 400.00000000000006): 15 significant digits.
double nanometres(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", metres * 1e9);
  return std::strtod(buf, nullptr);
}

}  // namespace

std::string serializeDesign(const Design& d) {
  using ordered = nlohmann::ordered_json;
  ordered j = ordered::object();
  j["schema"] = kDesignSchema;
  j["name"] = d.name;
  j["plant"] = {{"kind", "mass_spring_damper"},
                {"mass_kg", d.plant.mass},
                {"damping_ns_per_m", d.plant.damping},
                {"stiffness_n_per_m", d.plant.stiffness}};
  j["sampling_hz"] = d.samplingHz;
  ordered list = ordered::array();
  for (const ControllerSpec& c : d.controllers) {
    ordered o = {{"name", c.name},
              {"label", c.label},
              {"kind", c.kind == ControllerKind::Pid ? "pid" : "reset_pid"},
              {"crossover_hz", c.crossoverHz},
              {"phase_margin_deg", c.phaseMarginDeg},
              {"integrator_ratio", c.ratios.integrator},
              {"lowpass_ratio", c.ratios.lowPass}};
    if (c.kind == ControllerKind::ResetPid) {
      o["derivative_ratio"] = c.ratios.derivative;
      o["alpha"] = c.alpha;
      o["gamma"] = c.gamma ? ordered(*c.gamma) : ordered("auto");
      o["gain_rule"] = c.gainRule == GainRule::Crossover ? "crossover" : "match_pid_hf";
      if (c.gainRule == GainRule::MatchHighFrequencyGain) o["reference"] = c.reference;
    }
    list.push_back(o);
  }
  j["controllers"] = list;
  const ScenarioSpec& s = d.scenario;
  j["scenario"] = {
      {"trajectory",
       {{"amplitude_nm", nanometres(s.trajectory.amplitude)},
        {"moves", s.trajectory.moves},
        {"max_velocity", s.trajectory.maxVelocity},
        {"max_acceleration", s.trajectory.maxAcceleration},
        {"max_jerk", s.trajectory.maxJerk},
        {"max_snap", s.trajectory.maxSnap},
        {"settle_s", s.trajectory.settle}}},
      {"feedforward", {{"kind", toString(s.feedforward.kind)}, {"mismatch", s.feedforward.mismatch}}},
      {"noise",
       {{"amplitude_nm", nanometres(s.noise.amplitude)},
        {"seed", s.noise.seed},
        {"duration_s", s.noise.duration},
        {"window_s", s.noise.window}}},
      {"identification",
       {{"start_hz", s.identification.startHz},
        {"stop_hz", s.identification.stopHz},
        {"points", s.identification.points},
        {"amplitude_nm", nanometres(s.identification.amplitude)},
        {"settle_s", s.identification.settleTime},
        {"settle_periods", s.identification.settlePeriods},
        {"measure_periods", s.identification.measurePeriods}}}};
  j["probes"] = {{"low_hz", d.probes.lowHz}, {"high_hz", d.probes.highHz}};
  if (d.tuning) j["tuning"] = detail::tuningJson(*d.tuning);
  return j.dump(2) + "\n";
}

void writeFileAtomically(const std::filesystem::path& path, const std::string& contents) {
  namespace fs = std::filesystem;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::random_device rd;
  const fs::path tmp = dir / ("." + path.filename().string() + ".tmp-" + std::to_string(rd()));
  auto cleanupAndThrow = [&](const std::string& what) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw InputError(path.string() + ": " + what + "; the previous file is unchanged");
  };
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw InputError(path.string() + ": cannot create a file in " + dir.string() + "; nothing was written");
  const bool written = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size();
  const bool flushed = std::fflush(f) == 0 && ::fsync(fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!written || !flushed || !closed) cleanupAndThrow("writing failed (disk full?)");
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) cleanupAndThrow("cannot replace the file (" + ec.message() + ")");
}

void saveDesign(const Design& design, const std::filesystem::path& path) {
  validate(design);
  writeFileAtomically(path, serializeDesign(design));
}

}  // namespace resetlab
