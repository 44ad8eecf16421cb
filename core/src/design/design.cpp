// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/design/design.hpp"


namespace resetlab {

const char* toString(FeedforwardKind k) {
  switch (k) {
    case FeedforwardKind::None: return "none";
    case FeedforwardKind::Acceleration: return "acceleration";
    case FeedforwardKind::Inverse: return "inverse";
  }
  return "?";
}

const ControllerSpec* Design::find(const std::string& controllerName) const {
  for (const ControllerSpec& c : controllers)
    if (c.name == controllerName) return &c;
  return nullptr;
}

}  // namespace resetlab
