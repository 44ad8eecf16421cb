// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file controller_spec.hpp
/// One controller of a design, as its design-file entry states it: a name, the structure it is
/// built as (`kind`, a registered structure: structure_registry.hpp), the loop targets every
/// structure's tuning rule meets, the shaping filter of its reset trigger, and the structure's own
/// parameters by key (their descriptors say what each is). Frequencies in Hz, angles in degrees.
#include <optional>
#include <string>

#include "resetlab/lti/transfer_function.hpp"
#include "resetlab/reset/reset_law.hpp"
#include "resetlab/structures/parameters.hpp"

namespace resetlab {

struct ControllerSpec {
  std::string name;             ///< identifier used on the command line ("pid", "reset_a")
  std::string label;            ///< shown in plots and reports ("Reset PID A")
  std::string kind = "pid";     ///< the structure's name in the design file ("reset_pid")
  double crossoverHz = 150.0;   ///< f_c: every structure's Kp makes |L_DF(j2πf_c)| = 1
  double phaseMarginDeg = 45.0; ///< the target phase margin of its tuning rule
  /// C_s in R's trigger (structures with a reset element only); empty: R resets on its input.
  std::optional<TransferFunction> shapingFilter;
  /// When R's trigger fires (structures with a reset element only; reset_law.hpp): the design
  /// file's `reset_law` {"band": δ, "dwell_s": Δ}; the zero crossing when absent.
  ResetLaw resetLaw{};
  /// The structure's own parameters (γ, α, the ratios …), by the design file's key.
  Parameters parameters;

  /// The label, or the name when it has none: how every front end names the controller.
  const std::string& labelOrName() const { return label.empty() ? name : label; }
  bool operator==(const ControllerSpec&) const = default;
};

}  // namespace resetlab
