// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file structure_registry.hpp
/// The registered controller structures. Every file of core/src/structures/kinds/ registers one
/// (RESETLAB_REGISTER_STRUCTURE there); the build lists them, so adding a structure is adding
/// that one file.
#include <string>
#include <vector>

#include "resetlab/structures/structure.hpp"

namespace resetlab {

/// Every registered structure, in the order of StructureInfo::order.
const std::vector<const Structure*>& structures();
/// The structure named `kind` in the design file, or null.
const Structure* findStructure(const std::string& kind);
/// The same; throws InputError naming the kinds there are.
const Structure& structureOf(const std::string& kind);
/// The structure of a controller.
const Structure& structureOf(const ControllerSpec& spec);
/// Every kind's design-file name, in order ("pid", "reset_pid", …).
std::vector<std::string> structureKinds();
/// Every tuner variable name any structure has, in order of first appearance.
std::vector<std::string> tuningVariableNames();

}  // namespace resetlab
