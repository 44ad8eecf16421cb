// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file controller_name.hpp
/// What may name a controller of a design: the `name` of a design file's controller, the
/// command line's --controller, the window's "Add controller".
#include <string>

namespace resetlab {

/// Whether `name` may name a controller: 1–64 lower-case letters, digits, '_' or '-'.
bool isControllerName(const std::string& name);

}  // namespace resetlab
