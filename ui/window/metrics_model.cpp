// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/metrics_model.hpp"

#include <QBrush>
#include <QColor>
#include <algorithm>
#include <cmath>

#include "resetlab/harmonics/reset_count.hpp"
#include "resetlab/base/units.hpp"

namespace resetlab::ui {

namespace {

QString metricName(int row) {
  switch (row) {
    case MetricsModel::Kp: return MetricsModel::tr("Kp");
    case MetricsModel::Gamma: return MetricsModel::tr("γ");
    case MetricsModel::Crossover: return MetricsModel::tr("Crossover [Hz]");
    case MetricsModel::PhaseMargin: return MetricsModel::tr("Phase margin [°]");
    case MetricsModel::GainMargin: return MetricsModel::tr("Gain margin [dB]");
    case MetricsModel::Bandwidth: return MetricsModel::tr("Bandwidth [Hz]");
    case MetricsModel::PeakSensitivity: return MetricsModel::tr("Peak |S| [dB]");
    case MetricsModel::LowFrequencyGain: return MetricsModel::tr("LF gain [dB]");
    case MetricsModel::HighFrequencyGain: return MetricsModel::tr("HF gain [dB]");
    case MetricsModel::TrackingRms: return MetricsModel::tr("RMS tracking [nm]");
    case MetricsModel::TrackingMax: return MetricsModel::tr("Max tracking [nm]");
    case MetricsModel::NoiseRms: return MetricsModel::tr("RMS noise err. [nm]");
    case MetricsModel::NoiseMax: return MetricsModel::tr("Max noise err. [nm]");
    case MetricsModel::ResetsPerPeriod: return MetricsModel::tr("Resets/period (max)");
    case MetricsModel::BaseLinear: return MetricsModel::tr("Base linear loop");
    case MetricsModel::HBeta: return MetricsModel::tr("H_β condition");
    default: return {};
  }
}

QString metricHelp(int row) {
  // Definition, formula, and where it comes from in the paper (or DESIGN.md where the paper is silent).
  switch (row) {
    case MetricsModel::Kp: return MetricsModel::tr("Proportional gain Kp, set so that |L_DF(jω_c)| = 1 at the design crossover. Paper: eqs. (pid1), (rpid1).");
    case MetricsModel::Gamma: return MetricsModel::tr("Reset factor γ: at each zero crossing of e, x_r(t⁺) = γ x_r(t) (A_ρ = γ). Solved for the phase margin when automatic. Paper: eq. (1), Fig. 2.");
    case MetricsModel::Crossover: return MetricsModel::tr("Gain crossover f_c: the first frequency where |L_DF(j2πf)| falls through 1 (0 dB). Paper: Section 4 (150 Hz for the PID and A, 200 Hz for B).");
    case MetricsModel::PhaseMargin: return MetricsModel::tr("PM = 180° + ∠L_DF(jω_c), on a continuous phase. Paper: Section 4 (45° for all three controllers).");
    case MetricsModel::GainMargin: return MetricsModel::tr("GM = −20 log₁₀|L_DF(jω₁₈₀)| where ∠L_DF crosses −180°; none if it never does.");
    case MetricsModel::Bandwidth: return MetricsModel::tr("Bandwidth: the first frequency where |T_DF| = |L_DF/(1 + L_DF)| falls below −3 dB. Paper: Figs. 12b, 13b.");
    case MetricsModel::PeakSensitivity: return MetricsModel::tr("Peak |S| = max_ω |1/(1 + L_DF(jω))| in dB, the robustness measure of the DF loop. Paper: Fig. 12.");
    case MetricsModel::LowFrequencyGain: return MetricsModel::tr("|C_DF(j2πf)| at the low probe (5 Hz by default): the tracking index. Paper: Figs. 7a, 7b.");
    case MetricsModel::HighFrequencyGain: return MetricsModel::tr("|C_DF(j2πf)| at the high probe (1.5 kHz by default): the noise amplification, the precision index. Paper: Figs. 7a, 7b.");
    case MetricsModel::TrackingRms: return MetricsModel::tr("e_RMS = √(mean (r − y)²) on the triangular reference, from the end of the first move to the end of the last (sampled loop at f_s). Paper: Fig. 9, Table 1.");
    case MetricsModel::TrackingMax: return MetricsModel::tr("max |r − y| on the triangular reference over the same window. Paper: Fig. 9, Table 1.");
    case MetricsModel::NoiseRms: return MetricsModel::tr("√(mean (r − y)²) with r = 0 and uniform sensor noise, over the last window. Paper: Fig. 10, Table 1.");
    case MetricsModel::NoiseMax: return MetricsModel::tr("max |r − y| with r = 0 and uniform sensor noise, over the last window: the precision. Paper: Fig. 10, Table 1 (max. steady-state error).");
    case MetricsModel::ResetsPerPeriod: return MetricsModel::tr("Most resets counted in one period of the identification sweep's sensor sine. The describing function and the HOSIDFs assume two: where the count is higher, neither describes the loop. DESIGN §3.11.");
    case MetricsModel::BaseLinear: return MetricsModel::tr("Whether the base linear closed loop (γ = 1, A_ρ = I) is Hurwitz: all poles of 1 + C_bl P in the left half plane. Paper: stability section; DESIGN §3.7.");
    case MetricsModel::HBeta: return MetricsModel::tr("H_β condition (Beker et al. 2004): H_β(s) = [βC₀ + C₁](sI − A_cl)⁻¹B₀ strictly positive real for some β, with A_cl Hurwitz. Paper: stability section (its “C₀” is A_cl); the tooltip of a value gives the reason.");
    default: return {};
  }
}

QString poleList(const std::vector<std::complex<double>>& poles) {
  QStringList parts;
  for (const auto& p : poles)
    parts << QStringLiteral("%1 %2 %3j").arg(p.real(), 0, 'g', 4).arg(p.imag() < 0 ? QStringLiteral("−") : QStringLiteral("+")).arg(std::abs(p.imag()), 0, 'g', 4);
  return parts.join(QStringLiteral(", "));
}

}  // namespace

MetricsModel::MetricsModel(QObject* parent) : QAbstractTableModel(parent) {}

MetricsModel::Cell MetricsModel::resetCountCell(std::span<const double> hz, std::span<const int> counts) {
  Cell cell{std::nullopt, QStringLiteral("—"), QString()};
  const std::optional<int> most = mostResetsPerPeriod(counts);
  if (!most) return cell;
  cell.value = *most;
  cell.text = QString::number(*most);
  QStringList bands;
  for (const DfUnreliableBand& b : dfUnreliableBands(hz, counts))
    bands << tr("%1–%2 Hz (up to %3)").arg(b.lowHz, 0, 'f', 0).arg(b.highHz, 0, 'f', 0).arg(b.maxResetsPerPeriod);
  cell.tooltip = bands.isEmpty() ? tr("Two resets per period over the sweep so far: the DF's assumption holds.")
                                 : tr("More than two resets per period over %1: the DF does not hold there.")
                                       .arg(bands.join(QStringLiteral(", ")));
  return cell;
}

void MetricsModel::setResetCounts(const std::string& controller, std::span<const double> hz, std::span<const int> counts) {
  const auto it = current_.find(controller);
  if (it == current_.end()) return;
  it->second[ResetsPerPeriod] = resetCountCell(hz, counts);
  Q_EMIT dataChanged(index(ResetsPerPeriod, 1), index(ResetsPerPeriod, columnCount() - 1), {Qt::DisplayRole, Qt::ToolTipRole});
}

MetricsModel::Column MetricsModel::columnOf(const ControllerResult& c) {
  Column col(RowCount);
  const QString dash = QStringLiteral("—");
  for (Cell& cell : col) cell.text = dash;
  if (!c.ok()) {
    col[Kp].text = tr("cannot compute");
    for (Cell& cell : col) cell.tooltip = QString::fromStdString(*c.error);
    return col;
  }
  const auto set = [&col](Row r, std::optional<double> v, char format, int precision, double scale = 1.0) {
    if (!v || !std::isfinite(*v)) return;
    col[r].value = *v * scale;
    col[r].text = QString::number(*v * scale, format, precision);
  };
  set(Kp, c.kp, 'g', 4);
  set(Gamma, c.gamma, 'f', 4);
  const LoopMetrics& m = c.metrics;
  set(Crossover, m.crossover ? std::optional<double>(radPerSecToHz(*m.crossover)) : std::nullopt, 'f', 1);
  if (!m.crossover) col[Crossover].text = tr("none");
  set(PhaseMargin, m.phaseMarginDeg, 'f', 1);
  set(GainMargin, m.gainMarginDb, 'f', 1);
  if (!m.gainMarginDb) col[GainMargin].text = tr("none");
  set(Bandwidth, m.bandwidth ? std::optional<double>(radPerSecToHz(*m.bandwidth)) : std::nullopt, 'f', 1);
  set(PeakSensitivity, m.peakSensitivityDb, 'f', 2);
  set(LowFrequencyGain, m.lowFrequencyGainDb, 'f', 1);
  set(HighFrequencyGain, m.highFrequencyGainDb, 'f', 1);
  if (c.tracking) {
    set(TrackingRms, c.tracking->rms, 'f', 2, 1e9);
    set(TrackingMax, c.tracking->max, 'f', 2, 1e9);
  }
  if (c.noise) {
    set(NoiseRms, c.noise->rms, 'f', 2, 1e9);
    set(NoiseMax, c.noise->max, 'f', 2, 1e9);
  }
  if (c.timeDomainError) {
    for (Row r : {TrackingRms, TrackingMax, NoiseRms, NoiseMax}) {
      col[r].text = tr("diverged");
      col[r].tooltip = QString::fromStdString(*c.timeDomainError);
    }
  }
  const StabilityReport& s = c.stability;
  col[BaseLinear].value = s.baseLinearStable ? 1.0 : 0.0;
  col[BaseLinear].text = s.baseLinearStable ? tr("stable") : tr("unstable");
  col[BaseLinear].tooltip = s.rightmostPoles.empty() ? QString()
                                                     : tr("Rightmost closed-loop poles (rad/s): %1").arg(poleList(s.rightmostPoles));
  col[HBeta].value = static_cast<double>(s.hBeta);
  col[HBeta].text = QString::fromUtf8(toString(s.hBeta));
  col[HBeta].tooltip = QString::fromStdString(s.reason);
  if (s.betaInterval)
    col[HBeta].tooltip += tr(" β ∈ (%1, %2).").arg(s.betaInterval->first, 0, 'g', 4).arg(s.betaInterval->second, 0, 'g', 4);
  return col;
}

void MetricsModel::setStudy(const StudyResult& study, bool newStep) {
  std::vector<std::string> order;
  std::map<std::string, QString> labels;
  std::map<std::string, Column> current;
  for (const ControllerResult& c : study.controllers) {
    order.push_back(c.spec.name);
    labels[c.spec.name] = QString::fromStdString(c.spec.labelOrName());
    current[c.spec.name] = columnOf(c);
  }
  if (order == order_ && labels == labels_ && !current_.empty()) {
    // The same rows and columns (a slider moved): only the cells whose text changed repaint.
    const std::vector<QString> before = shownTexts();
    if (newStep) baseline_ = current_;
    current_ = std::move(current);
    const std::vector<QString> after = shownTexts();
    const int columns = columnCount();
    for (int c = 1; c < columns; ++c) {
      int first = RowCount;
      int last = -1;
      for (int r = 0; r < RowCount; ++r) {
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
  if (newStep) baseline_ = current_;
  order_ = std::move(order);
  labels_ = std::move(labels);
  current_ = std::move(current);
  updateColumns();
  endResetModel();
}

std::vector<QString> MetricsModel::shownTexts() const {
  const int columns = columnCount();
  std::vector<QString> texts(static_cast<std::size_t>(RowCount * columns));
  for (int r = 0; r < RowCount; ++r)
    for (int c = 1; c < columns; ++c) texts[static_cast<std::size_t>(r * columns + c)] = data(index(r, c), Qt::DisplayRole).toString();
  return texts;
}

void MetricsModel::clear() {
  beginResetModel();
  baseline_ = current_;
  for (auto& [name, col] : current_)
    for (Cell& cell : col) cell = Cell{std::nullopt, QStringLiteral("—"), QString()};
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

const MetricsModel::Cell* MetricsModel::cell(Row row, const std::string& controller, bool baseline) const {
  const auto& table = baseline ? baseline_ : current_;
  const auto it = table.find(controller);
  if (it == table.end() || row < 0 || row >= RowCount) return nullptr;
  return &it->second[static_cast<std::size_t>(row)];
}

std::optional<double> MetricsModel::value(Row row, const std::string& controller) const {
  const Cell* c = cell(row, controller, false);
  return c ? c->value : std::nullopt;
}

QString MetricsModel::text(Row row, const std::string& controller) const {
  const Cell* c = cell(row, controller, false);
  return c ? c->text : QString();
}

QString MetricsModel::deltaText(Row row, const std::string& controller, QString* tooltip) const {
  const Cell* now = cell(row, controller, false);
  const Cell* before = cell(row, controller, true);
  if (!now || !before || now->text == before->text) return {};
  *tooltip = tr("Before the last edit: %1").arg(before->text);
  if (row == BaseLinear || row == HBeta || !now->value || !before->value) return tr("changed");
  const double d = *now->value - *before->value;
  *tooltip += tr("; change %1%2").arg(d > 0 ? QStringLiteral("+") : QStringLiteral("−")).arg(std::abs(d), 0, 'g', 6);
  const QString arrow = d > 0 ? QStringLiteral("▲") : QStringLiteral("▼");
  // Two significant digits, exponent without padding: "1.3e5", "0.031".
  QString amount = QString::number(std::abs(d), 'g', 2);
  amount.replace(QStringLiteral("e+0"), QStringLiteral("e")).replace(QStringLiteral("e+"), QStringLiteral("e"));
  amount.replace(QStringLiteral("e-0"), QStringLiteral("e-"));
  return arrow + amount;
}

int MetricsModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : RowCount; }

int MetricsModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : 1 + 2 * static_cast<int>(columns_.size());
}

QVariant MetricsModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  const auto row = static_cast<Row>(index.row());
  if (index.column() == 0) {
    if (role == Qt::DisplayRole) return metricName(row);
    if (role == Qt::ToolTipRole) return metricHelp(row);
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
  if (role == Qt::ToolTipRole) return c->tooltip.isEmpty() ? QVariant() : QVariant(c->tooltip);
  if (role == Qt::TextAlignmentRole) return QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role == Qt::ForegroundRole) {
    const bool bad = (row == BaseLinear && c->value == 0.0) ||
                     (row == HBeta && c->value == static_cast<double>(HBetaVerdict::NotCertified)) ||
                     c->text == tr("diverged") || c->text == tr("cannot compute");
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
