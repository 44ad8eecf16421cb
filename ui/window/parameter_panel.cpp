// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/parameter_panel.hpp"

#include <QCheckBox>
#include <QSignalBlocker>
#include <algorithm>
#include <QComboBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>
#include <filesystem>
#include <limits>

#include "figures/figure_helpers.hpp"
#include "figures/plot_style.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/plant/vector_fit.hpp"
#include "resetlab/study/stage_description.hpp"
#include "resetlab/structures/structure_registry.hpp"
#include "window/document.hpp"
#include "window/session.hpp"
#include "window/slider_spin.hpp"
#include "window/structure_panel.hpp"

namespace resetlab::ui {

ParameterPanel::ParameterPanel(Session* session, QWidget* parent) : QWidget(parent), session_(session) {
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(buildControllerGroup());

  auto* crossoverGroup = new QGroupBox(tr("Crossover f_c"), this);
  crossoverGroup->setToolTip(tr("The crossover frequency of each controller: its Kp makes |L_DF(jω_c)| = 1."));
  crossoverLayout_ = new QVBoxLayout(crossoverGroup);
  layout->addWidget(crossoverGroup);

  layout->addWidget(buildStageGroup());
  layout->addWidget(buildScenarioGroup());

  auto* shownGroup = new QGroupBox(tr("Shown controllers"), this);
  shownLayout_ = new QVBoxLayout(shownGroup);
  layout->addWidget(shownGroup);
  layout->addStretch(1);
  if (session_) connectSession();
}

void ParameterPanel::connectSession() {
  Document* document = session_->document();
  connect(this, &ParameterPanel::edited, document,
          [document](const ParameterKey& key, const ParameterValue& value) { document->edit(key, value); });
  connect(this, &ParameterPanel::editFinished, document, &Document::endEditGroup);
  connect(session_, &Session::designChanged, this, [this] { setDesign(session_->document()->design()); });
  connect(session_, &Session::resultShown, this, &ParameterPanel::showResult);
  connect(session_, &Session::shownChanged, this, &ParameterPanel::showShown);
  setDesign(document->design());
  if (session_->currentResult()) showResult();
}

void ParameterPanel::showResult() {
  const LiveResult& result = *session_->currentResult();
  setStudy(result.study, result.error ? QString::fromStdString(*result.error) : QString());
  if (result.error) return;
  setStageResult(*result.study);
}

void ParameterPanel::showShown() {
  const std::vector<std::string>& names = session_->shownControllers();
  for (auto& [name, box] : shown_) {
    const QSignalBlocker quiet(box);
    box->setChecked(std::find(names.begin(), names.end(), name) != names.end());
  }
}

SliderSpin* ParameterPanel::addControl(QVBoxLayout* layout, const QString& label, double lo, double hi, bool log,
                                       int decimals, const QString& suffix, const std::string& key, const QString& help) {
  auto* control = addSliderSpin(layout, label, lo, hi, log ? SliderSpin::Scale::Log : SliderSpin::Scale::Linear, decimals,
                                suffix, help, this);
  connect(control, &SliderSpin::edited, this, [this, key](double v) {
    if (!updating_) Q_EMIT edited(ParameterKey{key, std::string()}, v);
  });
  connect(control, &SliderSpin::editFinished, this, &ParameterPanel::editFinished);
  return control;
}

QWidget* ParameterPanel::buildControllerGroup() {
  auto* group = new QGroupBox(tr("Controller"), this);
  auto* layout = new QVBoxLayout(group);
  auto* choice = new QHBoxLayout;
  controllerCombo_ = new QComboBox(group);
  controllerCombo_->setToolTip(tr("The controller whose structure and parameters the controls below edit."));
  choice->addWidget(controllerCombo_, 1);
  auto* add = new QToolButton(group);
  add->setText(tr("Add…"));
  add->setToolTip(tr("Add a controller: choose its structure and name (Controller ▸ Add controller…)."));
  connect(add, &QToolButton::clicked, this, &ParameterPanel::addControllerRequested);
  choice->addWidget(add);
  auto* remove = new QToolButton(group);
  remove->setText(tr("Remove"));
  remove->setToolTip(tr("Remove the controller being edited from the design (undo brings it back)."));
  connect(remove, &QToolButton::clicked, this, [this] {
    if (!selectedController().empty()) Q_EMIT removeControllerRequested(selectedController());
  });
  choice->addWidget(remove);
  layout->addLayout(choice);
  connect(controllerCombo_, &QComboBox::currentIndexChanged, this, [this] { showSelected(); });
  structure_ = new StructurePanel(group);
  layout->addWidget(structure_);
  connect(structure_, &StructurePanel::edited, this, &ParameterPanel::edited);
  connect(structure_, &StructurePanel::editFinished, this, &ParameterPanel::editFinished);
  return group;
}

QWidget* ParameterPanel::buildStageGroup() {
  auto* frame = new QWidget(this);
  auto* outer = new QVBoxLayout(frame);
  outer->setContentsMargins(0, 0, 0, 0);
  auto* toggle = new QToolButton(frame);
  toggle->setText(tr("Stage P(s) = e^(−sτ)/(m s² + c s + k) or measured"));
  toggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  toggle->setArrowType(Qt::DownArrow);
  toggle->setCheckable(true);
  toggle->setChecked(true);
  toggle->setAutoRaise(true);
  toggle->setToolTip(tr("Show or hide the stage parameters."));
  outer->addWidget(toggle);
  auto* body = new QGroupBox(frame);
  auto* layout = new QVBoxLayout(body);
  stageNote_ = new QLabel(body);
  stageNote_->setWordWrap(true);
  stageNote_->setStyleSheet(QStringLiteral("color: #555;"));
  layout->addWidget(stageNote_);
  auto* basisRow = new QHBoxLayout;
  basisRow->addWidget(new QLabel(tr("Analyse on"), body));
  stageBasis_ = new QComboBox(body);
  stageBasis_->addItem(tr("the model"));
  stageBasis_->addItem(tr("the measured FRF"));
  stageBasis_->setToolTip(tr("What tuning, loop metrics, stability and harmonics use: the mass-spring-damper model, "
                             "or the measured FRF interpolated between its points (no extrapolation). The time domain "
                             "always simulates a model: for data, the one fitted to them. Switching to the model "
                             "takes the fitted values."));
  basisRow->addWidget(stageBasis_, 1);
  layout->addLayout(basisRow);
  connect(stageBasis_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (!updating_) Q_EMIT stageBasisChosen(index == 1);
  });
  auto* import = new QPushButton(tr("Import measured FRF…"), body);
  import->setToolTip(tr("Read a measured stage FRF (CSV hz,re,im or hz,mag_db,phase_deg, as `resetlab frf` writes "
                        "it) and analyse the design on it."));
  connect(import, &QPushButton::clicked, this, &ParameterPanel::importFrfRequested);
  layout->addWidget(import);
  designControls_[kModelOrder] =
      addControl(layout, tr("model order"), 0.0, kMaxModelOrder, false, 0, QString(), kModelOrder,
                 tr("The order of the full-order model fitted to the measured FRF, which the time domain, the "
                    "identification and the tuner simulate (DESIGN §3.17). 0: auto, the lowest order whose error "
                    "in the crossover band meets plant.model_error_db. The Stage tab draws the model over the data."));
  designControls_[kModelOrder]->spinBox()->setSpecialValueText(tr("auto"));
  designControls_[kMass] = addControl(layout, tr("m"), 0.05, 50.0, true, 3, tr(" kg"), kMass,
                                       tr("Moving mass m of the Lorentz-actuated stage (kg)."));
  designControls_[kDamping] = addControl(layout, tr("c"), 0.1, 5000.0, true, 2, tr(" N·s/m"), kDamping,
                                          tr("Viscous damping c of the stage (N·s/m)."));
  designControls_[kDamping]->setSpinRange(0.0, 5000.0);
  designControls_[kStiffness] = addControl(layout, tr("k"), 100.0, 1.0e7, true, 0, tr(" N/m"), kStiffness,
                                            tr("Stiffness k of the flexure guiding the stage (N/m); the resonance "
                                               "is √(k/m)/2π. 0 is a free mass."));
  designControls_[kStiffness]->setSpinRange(0.0, 1.0e7);
  designControls_[kDelayMs] =
      addControl(layout, tr("τ"), 0.0, 2.0, false, 3, tr(" ms"), kDelayMs,
                 tr("Transport delay τ of the stage, P(s)·e^(−sτ): on a measured FRF it adds to the delay the data "
                    "hold. The sampled loop realises it as whole samples plus a first-order fractional-delay "
                    "interpolation."));
  stageSummary_ = new QLabel(body);
  layout->addWidget(stageSummary_);
  stageFit_ = new QLabel(body);
  stageFit_->setWordWrap(true);
  stageFit_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(stageFit_);
  outer->addWidget(body);
  connect(toggle, &QToolButton::toggled, body, [toggle, body](bool open) {
    body->setVisible(open);
    toggle->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
  });
  return frame;
}

QWidget* ParameterPanel::buildScenarioGroup() {
  auto* group = new QGroupBox(tr("Scenario"), this);
  group->setToolTip(tr("The time-domain experiments every controller is simulated on."));
  auto* layout = new QVBoxLayout(group);
  designControls_[kSettleTime] =
      addControl(layout, tr("settle"), 0.0, 1.0, false, 3, tr(" s"), kSettleTime,
                 tr("Rest after the last move of the triangular reference. It is simulated and plotted, but in no "
                    "metric: the RMS and max tracking errors run from the end of the first move to the end of the "
                    "last. Default 0.05 s."));
  designControls_[kSensorResolutionNm] =
      addControl(layout, tr("sensor q_s"), 0.0, 100.0, false, 3, tr(" nm"), kSensorResolutionNm,
                 tr("Encoder resolution: the measured position is q_s·round((y + n)/q_s) (DESIGN §3.17). 0: exact."));
  designControls_[kForceLimit] =
      addControl(layout, tr("force limit"), 0.0, 100.0, false, 2, tr(" N"), kForceLimit,
                 tr("The amplifier saturates the force at ±u_max. 0: no limit."));
  designControls_[kDacBits] =
      addControl(layout, tr("DAC bits"), 0.0, 24.0, false, 0, QString(), kDacBits,
                 tr("The DAC quantises the force over ±u_max in steps of 2u_max/2^bits (needs a force limit). 0: none."));
  designControls_[kComputationDelay] =
      addControl(layout, tr("computation"), 0.0, 10.0, false, 0, tr(" samples"), kComputationDelay,
                 tr("Whole samples between the controller's input and its output reaching the DAC, before the plant "
                    "delay. 0: none."));
  return group;
}

void ParameterPanel::rebuildControllerRows(const Design& design) {
  for (auto& [name, control] : crossovers_) delete control;
  for (auto& [name, box] : shown_) delete box;
  crossovers_.clear();
  shown_.clear();
  names_.clear();
  const std::string previous = selectedController();
  controllerCombo_->clear();
  for (const ControllerSpec& c : design.controllers) {
    names_.push_back(c.name);
    controllerCombo_->addItem(controllerLabel(c), QString::fromStdString(c.name));
    const ParameterDescriptor* f = structureOf(c).parameter("crossover_hz");
    auto* control = new SliderSpin(controllerLabel(c), f->sliderLow, f->sliderHigh, SliderSpin::Scale::Log, f->decimals,
                                   tr(" Hz"), this);
    control->setHelp(tr("%1: %2").arg(controllerLabel(c), QString::fromStdString(f->description)));
    crossoverLayout_->addWidget(control);
    const std::string name = c.name;
    connect(control, &SliderSpin::edited, this, [this, name](double v) {
      if (!updating_) Q_EMIT edited(ParameterKey{"crossover_hz", name}, v);
    });
    connect(control, &SliderSpin::editFinished, this, &ParameterPanel::editFinished);
    crossovers_[name] = control;
    auto* box = new QCheckBox(controllerLabel(c), this);
    box->setChecked(true);
    box->setToolTip(tr("Show %1's curves and metrics (the design is unchanged).").arg(controllerLabel(c)));
    connect(box, &QCheckBox::toggled, this, [this] {
      if (!session_) return;
      std::vector<std::string> names;
      for (const std::string& n : names_)
        if (shown_.at(n)->isChecked()) names.push_back(n);
      session_->setShownControllers(names);
    });
    shownLayout_->addWidget(box);
    shown_[name] = box;
  }
  const int keep = controllerCombo_->findData(QString::fromStdString(previous));
  // Start on the first controller with a reset element: it has the most to edit.
  int first = 0;
  for (std::size_t i = 0; i < design.controllers.size(); ++i)
    if (structureOf(design.controllers[i]).info().hasResetElement) {
      first = static_cast<int>(i);
      break;
    }
  controllerCombo_->setCurrentIndex(keep >= 0 ? keep : first);
}

void ParameterPanel::setDesign(const Design& design) {
  updating_ = true;
  std::vector<std::string> names;
  for (const ControllerSpec& c : design.controllers) names.push_back(c.name);
  design_ = design;
  if (names != names_) {
    rebuildControllerRows(design);
    if (session_) showShown();
  }
  for (const ControllerSpec& c : design.controllers) {
    crossovers_[c.name]->setValue(c.crossoverHz);
    const int i = controllerCombo_->findData(QString::fromStdString(c.name));
    if (i >= 0) controllerCombo_->setItemText(i, controllerLabel(c));
  }
  const PlantSpec& stage = design.plant;
  const bool measured = stage.kind == PlantKind::MeasuredFrf;
  designControls_[kMass]->setValue(stage.model.mass);
  designControls_[kDamping]->setValue(stage.model.damping);
  designControls_[kStiffness]->setValue(stage.model.stiffness);
  designControls_[kDelayMs]->setValue(stage.delay * 1e3);
  designControls_[kSettleTime]->setValue(design.scenario.trajectory.settle);
  designControls_[kModelOrder]->setValue(stage.modelOrder.value_or(0));
  designControls_[kModelOrder]->setEnabled(measured && stage.timeDomainModel != TimeDomainModel::Given);
  designControls_[kSensorResolutionNm]->setValue(design.scenario.rig.sensorResolution * 1e9);
  designControls_[kForceLimit]->setValue(design.scenario.rig.forceLimit);
  designControls_[kDacBits]->setValue(design.scenario.rig.dacBits);
  designControls_[kComputationDelay]->setValue(design.scenario.rig.computationDelay);
  structure_->setDefaultDfAmplitude(design.scenario.identification.amplitude);
  for (const std::string& p : {kMass, kDamping, kStiffness}) {
    designControls_[p]->setEnabled(!measured);
    designControls_[p]->setToolTip(measured ? tr("The fitted model of the measured FRF (the time domain simulates it); "
                                                 "analyse on the model to edit it.")
                                            : QString());
  }
  stageBasis_->setCurrentIndex(measured ? 1 : 0);
  stageBasis_->setEnabled(stage.frf != nullptr);
  const MassSpringDamper& p = stage.model;
  const MassSpringDamper fitted = defaultStage();
  if (measured)
    stageNote_->setText(tr("Measured FRF %1: %2 points, %3–%4 Hz.")
                            .arg(QString::fromStdString(std::filesystem::path(stage.frfFile).filename().string()))
                            .arg(stage.frf->omega.size())
                            .arg(QString::fromStdString(formatNumber(radPerSecToHz(stage.frf->omega.front()))),
                                 QString::fromStdString(formatNumber(radPerSecToHz(stage.frf->omega.back())))));
  else if (isDefaultStage(stage))
    stageNote_->setText(tr("Default stage: a fitted stand-in. The paper gives no numbers; these are chosen "
                           "so that its tuning rules return its gains (Kp ≈ 9.24e5 for A, 1.74e6 for B)."));
  else
    stageNote_->setText(tr("The design's own stage model, not the paper's default stand-in (m = %1 kg, c = %2 N·s/m, "
                           "k = %3 N/m).")
                            .arg(QString::fromStdString(formatNumber(fitted.mass)),
                                 QString::fromStdString(formatNumber(fitted.damping)),
                                 QString::fromStdString(formatNumber(fitted.stiffness))));
  if (!measured && p.mass > 0 && p.stiffness >= 0 && p.damping >= 0)
    stageSummary_->setText(tr("Resonance %1 Hz, ζ = %2")
                               .arg(radPerSecToHz(p.naturalFrequency()), 0, 'f', 1)
                               .arg(p.stiffness > 0 ? p.dampingRatio() : 0.0, 0, 'g', 3));
  else if (measured)
    stageSummary_->clear();
  updating_ = false;
  showSelected();
}

void ParameterPanel::setStageResult(const StudyResult& study) {
  const PlantSpec& stage = study.design.plant;
  if (stage.kind == PlantKind::MeasuredFrf && study.fit) {
    updating_ = true;
    designControls_[kMass]->setValue(study.fit->model.mass);
    designControls_[kDamping]->setValue(study.fit->model.damping);
    designControls_[kStiffness]->setValue(study.fit->model.stiffness);
    updating_ = false;
  }
  QStringList lines;
  if (stage.frf) {
    for (const std::string& line : describeStage(study)) {
      if (line.rfind("Plant: ", 0) != 0) lines << QString::fromStdString(line);
    }
    if (stage.kind == PlantKind::MassSpringDamper && study.fit)
      lines << tr("The model was taken from the measured FRF; its fit there: %1 kg, %2 N·s/m, %3 N/m, delay %4 ms.")
                   .arg(study.fit->model.mass, 0, 'g', 4)
                   .arg(study.fit->model.damping, 0, 'g', 4)
                   .arg(study.fit->model.stiffness, 0, 'g', 4)
                   .arg(study.fit->delay * 1e3, 0, 'g', 3);
  } else if (study.simulated && study.simulated->delay > 0.0) {
    lines << QString::fromStdString(describeDelayRealisation(study.simulated->delay, study.design.samplingHz));
  }
  stageFit_->setText(lines.join(QLatin1Char('\n')));
  stageFit_->setVisible(!lines.isEmpty());
}

void ParameterPanel::showSelected() {
  const ControllerSpec* c = design_.find(selectedController());
  if (!c) return;
  updating_ = true;
  const ControllerResult* tuned = study_ ? study_->find(c->name) : nullptr;
  int index = 0;
  for (std::size_t i = 0; i < design_.controllers.size(); ++i)
    if (design_.controllers[i].name == c->name) index = static_cast<int>(i);
  structure_->showController(*c, tuned, controllerColor(c->name, index), studyError_);
  updating_ = false;
}

void ParameterPanel::setStudy(std::shared_ptr<const StudyResult> study, const QString& error) {
  study_ = std::move(study);
  studyError_ = error.isEmpty() ? QString() : tr("The design cannot be computed: %1").arg(error);
  showSelected();
}

void ParameterPanel::selectController(const std::string& name) {
  const int i = controllerCombo_->findData(QString::fromStdString(name));
  if (i >= 0) controllerCombo_->setCurrentIndex(i);
}

std::string ParameterPanel::selectedController() const {
  return controllerCombo_->currentData().toString().toStdString();
}

SliderSpin* ParameterPanel::crossoverControl(const std::string& controller) const {
  const auto it = crossovers_.find(controller);
  return it == crossovers_.end() ? nullptr : it->second;
}

SliderSpin* ParameterPanel::control(const std::string& key) const { return structure_->control(key); }

QCheckBox* ParameterPanel::autoBox(const std::string& key) const { return structure_->autoBox(key); }

QComboBox* ParameterPanel::choiceBox(const std::string& key) const { return structure_->choiceBox(key); }

SliderSpin* ParameterPanel::designControl(const std::string& key) const {
  const auto it = designControls_.find(key);
  return it == designControls_.end() ? nullptr : it->second;
}

}  // namespace resetlab::ui
