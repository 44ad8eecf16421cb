// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/tuning_settings_form.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <climits>
#include <cstdint>

#include "figures/figure_helpers.hpp"
#include "resetlab/structures/structure_registry.hpp"
#include "resetlab/tuning/tuning_problem.hpp"

namespace resetlab::ui {

namespace {

// "γ", "f_c [Hz]": the variable's parameter as its structures describe it.
QString variableLabel(const TuningVariable& v) {
  const ParameterDescriptor* d = tuningParameter(v);
  return d ? QString::fromStdString(d->labelWithUnit()) : QString::fromStdString(v);
}

QDoubleSpinBox* boundBox(const TuningVariable& v) {
  const ParameterDescriptor* d = tuningParameter(v);
  auto* box = new QDoubleSpinBox;
  box->setDecimals(d ? std::max(d->decimals, 1) : 3);
  box->setRange(-1e6, 1e6);  // wide: validation says what a variable's range is
  box->setSingleStep(d && d->logarithmic ? 10.0 : (d && d->unit == "°" ? 1.0 : 0.05));
  box->setKeyboardTracking(false);
  return box;
}

}  // namespace

TuningSettingsForm::TuningSettingsForm(QWidget* parent) : QWidget(parent), controller_(new QComboBox) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* top = new QFormLayout;
  controller_->setToolTip(tr("The controller whose design parameters are searched; the others stay as they are."));
  top->addRow(tr("Controller"), controller_);
  layout->addLayout(top);
  // Two columns, so that a structure with many variables (a reset law's band and dwell among
  // them) still fits a 1000-pixel screen: the variables, and beside them what is asked of them.
  auto* columns = new QHBoxLayout;
  columns->addWidget(buildVariables(), 1);
  auto* asked = new QVBoxLayout;
  asked->addWidget(buildObjective());
  asked->addWidget(buildConstraints());
  asked->addStretch(1);
  columns->addLayout(asked, 1);
  layout->addLayout(columns);
  connect(controller_, &QComboBox::currentIndexChanged, this, [this] {
    if (filling_) return;
    showDefaultsFor(controller_->currentData().toString().toStdString());
    Q_EMIT changed();
  });
}

QWidget* TuningSettingsForm::buildVariables() {
  auto* box = new QGroupBox(tr("Decision variables and their bounds"));
  auto* column = new QVBoxLayout(box);
  auto* grid = new QGridLayout;
  column->addLayout(grid);
  grid->addWidget(new QLabel(tr("Vary")), 0, 0);
  grid->addWidget(new QLabel(tr("Low")), 0, 1);
  grid->addWidget(new QLabel(tr("High")), 0, 2);
  int row = 1;
  for (const TuningVariable& v : tuningVariableNames()) {
    VariableRow r{new QCheckBox(variableLabel(v)), boundBox(v), boundBox(v)};
    if (const ParameterDescriptor* d = tuningParameter(v)) r.vary->setToolTip(QString::fromStdString(d->description));
    r.vary->setObjectName(QStringLiteral("vary_") + QString::fromStdString(v));
    grid->addWidget(r.vary, row, 0);
    grid->addWidget(r.low, row, 1);
    grid->addWidget(r.high, row, 2);
    connect(r.vary, &QCheckBox::toggled, this, [this] {
      updateEnabled();
      if (!filling_) Q_EMIT changed();
    });
    for (QDoubleSpinBox* b : {r.low, r.high})
      connect(b, &QDoubleSpinBox::valueChanged, this, [this] {
        if (!filling_) Q_EMIT changed();
      });
    rows_[v] = r;
    order_.push_back(v);
    ++row;
  }
  auto* note = new QLabel(tr("f_c and the ratios on a log scale; γ and the PM target it solves not together."));
  note->setToolTip(tr("The search maps each variable onto its bounds: f_c and the ratios logarithmically, γ, α and "
                      "the PM linearly. A varied PM keeps γ \"auto\" (solved for it), so γ cannot vary with it."));
  note->setWordWrap(true);
  column->addWidget(note);
  column->addStretch(1);
  return box;
}

QWidget* TuningSettingsForm::buildObjective() {
  auto* box = new QGroupBox(tr("Objective (from the sampled runs)"));
  auto* form = new QFormLayout(box);
  objective_ = new QComboBox;
  objective_->addItem(tr("Tracking: RMS tracking error"), QStringLiteral("tracking"));
  objective_->addItem(tr("Precision: error under measurement noise"), QStringLiteral("precision"));
  objective_->addItem(tr("Weighted: w·tracking + (1 − w)·precision, each relative to the start"), QStringLiteral("weighted"));
  precision_ = new QComboBox;
  precision_->addItem(tr("RMS"), QStringLiteral("rms"));
  precision_->addItem(tr("Max"), QStringLiteral("max"));
  weight_ = new QDoubleSpinBox;
  weight_->setRange(0.0, 1.0);
  weight_->setDecimals(2);
  weight_->setSingleStep(0.05);
  form->addRow(tr("Minimise"), objective_);
  form->addRow(tr("Precision error measured as"), precision_);
  form->addRow(tr("Tracking weight w"), weight_);
  seed_ = new QSpinBox;
  seed_->setRange(0, INT_MAX);
  seed_->setToolTip(tr("Seed of the search's sample: the same seed gives the same result."));
  budget_ = new QSpinBox;
  budget_->setRange(10, 1000000);
  budget_->setSingleStep(100);
  budget_->setToolTip(tr("Candidate designs evaluated, the starting design included; each is tuned, analysed and "
                         "simulated on the sampled loop."));
  form->addRow(tr("Seed"), seed_);
  form->addRow(tr("Budget [evaluations]"), budget_);
  connect(objective_, &QComboBox::currentIndexChanged, this, [this] {
    updateEnabled();
    if (!filling_) Q_EMIT changed();
  });
  return box;
}

QWidget* TuningSettingsForm::buildConstraints() {
  auto* box = new QGroupBox(tr("Constraints (from the loop)"));
  auto* grid = new QGridLayout(box);
  pmOn_ = new QCheckBox(tr("Phase margin ≥"));
  pm_ = new QDoubleSpinBox;
  pm_->setRange(0.0, 180.0);
  pm_->setDecimals(1);
  pm_->setSuffix(QStringLiteral(" °"));
  peakOn_ = new QCheckBox(tr("Peak sensitivity ≤"));
  peak_ = new QDoubleSpinBox;
  peak_->setRange(0.0, 40.0);
  peak_->setDecimals(1);
  peak_->setSuffix(QStringLiteral(" dB"));
  peakKind_ = new QComboBox;
  peakKind_->addItem(tr("|S_DF|, describing function"), QStringLiteral("peak_s_db"));
  peakKind_->addItem(tr("|S_∞|, closed-loop harmonics"), QStringLiteral("peak_s_inf_db"));
  noDivergence_ = new QCheckBox(tr("No divergence of the sampled runs (always required; listed in the results)"));
  baseLinear_ = new QCheckBox(tr("Base linear loop (γ = 1) stable"));
  hBeta_ = new QCheckBox(tr("H_β certifies the reset loop"));
  otherConstraints_ = new QLabel;
  otherConstraints_->setWordWrap(true);
  grid->addWidget(pmOn_, 0, 0);
  grid->addWidget(pm_, 0, 1);
  grid->addWidget(peakOn_, 1, 0);
  grid->addWidget(peak_, 1, 1);
  grid->addWidget(peakKind_, 1, 2);
  grid->addWidget(noDivergence_, 2, 0, 1, 3);
  grid->addWidget(baseLinear_, 3, 0, 1, 3);
  grid->addWidget(hBeta_, 4, 0, 1, 3);
  grid->addWidget(otherConstraints_, 5, 0, 1, 3);
  for (QCheckBox* c : {pmOn_, peakOn_, noDivergence_, baseLinear_, hBeta_})
    connect(c, &QCheckBox::toggled, this, [this] {
      updateEnabled();
      if (!filling_) Q_EMIT changed();
    });
  return box;
}

void TuningSettingsForm::setDesign(const Design& design) {
  design_ = design;
  filling_ = true;
  controller_->clear();
  for (const ControllerSpec& c : design.controllers)
    controller_->addItem(controllerLabel(c), QString::fromStdString(c.name));
  filling_ = false;
  if (design.tuning && design.find(design.tuning->controller)) {
    setSettings(*design.tuning);
    return;
  }
  std::string name = design.controllers.empty() ? std::string() : design.controllers.front().name;
  for (const ControllerSpec& c : design.controllers)
    if (structureOf(c).info().hasResetElement) name = c.name;
  TuningSettings defaults;
  defaults.controller = name;
  setSettings(defaults);
}

void TuningSettingsForm::showDefaultsFor(const std::string& controller) {
  TuningSettings s = settings();
  s.controller = controller;
  s.vary.clear();
  s.bounds.clear();
  setSettings(s);
}

void TuningSettingsForm::setSettings(const TuningSettings& s) {
  const ControllerSpec* spec = design_.find(s.controller);
  if (!spec) return;
  filling_ = true;
  controller_->setCurrentIndex(controller_->findData(QString::fromStdString(s.controller)));
  const std::vector<TuningVariable> vary = s.vary.empty() ? defaultVariables(*spec) : s.vary;
  // settings() lists the variables in the order they were given (the search's order), then the rest.
  order_ = vary;
  for (const TuningVariable& v : tuningVariableNames())
    if (std::find(order_.begin(), order_.end(), v) == order_.end()) order_.push_back(v);
  for (auto& [v, r] : rows_) {
    const bool ok = structureOf(*spec).tuningVariable(v) != nullptr;
    r.vary->setEnabled(ok);
    r.vary->setChecked(ok && std::find(vary.begin(), vary.end(), v) != vary.end());
    const auto given = s.bounds.find(v);
    const VariableBounds b = given != s.bounds.end() ? given->second
                             : ok                    ? defaultBounds(v, *spec, design_)
                                                     : VariableBounds{};
    r.low->setValue(b.low);
    r.high->setValue(b.high);
  }
  objective_->setCurrentIndex(objective_->findData(QString::fromLatin1(toString(s.objective))));
  precision_->setCurrentIndex(precision_->findData(QString::fromLatin1(toString(s.precision))));
  weight_->setValue(s.trackingWeight);
  seed_->setValue(static_cast<int>(std::min<std::uint64_t>(s.seed, INT_MAX)));
  budget_->setValue(s.budget);

  const std::vector<TuningConstraint> constraints = s.constraints.empty() ? defaultConstraints() : s.constraints;
  pmOn_->setChecked(false);
  peakOn_->setChecked(false);
  for (QCheckBox* c : {noDivergence_, baseLinear_, hBeta_}) c->setChecked(false);
  pm_->setValue(40.0);
  peak_->setValue(6.0);
  other_.clear();
  for (const TuningConstraint& c : constraints) {
    if (c.quantity == ConstraintQuantity::PhaseMargin && c.sense == ConstraintSense::AtLeast && !pmOn_->isChecked()) {
      pmOn_->setChecked(true);
      pm_->setValue(c.limit);
    } else if ((c.quantity == ConstraintQuantity::PeakSensitivity || c.quantity == ConstraintQuantity::PeakPseudoSensitivity) &&
               c.sense == ConstraintSense::AtMost && !peakOn_->isChecked()) {
      peakOn_->setChecked(true);
      peak_->setValue(c.limit);
      peakKind_->setCurrentIndex(peakKind_->findData(QString::fromLatin1(quantityName(c.quantity))));
    } else if (c.quantity == ConstraintQuantity::NoDivergence) {
      noDivergence_->setChecked(true);
    } else if (c.quantity == ConstraintQuantity::BaseLinearStable) {
      baseLinear_->setChecked(true);
    } else if (c.quantity == ConstraintQuantity::HBeta) {
      hBeta_->setChecked(true);
    } else {
      other_.push_back(c);
    }
  }
  QStringList others;
  for (const TuningConstraint& c : other_) others << QString::fromStdString(toString(c));
  otherConstraints_->setText(others.isEmpty() ? QString() : tr("Also, from the design file: %1").arg(others.join(QStringLiteral(", "))));
  otherConstraints_->setVisible(!others.isEmpty());
  filling_ = false;
  updateEnabled();
}

TuningSettings TuningSettingsForm::settings() const {
  TuningSettings s;
  s.controller = controller_->currentData().toString().toStdString();
  for (const TuningVariable& v : order_) {
    const VariableRow& r = rows_.at(v);
    if (!r.vary->isEnabled() || !r.vary->isChecked()) continue;
    s.vary.push_back(v);
    s.bounds[v] = {r.low->value(), r.high->value()};
  }
  s.objective = parseTuningObjective(objective_->currentData().toString().toStdString());
  s.precision = parsePrecisionMeasure(precision_->currentData().toString().toStdString());
  s.trackingWeight = weight_->value();
  if (pmOn_->isChecked()) s.constraints.push_back({ConstraintQuantity::PhaseMargin, ConstraintSense::AtLeast, pm_->value()});
  if (peakOn_->isChecked())
    s.constraints.push_back({peakKind_->currentIndex() == 0 ? ConstraintQuantity::PeakSensitivity
                                                             : ConstraintQuantity::PeakPseudoSensitivity,
                             ConstraintSense::AtMost, peak_->value()});
  if (noDivergence_->isChecked()) s.constraints.push_back({ConstraintQuantity::NoDivergence, ConstraintSense::Holds, 0.0});
  if (baseLinear_->isChecked()) s.constraints.push_back({ConstraintQuantity::BaseLinearStable, ConstraintSense::Holds, 0.0});
  if (hBeta_->isChecked()) s.constraints.push_back({ConstraintQuantity::HBeta, ConstraintSense::Holds, 0.0});
  s.constraints.insert(s.constraints.end(), other_.begin(), other_.end());
  // An empty list would mean the default constraints: with none ticked, only the one that always holds.
  if (s.constraints.empty()) s.constraints.push_back({ConstraintQuantity::NoDivergence, ConstraintSense::Holds, 0.0});
  s.seed = static_cast<std::uint64_t>(seed_->value());
  s.budget = budget_->value();
  return s;
}

void TuningSettingsForm::updateEnabled() {
  for (auto& [v, r] : rows_) {
    const bool on = r.vary->isEnabled() && r.vary->isChecked();
    r.low->setEnabled(on);
    r.high->setEnabled(on);
  }
  const bool weighted = objective_->currentData().toString() == QStringLiteral("weighted");
  weight_->setEnabled(weighted);
  precision_->setEnabled(objective_->currentData().toString() != QStringLiteral("tracking"));
  pm_->setEnabled(pmOn_->isChecked());
  peak_->setEnabled(peakOn_->isChecked());
  peakKind_->setEnabled(peakOn_->isChecked());
}

}  // namespace resetlab::ui
