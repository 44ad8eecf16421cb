// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/metrics_model.hpp"

#include <QBrush>
#include <QColor>
#include <algorithm>
#include <cmath>

#include "figures/metric_display.hpp"
#include "resetlab/study/metric_table.hpp"

namespace resetlab::ui {

namespace {

const MetricDescriptor& metricAt(int row) { return metricTable()[static_cast<std::size_t>(row)]; }
int metricCount() { return static_cast<int>(metricTable().size()); }

std::vector<QString> headingsFor(const Design& design) {
  std::vector<QString> headings;
  for (const MetricDescriptor& m : metricTable()) headings.push_back(displayMetricHeading(m, design));
  return headings;
}

}  // namespace

MetricsModel::MetricsModel(QObject* parent) : QAbstractTableModel(parent), headings_(headingsFor(Design{})) {}

int MetricsModel::rowOf(std::string_view id) {
  const MetricDescriptor* m = findMetric(id);
  return m ? static_cast<int>(m - metricTable().data()) : -1;
}

MetricsModel::Cell MetricsModel::cellOf(int row, MetricValue value) {
  QString text = displayMetric(metricAt(row), value);
  return Cell{std::move(value), std::move(text)};
}

void MetricsModel::setResetCounts(const std::string& controller, std::span<const double> hz, std::span<const int> counts) {
  const auto it = current_.find(controller);
  if (it == current_.end()) return;
  const int row = rowOf("harmonics.max_resets_per_period");
  it->second[static_cast<std::size_t>(row)] = cellOf(row, resetCountValue(hz, counts));
  Q_EMIT dataChanged(index(row, 1), index(row, columnCount() - 1), {Qt::DisplayRole, Qt::ToolTipRole});
}

MetricsModel::Column MetricsModel::columnOf(const ControllerResult& c, const StudyResult& study) {
  Column col;
  for (int r = 0; r < metricCount(); ++r) col.push_back(cellOf(r, readMetric(metricAt(r), c, study)));
  return col;
}

void MetricsModel::setStudy(const StudyResult& study, Baseline baseline) {
  const auto updateBaseline = [&] {
    if (baseline == Baseline::ShownSoFar) baseline_ = current_;
    if (baseline == Baseline::None) baseline_.clear();
  };
  std::vector<std::string> order;
  std::map<std::string, QString> labels;
  std::map<std::string, Column> current;
  for (const ControllerResult& c : study.controllers) {
    order.push_back(c.spec.name);
    labels[c.spec.name] = QString::fromStdString(c.spec.labelOrName());
    current[c.spec.name] = columnOf(c, study);
  }
  std::vector<QString> headings = headingsFor(study.design);
  if (order == order_ && labels == labels_ && headings == headings_ && !current_.empty()) {
    // The same rows and columns (a slider moved): only the cells whose text changed repaint.
    const std::vector<QString> before = shownTexts();
    updateBaseline();
    current_ = std::move(current);
    const std::vector<QString> after = shownTexts();
    const int columns = columnCount();
    for (int c = 1; c < columns; ++c) {
      int first = metricCount();
      int last = -1;
      for (int r = 0; r < metricCount(); ++r) {
        const auto k = static_cast<std::size_t>(r * columns + c);
        if (before[k] == after[k]) continue;
        first = std::min(first, r);
        last = r;
      }
      if (last >= 0) Q_EMIT dataChanged(index(first, c), index(last, c), {Qt::DisplayRole});
    }
    return;
  }
  beginResetModel();
  updateBaseline();
  headings_ = std::move(headings);
  order_ = std::move(order);
  labels_ = std::move(labels);
  current_ = std::move(current);
  updateColumns();
  endResetModel();
}

std::vector<QString> MetricsModel::shownTexts() const {
  const int columns = columnCount();
  std::vector<QString> texts(static_cast<std::size_t>(metricCount() * columns));
  for (int r = 0; r < metricCount(); ++r)
    for (int c = 1; c < columns; ++c) texts[static_cast<std::size_t>(r * columns + c)] = data(index(r, c), Qt::DisplayRole).toString();
  return texts;
}

void MetricsModel::clear() {
  beginResetModel();
  baseline_ = current_;
  for (auto& [name, col] : current_)
    for (Cell& cell : col) cell = Cell{MetricValue::notComputed(), QStringLiteral("—")};
  endResetModel();
}

void MetricsModel::setShown(const std::vector<std::string>& names) {
  if (names == shown_) return;  // every result sets it again: no second reset and re-measure
  beginResetModel();
  shown_ = names;
  updateColumns();
  endResetModel();
}

void MetricsModel::updateColumns() {
  columns_.clear();
  for (const std::string& name : order_)
    if (shown_.empty() || std::find(shown_.begin(), shown_.end(), name) != shown_.end()) columns_.push_back(name);
}

const MetricsModel::Cell* MetricsModel::cell(int row, const std::string& controller, bool baseline) const {
  const auto& table = baseline ? baseline_ : current_;
  const auto it = table.find(controller);
  if (it == table.end() || row < 0 || row >= metricCount()) return nullptr;
  return &it->second[static_cast<std::size_t>(row)];
}

std::optional<double> MetricsModel::value(std::string_view id, const std::string& controller) const {
  const Cell* c = cell(rowOf(id), controller, false);
  return c && c->value.isNumber() ? std::optional<double>(c->value.number) : std::nullopt;
}

QString MetricsModel::text(std::string_view id, const std::string& controller) const {
  const Cell* c = cell(rowOf(id), controller, false);
  return c ? c->text : QString();
}

QString MetricsModel::deltaText(int row, const std::string& controller, QString* tooltip) const {
  const Cell* now = cell(row, controller, false);
  const Cell* before = cell(row, controller, true);
  if (!now || !before || now->text == before->text) return {};
  *tooltip = tr("Before the last edit: %1").arg(before->text);
  if (!now->value.isNumber() || !before->value.isNumber()) return tr("changed");
  const double d = now->value.number - before->value.number;
  *tooltip += tr("; change %1%2").arg(d > 0 ? QStringLiteral("+") : QStringLiteral("−")).arg(std::abs(d), 0, 'g', 6);
  const QString arrow = d > 0 ? QStringLiteral("▲") : QStringLiteral("▼");
  // Two significant digits, exponent without padding: "1.3e5", "0.031".
  QString amount = QString::number(std::abs(d), 'g', 2);
  amount.replace(QStringLiteral("e+0"), QStringLiteral("e")).replace(QStringLiteral("e+"), QStringLiteral("e"));
  amount.replace(QStringLiteral("e-0"), QStringLiteral("e-"));
  return arrow + amount;
}

int MetricsModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : metricCount(); }

int MetricsModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : 1 + 2 * static_cast<int>(columns_.size());
}

QVariant MetricsModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  const int row = index.row();
  if (index.column() == 0) {
    if (role == Qt::DisplayRole) return headings_[static_cast<std::size_t>(row)];
    if (role == Qt::ToolTipRole) return QString::fromUtf8(metricAt(row).definition);
    return {};
  }
  const std::string& name = columns_[static_cast<std::size_t>((index.column() - 1) / 2)];
  const bool isDelta = (index.column() - 1) % 2 == 1;
  if (isDelta) {
    QString tooltip;
    const QString text = deltaText(row, name, &tooltip);
    if (role == Qt::DisplayRole) return text;
    if (role == Qt::ToolTipRole) return tooltip;
    if (role == Qt::ForegroundRole && !text.isEmpty()) return QBrush(QColor(0x55, 0x55, 0x55));
    if (role == Qt::TextAlignmentRole) return QVariant(Qt::AlignLeft | Qt::AlignVCenter);
    return {};
  }
  const Cell* c = cell(row, name, false);
  if (!c) return {};
  if (role == Qt::DisplayRole) return c->text;
  if (role == Qt::ToolTipRole)
    return c->value.detail.empty() ? QVariant() : QVariant(QString::fromStdString(c->value.detail));
  if (role == Qt::TextAlignmentRole) return QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role == Qt::ForegroundRole) {
    const bool bad =
        c->value.state == MetricValue::State::Failed || (c->value.isVerdict() && c->value.tone == VerdictTone::Bad);
    if (bad) return QBrush(QColor(0xb0, 0x30, 0x20));
  }
  return {};
}

QVariant MetricsModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return QAbstractTableModel::headerData(section, orientation, role);
  if (section == 0) return tr("Metric");
  const std::string& name = columns_[static_cast<std::size_t>((section - 1) / 2)];
  if ((section - 1) % 2 == 1) return tr("Δ");
  return labels_.at(name);
}

}  // namespace resetlab::ui
