// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/design_io.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "paper_design_json.hpp"
#include "resetlab/errors.hpp"

namespace resetlab {

using nlohmann::json;

namespace {

const char* typeName(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

/// Reads one JSON object, remembering its key path for messages and which keys were used.
class ObjectReader {
public:
  ObjectReader(const json& j, std::string path, std::string source) : j_(j), path_(std::move(path)), source_(std::move(source)) {
    if (!j_.is_object()) error(path_.empty() ? "the design" : path_, "an object", typeName(j_));
  }

  [[noreturn]] void error(const std::string& key, const std::string& expected, const std::string& got) const {
    throw InputError(source_ + ": " + key + " must be " + expected + ", got " + got);
  }

  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }

  bool has(const std::string& k) const { return j_.contains(k); }

  const json& raw(const std::string& k) {
    used_.insert(k);
    return j_.at(k);
  }

  double number(const std::string& k, double fallback) {
    if (!has(k)) return fallback;
    const json& v = raw(k);
    if (!v.is_number()) error(key(k), "a number", typeName(v));
    return v.get<double>();
  }

  long long integer(const std::string& k, long long fallback) {
    if (!has(k)) return fallback;
    const json& v = raw(k);
    if (!v.is_number_integer() && !v.is_number_unsigned()) {
      if (v.is_number()) error(key(k), "a whole number", v.dump());
      error(key(k), "a whole number", typeName(v));
    }
    if (v.is_number_unsigned() && v.get<unsigned long long>() > 9007199254740991ULL) error(key(k), "<= 2^53", v.dump());
    return v.get<long long>();
  }

  bool boolean(const std::string& k, bool fallback) {
    if (!has(k)) return fallback;
    const json& v = raw(k);
    if (!v.is_boolean()) error(key(k), "true or false", typeName(v));
    return v.get<bool>();
  }

  std::string string(const std::string& k, const std::string& fallback) {
    if (!has(k)) return fallback;
    const json& v = raw(k);
    if (!v.is_string()) error(key(k), "a string", typeName(v));
    return v.get<std::string>();
  }

  std::string requiredString(const std::string& k) {
    if (!has(k)) error(key(k), "present", "nothing");
    return string(k, "");
  }

  std::string choice(const std::string& k, const std::string& fallback, std::initializer_list<const char*> options) {
    const std::string v = string(k, fallback);
    std::string list;
    for (const char* o : options) {
      if (v == o) return v;
      list += (list.empty() ? "" : ", ") + std::string("\"") + o + "\"";
    }
    error(key(k), "one of " + list, "\"" + v + "\"");
  }

  ObjectReader child(const std::string& k) {
    static const json empty = json::object();
    return ObjectReader(has(k) ? raw(k) : empty, key(k), source_);
  }

  /// Every key present must have been read; an unknown key is an error naming it.
  void finish() const {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (!used_.count(it.key()))
        throw InputError(source_ + ": unknown key " + key(it.key()) + " (check its spelling against resetlab.design/1)");
    }
  }

  const std::string& source() const { return source_; }

private:
  const json& j_;
  std::string path_;
  std::string source_;
  std::set<std::string> used_;
};

/// The plant object (DESIGN §6.3). A measured FRF's file is read here, relative to `baseDir`.
PlantSpec readPlant(ObjectReader& p, const std::filesystem::path& baseDir) {
  PlantSpec plant;
  const std::string kind = p.choice("kind", "mass_spring_damper", {"mass_spring_damper", "frf"});
  plant.kind = kind == "frf" ? PlantKind::MeasuredFrf : PlantKind::MassSpringDamper;
  p.string("note", "");
  if (plant.kind == PlantKind::MassSpringDamper) {
    plant.model.mass = p.number("mass_kg", plant.model.mass);
    plant.model.damping = p.number("damping_ns_per_m", plant.model.damping);
    plant.model.stiffness = p.number("stiffness_n_per_m", plant.model.stiffness);
  } else {
    plant.fitDelay = p.boolean("fit_delay", plant.fitDelay);
  }
  plant.delay = p.number("delay_s", plant.delay);
  // A model may name the data it was fitted to (kept so that the window can switch back to them).
  const std::string file = plant.kind == PlantKind::MeasuredFrf ? p.requiredString("file") : p.string("file", "");
  if (!file.empty()) {
    std::filesystem::path path(file);
    if (path.is_relative() && !baseDir.empty()) path = baseDir / path;
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
    if (!ec) path = absolute;
    path = path.lexically_normal();
    try {
      plant.frf = std::make_shared<const MeasuredFrf>(loadFrfCsv(path));
    } catch (const InputError& e) {
      p.error(p.key("file"), "a readable measured FRF (CSV hz,re,im or hz,mag_db,phase_deg)", e.what());
    }
    plant.frfFile = path.string();
  }
  p.finish();
  return plant;
}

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

Design parseDesign(const std::string& text, const std::string& source, const std::filesystem::path& baseDir) {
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
    d.plant = readPlant(p, baseDir);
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
  root.finish();
  try {
    validate(d);
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
  return d;
}

DesignSource readDesignFile(const std::filesystem::path& path) {
  DesignSource source;
  source.text = readTextFile(path, "the design file");
  source.design = parseDesign(source.text, path.string(), path.parent_path());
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

/// `file` as the design file names it: relative to the design's directory when it has one.
std::string fileReference(const std::filesystem::path& file, const std::filesystem::path& relativeTo) {
  if (relativeTo.empty()) return file.generic_string();
  std::error_code ec;
  const std::filesystem::path base = std::filesystem::absolute(relativeTo, ec);
  if (ec) return file.generic_string();
  const std::filesystem::path absolute = std::filesystem::absolute(file, ec);
  if (ec) return file.generic_string();
  const std::filesystem::path relative = absolute.lexically_normal().lexically_relative(base.lexically_normal());
  return relative.empty() ? file.generic_string() : relative.generic_string();
}

}  // namespace

std::string serializeDesign(const Design& d, const std::filesystem::path& relativeTo) {
  using ordered = nlohmann::ordered_json;
  ordered j = ordered::object();
  j["schema"] = kDesignSchema;
  j["name"] = d.name;
  ordered plant = {{"kind", toString(d.plant.kind)}};
  if (d.plant.kind == PlantKind::MassSpringDamper) {
    plant["mass_kg"] = d.plant.model.mass;
    plant["damping_ns_per_m"] = d.plant.model.damping;
    plant["stiffness_n_per_m"] = d.plant.model.stiffness;
  } else {
    plant["fit_delay"] = d.plant.fitDelay;
  }
  if (!d.plant.frfFile.empty()) plant["file"] = fileReference(d.plant.frfFile, relativeTo);
  plant["delay_s"] = d.plant.delay;
  j["plant"] = plant;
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
  return j.dump(2) + "\n";
}

void saveDesign(const Design& design, const std::filesystem::path& path) {
  validate(design);
  writeFileAtomically(path, serializeDesign(design, path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path()));
}

}  // namespace resetlab
