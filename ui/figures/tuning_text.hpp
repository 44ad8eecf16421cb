// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file tuning_text.hpp
/// A tuning run's candidates as the window and the report write them: the paper's symbols for the
/// variables, their values with units, and the objective.
#include <QString>
#include <vector>

#include "resetlab/tuning/tuning_objective.hpp"

namespace resetlab::ui {

/// The symbol of a variable's parameter: "γ", "α", "f_c", "ω_c/ω_i", "PM" (tuning_settings.hpp).
QString variableSymbol(const TuningVariable& v);
/// "γ = 0.213, α = 1.12, f_c = 231.4 Hz": `values` of `variables` (the same order).
QString variableValues(const std::vector<TuningVariable>& variables, const std::vector<double>& values);
/// "J = 0.873" (feasible), or why the candidate is not: "infeasible: pm>=40 (32.1 °)".
QString objectiveText(const TuningEvaluation& e);

}  // namespace resetlab::ui
