// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The two building blocks of the tuner's search (autotune.cpp), both in the unit cube of the
// decision variables: a seeded Latin-hypercube sample and one local search by NLopt. Internal to
// the core.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace resetlab::tuning {

/// `count` points of a Latin hypercube in [0, 1]^dimension: on every axis each of the `count`
/// equal strata holds one point, placed uniformly within it. The random numbers come from
/// std::mt19937_64 seeded with `seed` (its output is fixed by the standard), turned into doubles
/// from their top 53 bits, so the sample is the same on every platform.
std::vector<std::vector<double>> latinHypercube(std::size_t count, std::size_t dimension, std::uint64_t seed);

/// A score of a point of the unit cube; empty to stop the search (cancelled).
using UnitObjective = std::function<std::optional<double>(std::span<const double> unitPoint)>;

/// How one local search ended.
enum class LocalSearchEnd { Converged, Budget, Stopped, Failed };

/// Minimises `objective` over [0, 1]^n from `start` with NLopt's Subplex (LN_SBPLX) in at most
/// `maxEvaluations` calls: initial step 0.1 on every axis, stopping when a step moves the point by
/// less than 10⁻⁴ on every axis or improves the score by less than 10⁻⁹ relative. Deterministic:
/// the same start and objective give the same calls.
LocalSearchEnd subplexSearch(std::span<const double> start, std::size_t maxEvaluations, const UnitObjective& objective);

/// The name of the local method, for reports ("NLopt LN_SBPLX (Subplex)").
const char* localMethodName();

}  // namespace resetlab::tuning
