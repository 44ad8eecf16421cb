// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The `tuning` object of a design file (tuning_settings.hpp): read and written by design_io.cpp.
// Internal to the core.
#include <nlohmann/json.hpp>

#include "base/json_object_reader.hpp"
#include "resetlab/design/tuning_settings.hpp"

namespace resetlab::detail {

// Reads a `tuning` object: every key optional, as TuningSettings' defaults. Types, names of
// variables and constraint expressions are checked here; ranges and cross references by
// validateTuningSettings when the design is validated. Throws InputError naming the key.
TuningSettings readTuning(ObjectReader& r);

// The `tuning` object of `settings`; readTuning reads it back to the same value.
nlohmann::ordered_json tuningJson(const TuningSettings& settings);

}  // namespace resetlab::detail
