// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/tuning_text.hpp"

#include <QStringList>

#include "figures/display_format.hpp"
#include "resetlab/tuning/autotune.hpp"

namespace resetlab::ui {

QString variableSymbol(const TuningVariable& v) { return QString::fromStdString(symbolOf(v)); }

QString variableValues(const std::vector<TuningVariable>& variables, const std::vector<double>& values) {
  QStringList parts;
  for (std::size_t i = 0; i < variables.size() && i < values.size(); ++i) {
    const QString unit = QString::fromStdString(unitOf(variables[i]));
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
