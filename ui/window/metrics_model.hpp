// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file metrics_model.hpp
/// The metrics table: one row per metric of the table (resetlab/study/metric_table.hpp, its
/// definition as the row's tooltip), a value and a Δ column per shown controller. Δ is the change since the
/// result shown before the last edit step (a merged slider drag is one step). A new study of the
/// same controllers signals, per column, the rows whose text changed (dataChanged), so the view
/// repaints those cells only; any other change resets the model.
#include <QAbstractTableModel>
#include <QString>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "resetlab/study/metric.hpp"

namespace resetlab::ui {

class MetricsModel : public QAbstractTableModel {
  Q_OBJECT

public:
  explicit MetricsModel(QObject* parent = nullptr);

  /// The row of the metric with this id ("phase_margin_deg"); −1 if there is none.
  static int rowOf(std::string_view id);

  /// What the Δ columns compare a new study with.
  enum class Baseline {
    Keep,        ///< the same edit step: the baseline stays
    ShownSoFar,  ///< a new edit step: the values shown so far
    None,        ///< a design just opened: nothing (no Δ against another design)
  };
  /// Shows a new study, and sets the Δ baseline as `baseline` says.
  void setStudy(const StudyResult& study, Baseline baseline);
  /// Nothing to show (the design cannot be computed): values become "—".
  void clear();
  void setShown(const std::vector<std::string>& names);
  /// The identification so far of a reset controller (hz and the most resets in one period at
  /// each): sets its harmonics.max_resets_per_period cell, with the bands above two in the tooltip.
  void setResetCounts(const std::string& controller, std::span<const double> hz, std::span<const int> counts);

  /// The number shown for a metric (by its id) of a controller, if it shows one.
  std::optional<double> value(std::string_view id, const std::string& controller) const;
  /// The text shown for a metric (by its id) of a controller.
  QString text(std::string_view id, const std::string& controller) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
  struct Cell {
    MetricValue value;
    QString text;
  };
  using Column = std::vector<Cell>;  // one cell per row
  static Cell cellOf(int row, MetricValue value);

  static Column columnOf(const ControllerResult& c, const StudyResult& study);
  const Cell* cell(int row, const std::string& controller, bool baseline) const;
  QString deltaText(int row, const std::string& controller, QString* tooltip) const;
  /// The display text of every cell, row by row (column 0, the metric names, left empty).
  std::vector<QString> shownTexts() const;

  std::vector<QString> headings_;             // per row: its heading for the study's design
  std::vector<std::string> order_;            // controllers of the study, in design order
  std::map<std::string, QString> labels_;
  std::map<std::string, Column> current_;
  std::map<std::string, Column> baseline_;
  std::vector<std::string> shown_;            // empty = all
  std::vector<std::string> columns_;          // shown controllers, in order
  void updateColumns();
};

}  // namespace resetlab::ui
