// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file metrics_model.hpp
/// The metrics table: one row per metric (DESIGN §3.6 loop metrics, time-domain errors, the two
/// stability verdicts), a value and a Δ column per shown controller. Δ is the change since the
/// result shown before the last edit step (a merged slider drag is one step). A new study of the
/// same controllers signals, per column, the rows whose text changed (dataChanged), so the view
/// repaints those cells only; any other change resets the model.
#include <QAbstractTableModel>
#include <QString>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "resetlab/study/study.hpp"

namespace resetlab::ui {

class MetricsModel : public QAbstractTableModel {
  Q_OBJECT

public:
  enum Row {
    Kp, Gamma, Crossover, PhaseMargin, GainMargin, Bandwidth, PeakSensitivity, LowFrequencyGain,
    HighFrequencyGain, TrackingRms, TrackingMax, NoiseRms, NoiseMax, ResetsPerPeriod, BaseLinear, HBeta, RowCount
  };

  explicit MetricsModel(QObject* parent = nullptr);

  /// Shows a new study. With `newStep` the values shown so far become the Δ baseline.
  void setStudy(const StudyResult& study, bool newStep);
  /// Nothing to show (the design cannot be computed): values become "—".
  void clear();
  void setShown(const std::vector<std::string>& names);
  /// The identification so far of a reset controller (hz and the most resets in one period at
  /// each): sets its "Resets/period (max)" cell, with the bands above two in the tooltip.
  void setResetCounts(const std::string& controller, std::span<const double> hz, std::span<const int> counts);

  /// The numeric value of a metric of a controller, if it has one.
  std::optional<double> value(Row row, const std::string& controller) const;
  /// The text shown for a metric of a controller.
  QString text(Row row, const std::string& controller) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
  struct Cell {
    std::optional<double> value;
    QString text;
    QString tooltip;
  };
  using Column = std::vector<Cell>;  // one cell per row
  static Cell resetCountCell(std::span<const double> hz, std::span<const int> counts);

  static Column columnOf(const ControllerResult& c);
  const Cell* cell(Row row, const std::string& controller, bool baseline) const;
  QString deltaText(Row row, const std::string& controller, QString* tooltip) const;
  /// The display text of every cell, row by row (column 0, the metric names, left empty).
  std::vector<QString> shownTexts() const;

  std::vector<std::string> order_;            // controllers of the study, in design order
  std::map<std::string, QString> labels_;
  std::map<std::string, Column> current_;
  std::map<std::string, Column> baseline_;
  std::vector<std::string> shown_;            // empty = all
  std::vector<std::string> columns_;          // shown controllers, in order
  void updateColumns();
};

}  // namespace resetlab::ui
