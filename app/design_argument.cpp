// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.hpp"
#include "resetlab/design_io.hpp"

namespace resetlab::app {

Design designFromArgument(const std::string& path) { return path.empty() ? paperDesign() : loadDesign(path); }

}  // namespace resetlab::app
