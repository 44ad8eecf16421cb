// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/design/design_io.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "design_controllers_io.hpp"
#include "design_tuning_io.hpp"
#include "base/json_object_reader.hpp"
#include "paper_design_json.hpp"
#include "resetlab/plant/vector_fit.hpp"
#include "structures/blocks.hpp"
#include "resetlab/base/errors.hpp"

namespace resetlab {

using nlohmann::json;
using detail::ObjectReader;
using detail::typeName;

namespace {

/// A measured stage's time-domain model (DESIGN §3.17): plant.model_order (1–30, "auto" or
/// "mass_spring_damper"), plant.model_error_db, or plant.model, a transfer function or state space
/// of its own (with an optional delay_s).
void readTimeDomainModel(ObjectReader& p, PlantSpec& plant) {
  plant.modelErrorDb = p.number("model_error_db", plant.modelErrorDb);
  if (p.has("model")) {
    if (p.has("model_order")) p.error(p.key("model_order"), "left out when plant.model gives the model", "both");
    nlohmann::json block = p.raw("model");
    if (!block.is_object()) p.error(p.key("model"), "a transfer function {\"num\", \"den\"} or a state space {\"A\", \"B\", \"C\"}", typeName(block));
    if (block.contains("delay_s")) {
      const json& d = block["delay_s"];
      if (!d.is_number()) p.error(p.key("model.delay_s"), "a number", typeName(d));
      plant.givenModelDelay = d.get<double>();
      block.erase("delay_s");
    }
    plant.givenModel = std::make_shared<const LinearBlock>(detail::readBlock(block, p.key("model"), p.source()));
    plant.timeDomainModel = TimeDomainModel::Given;
    return;
  }
  if (!p.has("model_order")) return;
  const json& order = p.raw("model_order");
  if (order.is_string() && order.get<std::string>() == "auto") return;
  if (order.is_string() && order.get<std::string>() == "mass_spring_damper") {
    plant.timeDomainModel = TimeDomainModel::MassSpringDamper;
    return;
  }
  if (!order.is_number_integer() || order.get<long long>() < 1 || order.get<long long>() > kMaxModelOrder)
    p.error(p.key("model_order"), "\"auto\", \"mass_spring_damper\" or an integer from 1 to " + std::to_string(kMaxModelOrder),
            order.dump());
  plant.modelOrder = static_cast<int>(order.get<long long>());
}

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
    readTimeDomainModel(p, plant);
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
      d.controllers.push_back(detail::readController(c));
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
    d.scenario.settleBand = s.number("settle_band_nm", d.scenario.settleBand * 1e9) * 1e-9;
    Rig& rig = d.scenario.rig;
    if (s.has("sensor")) {
      ObjectReader x = s.child("sensor");
      rig.sensorResolution = x.number("resolution_m", rig.sensorResolution);
      x.finish();
    }
    if (s.has("actuator")) {
      ObjectReader a = s.child("actuator");
      rig.forceLimit = a.number("force_limit_n", rig.forceLimit);
      rig.dacBits = static_cast<int>(std::clamp<long long>(a.integer("dac_bits", rig.dacBits), -1, 1000000));
      a.finish();
    }
    rig.computationDelay = static_cast<int>(
        std::clamp<long long>(s.integer("computation_delay_samples", rig.computationDelay), -1, 1000000));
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
    if (d.plant.timeDomainModel == TimeDomainModel::Given && d.plant.givenModel) {
      ordered model = detail::blockJson(*d.plant.givenModel);
      if (d.plant.givenModelDelay != 0.0) model["delay_s"] = d.plant.givenModelDelay;
      plant["model"] = model;
    } else if (d.plant.timeDomainModel == TimeDomainModel::MassSpringDamper) {
      plant["model_order"] = "mass_spring_damper";
    } else if (d.plant.modelOrder) {
      plant["model_order"] = *d.plant.modelOrder;
    }
    if (d.plant.modelErrorDb != PlantSpec{}.modelErrorDb) plant["model_error_db"] = d.plant.modelErrorDb;
  }
  if (!d.plant.frfFile.empty()) plant["file"] = fileReference(d.plant.frfFile, relativeTo);
  plant["delay_s"] = d.plant.delay;
  j["plant"] = plant;
  j["sampling_hz"] = d.samplingHz;
  ordered list = ordered::array();
  for (const ControllerSpec& c : d.controllers) list.push_back(detail::controllerJson(c));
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
        {"measure_periods", s.identification.measurePeriods}}},
      {"settle_band_nm", nanometres(s.settleBand)}};
  // The rig's keys only when set, so that a design without them saves as it did.
  if (s.rig.sensorResolution != 0.0) j["scenario"]["sensor"] = {{"resolution_m", s.rig.sensorResolution}};
  if (s.rig.forceLimit != 0.0 || s.rig.dacBits != 0)
    j["scenario"]["actuator"] = {{"force_limit_n", s.rig.forceLimit}, {"dac_bits", s.rig.dacBits}};
  if (s.rig.computationDelay != 0) j["scenario"]["computation_delay_samples"] = s.rig.computationDelay;
  j["probes"] = {{"low_hz", d.probes.lowHz}, {"high_hz", d.probes.highHz}};
  if (d.tuning) j["tuning"] = detail::tuningJson(*d.tuning);
  return j.dump(2) + "\n";
}

void saveDesign(const Design& design, const std::filesystem::path& path) {
  validate(design);
  writeFileAtomically(path, serializeDesign(design, path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path()));
}

}  // namespace resetlab
