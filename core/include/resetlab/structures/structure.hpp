// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file structure.hpp
/// A controller structure, described once: its design-file name and label, its description and
/// equation, its parameters (parameters.hpp), how it is read from and written to a design file,
/// validated, tuned into the chain e → C_pre → [R ∥ C_par] → C_pos → u (controller.hpp), and what
/// its blocks are called in a block diagram. Each structure is one file in
/// core/src/structures/kinds/ and registers itself there (structure_registry.hpp); every front
/// end — the design reader and writer, validation, the study's tuning step, `analyze --json`, the
/// export, the report, the block diagram, the window's structure choice, controls and edits —
/// loops over the registered structures and never names one.
#include <functional>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "resetlab/plant/plant_response.hpp"
#include "resetlab/reset/controller.hpp"
#include "resetlab/structures/controller_spec.hpp"

namespace resetlab {

namespace detail {
class ObjectReader;  // base/json_object_reader.hpp: one JSON object of a design file
}

/// Who a structure is, for lists, titles and documentation.
struct StructureInfo {
  std::string kind;     ///< the design file's name: "reset_pid"
  std::string name;     ///< "Reset PID"
  std::string source;   ///< where it comes from: "the paper, eq. rpid1", "Saikumar et al. 2019"
  std::string summary;  ///< a sentence with its equation
  int order = 0;        ///< position in every list of structures (smaller first)
  bool hasResetElement = true;  ///< false: a linear controller (no R, no shaping filter)
  /// false: R never fires (a HIGS, whose output is continuous): no shaping filter, no reset law.
  bool hasTrigger = true;
  /// R fires on a trigger, so the spec's shaping filter and reset law apply.
  bool triggered() const { return hasResetElement && hasTrigger; }
  bool choosable = true;        ///< the window can switch a controller to it and add one
  std::string nameStem;         ///< the name the window suggests for a new one ("reset"); empty: kind
  std::string gainName = "Kp";  ///< what the gain its tuning sets is called
  /// The tuner's variables when none are named (tuning names of its descriptors).
  std::vector<std::string> defaultTuningVariables{"crossover", "phase_margin"};
  /// Whether the design landscape over (γ, α) applies (design_landscape.hpp).
  bool hasLandscape = false;
};

/// A named value the tuning found: what `analyze --json` lists under `parameters`, the report
/// under the structure, and the export header among the gains. Frequencies in Hz.
struct TunedValue {
  std::string key;    ///< the JSON key under "parameters"; a dot nests ("cglp.reset_corner_hz")
  std::string label;  ///< "f_i", "CgLp f_r", "α"
  std::string unit;   ///< "Hz" or ""
  double value = 0.0;
  std::string text;   ///< instead of a number: a choice ("before")
  bool operator==(const TunedValue&) const = default;
};

/// What each block of the chain is in the structure (empty: the diagram's generic caption).
struct ChainLabels {
  std::string pre, reset, parallel, post;
  bool operator==(const ChainLabels&) const = default;
};

/// The block that supplies the structure's phase lead (the paper's Fig. 6): a block with the reset
/// element (its DF, its A_ρ = I twin and its third harmonic are drawn) or a linear lead.
struct ControllerLead {
  std::optional<Controller> reset;
  std::optional<TransferFunction> linear;
  bool operator==(const ControllerLead&) const = default;
};

/// What a tuning rule may read besides the controller's own spec.
struct TuningContext {
  const PlantResponse& plant;
  double highFrequencyProbe = 0.0;  ///< rad/s (the design's probes.high_hz)
  /// Another controller of the design, already tuned (null if it could not be).
  std::function<const Controller*(const std::string& name)> tuned;
};

/// A structure's tuning result.
struct TunedController {
  Controller controller;        ///< the chain, its gain included
  double kp = 0.0;              ///< the gain the rule set (for kind reset: the factor on C_pos)
  std::optional<double> gamma;  ///< γ where the structure has one
  std::vector<TunedValue> values;
  ChainLabels labels;
  ControllerLead lead;
  std::string gainRule;         ///< how the gain was set: "|L_DF(jω_c)| = 1", "fixed", …
  /// The values the rule solved for the spec's "auto" parameters, by key (γ of a Reset PID).
  std::map<std::string, double> solved;
};

/// Finds another controller of the design by name (null if there is none).
using ControllerLookup = std::function<const ControllerSpec*(const std::string& name)>;

class Structure {
public:
  virtual ~Structure() = default;

  virtual const StructureInfo& info() const = 0;
  /// Its parameters in the order the design file, the window and the report list them; the loop
  /// targets (crossover_hz, phase_margin_deg) first.
  virtual const std::vector<ParameterDescriptor>& parameters() const = 0;

  /// The descriptor of `key`, or null.
  const ParameterDescriptor* parameter(const std::string& key) const;
  /// The descriptor whose tuner name is `name`, or null.
  const ParameterDescriptor* tuningVariable(const std::string& name) const;
  /// A spec of this structure with every default.
  ControllerSpec defaults(const std::string& name, const std::string& label) const;
  /// `spec` as this structure: the parameters both have keep their values (where this structure
  /// accepts them), the others take their defaults.
  ControllerSpec convert(const ControllerSpec& spec) const;

  /// Reads the structure's keys of a design-file entry (name, label, kind and shaping_filter are
  /// read by the caller). Default: each descriptor by its type; absent keys take their defaults.
  virtual void read(detail::ObjectReader& reader, ControllerSpec& spec) const;
  /// Writes them, in the descriptors' order. Default: each descriptor by its type.
  virtual void write(const ControllerSpec& spec, nlohmann::ordered_json& entry) const;
  /// Checks values and cross references, naming `key` (the entry's path, "controllers[1]") and the
  /// parameter in an InputError. Default: each descriptor's type and range.
  virtual void validate(const ControllerSpec& spec, const std::string& key, const ControllerLookup& find) const;
  /// The controller whose tuning this one's needs (it is tuned first), or empty.
  virtual std::string reference(const ControllerSpec& spec) const;
  /// The tuning rule (DESIGN §3.5, §3.13): the chain with its gain for |L_DF(jω_c)| = 1 (or the
  /// structure's own gain rule), the spec's shaping filter in R's trigger. Throws DesignError when
  /// the targets cannot be met.
  TunedController tune(const ControllerSpec& spec, const TuningContext& context) const;
  /// After the window set `key` of `spec`: make the spec consistent (a rule that needs a reference
  /// gets one from `design`). Throws InputError when it cannot. Default: nothing.
  virtual void edited(ControllerSpec& spec, const std::string& key, const std::vector<ControllerSpec>& design) const;

protected:
  /// The rule itself, for tune(), which then puts the spec's shaping filter into the trigger.
  virtual TunedController tuneChain(const ControllerSpec& spec, const TuningContext& context) const = 0;
  /// Reads one parameter by its descriptor's type (its default when the key is absent).
  void readParameter(detail::ObjectReader& reader, ControllerSpec& spec, const ParameterDescriptor& d) const;
};

}  // namespace resetlab
