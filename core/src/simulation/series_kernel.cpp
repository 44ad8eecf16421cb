// SPDX-License-Identifier: GPL-3.0-or-later
/// @file series_kernel.cpp
/// Which loops the series kernel runs, and on which fixed sizes (series_kernel.hpp).
#include "resetlab/simulation/series_kernel.hpp"

namespace resetlab::detail {

SeriesShape seriesShape(const DiscreteLoop& d, bool fixedOrder, bool readsTrigger) {
  if (!d.series) return {};
  const bool shaped = readsTrigger && d.controller.shaping.has_value();
  const Eigen::Index shaping = shaped ? d.controller.shaping->order() : 0;
  const Eigen::Index post = d.controller.post.order();
  // A static shaping filter (order 0) still scales the trigger: it has no fixed size here.
  if (fixedOrder && d.ap.rows() == 2 && post <= 4 && (!shaped || shaping == 1 || shaping == 2))
    return {SeriesShape::Kind::Fixed, post, shaping};
  // The dynamic kernel has no shaping filter: the chain kernel takes those.
  if (shaped) return {};
  return {SeriesShape::Kind::Dynamic, post, 0};
}

}  // namespace resetlab::detail
