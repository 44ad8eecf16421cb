// SPDX-License-Identifier: GPL-3.0-or-later
// The tuner's sample and local search; the only file that calls NLopt.
#include "tuning_search.hpp"

#include <algorithm>
#include <exception>
#include <nlopt.hpp>
#include <random>

namespace resetlab::tuning {

namespace {

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// A uniform integer in [0, n) (n ≥ 1).
std::size_t uniformIndex(std::mt19937_64& rng, std::size_t n) {
  return std::min(static_cast<std::size_t>(uniform01(rng) * static_cast<double>(n)), n - 1);
}

struct SearchState {
  const UnitObjective* objective = nullptr;
  std::size_t maxEvaluations = 0;
  std::size_t evaluations = 0;
  bool stopped = false;
};

double callObjective(unsigned n, const double* x, double* gradient, void* data) {
  (void)gradient;  // derivative-free: NLopt never asks for it
  auto& state = *static_cast<SearchState*>(data);
  if (state.evaluations >= state.maxEvaluations) throw nlopt::forced_stop();
  ++state.evaluations;
  const std::optional<double> score = (*state.objective)(std::span<const double>(x, n));
  if (!score) {
    state.stopped = true;
    throw nlopt::forced_stop();  // NLopt's C++ interface stops the search and rethrows it
  }
  return *score;
}

}  // namespace

std::vector<std::vector<double>> latinHypercube(std::size_t count, std::size_t dimension, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> points(count, std::vector<double>(dimension));
  std::vector<std::size_t> strata(count);
  for (std::size_t axis = 0; axis < dimension; ++axis) {
    for (std::size_t i = 0; i < count; ++i) strata[i] = i;
    for (std::size_t i = count; i > 1; --i) std::swap(strata[i - 1], strata[uniformIndex(rng, i)]);  // Fisher–Yates
    for (std::size_t i = 0; i < count; ++i)
      points[i][axis] = (static_cast<double>(strata[i]) + uniform01(rng)) / static_cast<double>(count);
  }
  return points;
}

LocalSearchEnd subplexSearch(std::span<const double> start, std::size_t maxEvaluations, const UnitObjective& objective) {
  if (maxEvaluations == 0 || start.empty()) return LocalSearchEnd::Budget;
  const auto n = static_cast<unsigned>(start.size());
  SearchState state;
  state.objective = &objective;
  state.maxEvaluations = maxEvaluations;
  try {
    nlopt::opt opt(nlopt::LN_SBPLX, n);
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_min_objective(callObjective, &state);
    opt.set_maxeval(static_cast<int>(std::min<std::size_t>(maxEvaluations, 1u << 30)));
    opt.set_initial_step(std::vector<double>(n, 0.1));
    opt.set_xtol_abs(std::vector<double>(n, 1e-4));
    opt.set_ftol_rel(1e-9);
    std::vector<double> x(start.begin(), start.end());
    for (double& v : x) v = std::clamp(v, 0.0, 1.0);
    double best = 0.0;
    const nlopt::result r = opt.optimize(x, best);
    return r == nlopt::MAXEVAL_REACHED ? LocalSearchEnd::Budget : LocalSearchEnd::Converged;
  } catch (const nlopt::forced_stop&) {
    return state.stopped ? LocalSearchEnd::Stopped : LocalSearchEnd::Budget;
  } catch (const nlopt::roundoff_limited&) {
    return LocalSearchEnd::Converged;  // no further progress possible at double precision
  } catch (const std::exception&) {
    return LocalSearchEnd::Failed;
  }
}

const char* localMethodName() { return "NLopt LN_SBPLX (Subplex)"; }

}  // namespace resetlab::tuning
