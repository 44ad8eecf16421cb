// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/structure_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <cmath>

#include "figures/display_format.hpp"
#include "figures/structure_names.hpp"
#include "window/block_diagram_view.hpp"
#include "window/controller_edit.hpp"
#include "window/slider_spin.hpp"

namespace resetlab::ui {

namespace {

// The window's own form of C_s (shapingLead), whose corner the slider sets.
bool isWindowShapingFilter(const TransferFunction& g) {
  const double corner = shapingCornerHz(g);
  return std::isfinite(corner) && g == shapingLead(corner);
}

}  // namespace

StructurePanel::StructurePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("Structure"), this));
  structure_ = new QComboBox(this);
  for (ControllerKind k : choosableStructures()) structure_->addItem(structureName(k), static_cast<int>(k));
  structure_->setToolTip(tr("The controller's structure, every one the chain e → C_pre → [R ∥ C_par] → C_pos → u "
                            "with a reset element R (none for the PID). Switching keeps f_c, the phase margin and "
                            "the ratios; a general reset chain is edited in its design file."));
  row->addWidget(structure_, 1);
  layout->addLayout(row);
  connect(structure_, &QComboBox::activated, this, [this](int index) {
    const QVariant kind = structure_->itemData(index);
    if (kind.isValid()) emitEdit(Parameter::Structure, kind.toInt(), true);
  });
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  summary_->setStyleSheet(QStringLiteral("color: #555;"));
  layout->addWidget(summary_);

  diagram_ = new BlockDiagramView(this);
  layout->addWidget(diagram_);

  placementRow_ = new QWidget(this);
  auto* placementLayout = new QHBoxLayout(placementRow_);
  placementLayout->setContentsMargins(0, 0, 0, 0);
  placementLayout->addWidget(new QLabel(tr("Σ_r"), placementRow_));
  placement_ = new QComboBox(placementRow_);
  placement_->addItem(tr("before Σ_nr (eq. rpid1)"));
  placement_->addItem(tr("after Σ_nr"));
  placement_->setToolTip(tr("Where the reset element Σ_r sits. Before Σ_nr (the paper): it resets on the zero "
                            "crossings of e. After: it resets on those of Σ_nr e; the same describing function, "
                            "other harmonics and another reset instant."));
  placementLayout->addWidget(placement_, 1);
  layout->addWidget(placementRow_);
  connect(placement_, &QComboBox::activated, this, [this](int index) { emitEdit(Parameter::PlacementAfter, index, true); });

  addControl(tr("CgLp ∠"), 1.0, 80.0, false, 1, QStringLiteral("°"), Parameter::CglpPhaseDeg,
             tr("The CgLp's describing-function phase at ω_c: with γ automatic, γ is solved for it and the PID's "
                "linear lead supplies the rest of the phase margin."));
  addControl(tr("ω_c/ω_r"), 1.0, 50.0, true, 2, QString(), Parameter::ResetRatio,
             tr("CgLp: ω_r = ω_c / ratio is the corner of its lead (s/ω_r + 1); the GFORE's corner is αω_r."));
  addControl(tr("ω_t/ω_c"), 1.0, 100.0, true, 2, QString(), Parameter::TamingRatio,
             tr("CgLp: the taming pole ω_t = ratio · ω_c of its lead (s/ω_r + 1)/(s/ω_t + 1)."));
  addControl(tr("p"), 0.0, 1.0, false, 3, QString(), Parameter::PciWeight,
             tr("PCI weight p: the integrator is p[1/s]₀ + (1 − p)/s, a Clegg path reset to zero next to a linear "
                "one. p = 0 is the linear PID, p = 1 the Clegg integrator."));

  shaping_ = new QCheckBox(tr("Shaping filter C_s in the reset trigger"), this);
  shaping_->setToolTip(tr("R resets when C_s·v crosses zero instead of v. The window's C_s is the lead "
                          "(s/ω_s + 1)/(s/(10ω_s) + 1): it advances the reset instant and can remove the extra resets "
                          "per period that spoil the describing function's prediction."));
  layout->addWidget(shaping_);
  connect(shaping_, &QCheckBox::toggled, this, [this](bool on) { emitEdit(Parameter::ShapingFilter, on ? 1.0 : 0.0, true); });
  addControl(tr("f_s"), 1.0, 2000.0, true, 1, tr(" Hz"), Parameter::ShapingCornerHz,
             tr("Corner f_s = ω_s/2π of the shaping filter (s/ω_s + 1)/(s/(10ω_s) + 1). Moving it replaces a filter "
                "read from the design file by this form."));
  shapingNote_ = new QLabel(this);
  shapingNote_->setWordWrap(true);
  shapingNote_->setStyleSheet(QStringLiteral("color: #555;"));
  shapingNote_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(shapingNote_);
}

SliderSpin* StructurePanel::addControl(const QString& label, double lo, double hi, bool log, int decimals,
                                       const QString& suffix, Parameter p, const QString& help) {
  auto* control = addSliderSpin(static_cast<QBoxLayout*>(layout()), label, lo, hi,
                                log ? SliderSpin::Scale::Log : SliderSpin::Scale::Linear, decimals, suffix, help, this);
  connect(control, &SliderSpin::edited, this, [this, p](double v) { emitEdit(p, v, false); });
  connect(control, &SliderSpin::editFinished, this, &StructurePanel::editFinished);
  controls_[p] = control;
  return control;
}

void StructurePanel::emitEdit(Parameter p, double value, bool finished) {
  if (updating_ || controller_.empty()) return;
  Q_EMIT edited(ParameterKey{p, controller_}, value);
  if (finished) Q_EMIT editFinished();
}

SliderSpin* StructurePanel::control(Parameter p) const {
  const auto it = controls_.find(p);
  return it == controls_.end() ? nullptr : it->second;
}

void StructurePanel::showController(const ControllerSpec& spec, const ControllerResult* tuned, const QColor& accent,
                                    const QString& unavailable) {
  updating_ = true;
  controller_ = spec.name;
  // A general chain is shown as it is, not chosen.
  const int general = structure_->findData(static_cast<int>(ControllerKind::Reset));
  if (spec.kind == ControllerKind::Reset && general < 0)
    structure_->addItem(tr("General reset chain (from the file)"), static_cast<int>(ControllerKind::Reset));
  structure_->setCurrentIndex(structure_->findData(static_cast<int>(spec.kind)));
  structure_->setEnabled(appliesTo(Parameter::Structure, spec));
  if (spec.kind != ControllerKind::Reset && general >= 0) structure_->removeItem(general);
  summary_->setText(structureSummary(spec.kind));

  placementRow_->setVisible(appliesTo(Parameter::PlacementAfter, spec));
  placement_->setCurrentIndex(spec.placement == ResetPlacement::AfterLinearPart ? 1 : 0);
  for (auto& [p, control] : controls_) control->setVisible(appliesTo(p, spec));
  controls_[Parameter::CglpPhaseDeg]->setValue(spec.cglpPhaseDeg);
  controls_[Parameter::CglpPhaseDeg]->setEnabled(!spec.gamma);
  controls_[Parameter::CglpPhaseDeg]->setToolTip(spec.gamma ? tr("γ is fixed: the CgLp's phase follows from it.") : QString());
  controls_[Parameter::ResetRatio]->setValue(spec.resetRatio);
  controls_[Parameter::TamingRatio]->setValue(spec.tamingRatio);
  controls_[Parameter::PciWeight]->setValue(spec.pciWeight);

  const bool shapable = appliesTo(Parameter::ShapingFilter, spec);
  shaping_->setVisible(shapable);
  shaping_->setChecked(spec.shapingFilter.has_value());
  SliderSpin* corner = controls_[Parameter::ShapingCornerHz];
  corner->setVisible(shapable && spec.shapingFilter);
  QString note;
  if (spec.shapingFilter) {
    corner->setValue(shapingCornerHz(*spec.shapingFilter));
    if (!isWindowShapingFilter(*spec.shapingFilter))
      note = tr("C_s(s) = %1, order %2, from the design file; f_s shows its lowest zero.")
                 .arg(displayTransferFunction(*spec.shapingFilter, 3))
                 .arg(spec.shapingFilter->order());
  }
  shapingNote_->setText(note);
  shapingNote_->setVisible(shapable && !note.isEmpty());

  if (tuned && tuned->spec == spec && tuned->ok()) diagram_->setController(tuned->controller, accent);
  else if (tuned && tuned->spec == spec) diagram_->showMessage(tr("%1 cannot be tuned: %2").arg(QString::fromStdString(spec.label), QString::fromStdString(*tuned->error)));
  else diagram_->showMessage(unavailable.isEmpty() ? tr("Tuning…") : unavailable);
  updating_ = false;
}

}  // namespace resetlab::ui
