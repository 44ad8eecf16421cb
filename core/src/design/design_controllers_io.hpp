// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The `controllers` entries of a design file, every kind of DESIGN §6.3 (internal to the
// design-file reader and writer, design_io.cpp).
#include <nlohmann/json.hpp>

#include "base/json_object_reader.hpp"
#include "resetlab/design/design.hpp"

namespace resetlab::detail {

/// One controller entry; every key must be read (ObjectReader::finish). Shapes are checked here,
/// values and dimensions by validate(Design).
ControllerSpec readController(ObjectReader& r);

/// The entry of one controller, keys in a stable order; reads back to an equal spec.
nlohmann::ordered_json controllerJson(const ControllerSpec& c);

}  // namespace resetlab::detail
