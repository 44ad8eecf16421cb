// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/tuning_text.hpp"

#include <QStringList>

#include "figures/display_format.hpp"
#include "resetlab/tuning/autotune.hpp"

namespace resetlab::ui {

QString variableSymbol(TuningVariable v) {
  switch (v) {
    case TuningVariable::Gamma: return QStringLiteral("γ");
    case TuningVariable::Alpha: return QStringLiteral("α");
    case TuningVariable::Crossover: return QStringLiteral("f_c");
    case TuningVariable::IntegratorRatio: return QStringLiteral("ω_c/ω_i");
    case TuningVariable::DerivativeRatio: return QStringLiteral("ω_c/ω_d");
    case TuningVariable::LowPassRatio: return QStringLiteral("ω_l/ω_c");
    case TuningVariable::PhaseMargin: return QStringLiteral("PM");
  }
  return {};
}

QString variableValues(const std::vector<TuningVariable>& variables, const std::vector<double>& values) {
  QStringList parts;
  for (std::size_t i = 0; i < variables.size() && i < values.size(); ++i) {
    const QString unit = QString::fromUtf8(unitOf(variables[i]));
    parts << QStringLiteral("%1 = %2%3").arg(variableSymbol(variables[i]), displayScientific(values[i], 4),
                                             unit.isEmpty() ? QString() : QStringLiteral(" ") + unit);
  }
  return parts.join(QStringLiteral(", "));
}

QString objectiveText(const TuningEvaluation& e) {
  if (e.feasible && e.objective) return QStringLiteral("J = %1").arg(displayFixed(*e.objective, 4));
  return QStringLiteral("infeasible: %1").arg(QString::fromStdString(describeFailedConstraints(e)));
}

}  // namespace resetlab::ui
