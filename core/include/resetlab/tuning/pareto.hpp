// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file pareto.hpp
/// The non-dominated (Pareto) set of points in two objectives that are both minimised, such as
/// the tracking and the precision error of tuned designs.
#include <cstddef>
#include <span>
#include <vector>

namespace resetlab {

/// The indices of the points (x[i], y[i]) that no other point dominates: no other point is at
/// most as large in both coordinates and smaller in one. Sorted by increasing x (so decreasing y);
/// of identical points only the first index is kept. Points with a non-finite coordinate are
/// left out. Throws InputError if x and y differ in length.
std::vector<std::size_t> paretoFront(std::span<const double> x, std::span<const double> y);

}  // namespace resetlab
