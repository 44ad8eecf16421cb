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
#include "resetlab/study/stage_description.hpp"
#include "window/document.hpp"
#include "window/session.hpp"
#include "window/slider_spin.hpp"
#include "window/structure_panel.hpp"

namespace resetlab::ui {

namespace {


}  // namespace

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
  connect(this, &ParameterPanel::edited, document, [this, document](const ParameterKey& key, double value) {
    document->edit(key, value, solvedGamma(key.controller));
  });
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
  std::map<std::string, double> gammas;
  for (const ControllerResult& c : result.study->controllers)
    if (c.gamma) gammas[c.spec.name] = *c.gamma;
  setSolvedGammas(gammas);
}

void ParameterPanel::showShown() {
  const std::vector<std::string>& names = session_->shownControllers();
  for (auto& [name, box] : shown_) {
    const QSignalBlocker quiet(box);
    box->setChecked(std::find(names.begin(), names.end(), name) != names.end());
  }
}

SliderSpin* ParameterPanel::addControl(QVBoxLayout* layout, const QString& label, double lo, double hi, bool log,
                                       int decimals, const QString& suffix, Parameter p, const QString& help) {
  auto* control = addSliderSpin(layout, label, lo, hi, log ? SliderSpin::Scale::Log : SliderSpin::Scale::Linear, decimals,
                                suffix, help, this);
  connect(control, &SliderSpin::edited, this, [this, p](double v) {
    if (updating_) return;
    const std::string controller = isDesignParameter(p) ? std::string() : selectedController();
    if (!isDesignParameter(p) && controller.empty()) return;
    Q_EMIT edited(ParameterKey{p, controller}, v);
  });
  connect(control, &SliderSpin::editFinished, this, &ParameterPanel::editFinished);
  return control;
}

QWidget* ParameterPanel::buildControllerGroup() {
  auto* group = new QGroupBox(tr("Controller"), this);
  auto* layout = new QVBoxLayout(group);
  auto* choice = new QHBoxLayout;
  controllerCombo_ = new QComboBox(group);
  controllerCombo_->setToolTip(tr("The controller whose structure, γ, α, phase margin and frequency ratios the controls "
                                  "below edit."));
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

  gamma_ = addControl(layout, tr("γ"), -0.99, 1.0, false, 3, QString(), Parameter::Gamma,
                      tr("Reset factor γ of the reset element Σ_r (A_ρ = γ): when the error e crosses zero the "
                         "reset state jumps to x_r⁺ = γ·x_r. γ = 1 is the base linear lag (no reset), γ = 0 full "
                         "reset, γ → −1 extreme reset. The further γ is from 1, the more phase lead and the more "
                         "nonlinearity (higher harmonics). Moving it fixes γ (switches \"auto\" off)."));
  gammaAuto_ = new QCheckBox(tr("auto: solve γ for the phase margin"), group);
  gammaAuto_->setToolTip(tr("On: γ ∈ (−1, 1) is solved so that ∠L_DF(jω_c) = −180° + the target phase margin "
                            "(the paper's tuning of Controllers A and B). Off: γ stays at the slider's value and the "
                            "phase margin follows from it."));
  layout->addWidget(gammaAuto_);
  connect(gammaAuto_, &QCheckBox::toggled, this, [this](bool on) {
    if (updating_) return;
    Q_EMIT edited(ParameterKey{Parameter::GammaAuto, selectedController()}, on ? 1.0 : 0.0);
    Q_EMIT editFinished();
  });
  alpha_ = addControl(layout, tr("α"), 0.1, 2.0, false, 3, QString(), Parameter::Alpha,
                      tr("Corner correction α: Σ_r = 1/(s/(αω_d) + 1). Reset moves the corner of the first-order "
                         "reset element's describing function (the paper's cutoff ratio, Fig. 4); α compensates "
                         "it. The paper uses α = 0.7."));
  phaseMargin_ = addControl(layout, tr("PM"), 5.0, 85.0, false, 1, QStringLiteral("°"), Parameter::PhaseMarginDeg,
                            tr("Target phase margin 180° + ∠L_DF(jω_c). The PID's lead and the Reset PID's "
                               "automatic γ are tuned for it; the paper uses 45°."));
  integratorRatio_ = addControl(layout, tr("ω_c/ω_i"), 1.0, 100.0, true, 2, QString(), Parameter::IntegratorRatio,
                                tr("Integrator corner ω_i = ω_c / ratio in the factor (1 + ω_i/s). The paper uses 10."));
  derivativeRatio_ = addControl(layout, tr("ω_c/ω_d"), 1.0, 50.0, true, 2, QString(), Parameter::DerivativeRatio,
                                tr("Reset PID: derivative corner ω_d = ω_c / ratio in the factor (1 + s/ω_d); "
                                   "the reset element's corner is αω_d. The paper uses 5."));
  lowPassRatio_ = addControl(layout, tr("ω_l/ω_c"), 1.0, 50.0, true, 2, QString(), Parameter::LowPassRatio,
                             tr("Low-pass corner ω_l = ratio · ω_c in the factor 1/(s/ω_l + 1). The paper uses 7."));
  matchHf_ = new QCheckBox(tr("Kp: match the PID's high-frequency gain"), group);
  matchHf_->setToolTip(tr("Kp rule of a Reset PID. Off: Kp makes |L_DF(jω_c)| = 1 (Controllers A and B as built "
                          "in the paper's experiment). On: the paper's theoretical rule for B, Kp is raised until "
                          "the controller gain at the high-frequency probe equals the PID's."));
  layout->addWidget(matchHf_);
  connect(matchHf_, &QCheckBox::toggled, this, [this](bool on) {
    if (updating_) return;
    Q_EMIT edited(ParameterKey{Parameter::GainRuleMatchHf, selectedController()}, on ? 1.0 : 0.0);
    Q_EMIT editFinished();
  });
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
  designControls_[Parameter::Mass] = addControl(layout, tr("m"), 0.05, 50.0, true, 3, tr(" kg"), Parameter::Mass,
                                       tr("Moving mass m of the Lorentz-actuated stage (kg)."));
  designControls_[Parameter::Damping] = addControl(layout, tr("c"), 0.1, 5000.0, true, 2, tr(" N·s/m"), Parameter::Damping,
                                          tr("Viscous damping c of the stage (N·s/m)."));
  designControls_[Parameter::Damping]->setSpinRange(0.0, 5000.0);
  designControls_[Parameter::Stiffness] = addControl(layout, tr("k"), 100.0, 1.0e7, true, 0, tr(" N/m"), Parameter::Stiffness,
                                            tr("Stiffness k of the flexure guiding the stage (N/m); the resonance "
                                               "is √(k/m)/2π. 0 is a free mass."));
  designControls_[Parameter::Stiffness]->setSpinRange(0.0, 1.0e7);
  designControls_[Parameter::DelayMs] =
      addControl(layout, tr("τ"), 0.0, 2.0, false, 3, tr(" ms"), Parameter::DelayMs,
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
  designControls_[Parameter::SettleTime] =
      addControl(layout, tr("settle"), 0.0, 1.0, false, 3, tr(" s"), Parameter::SettleTime,
                 tr("Rest after the last move of the triangular reference. It is simulated and plotted, but in no "
                    "metric: the RMS and max tracking errors run from the end of the first move to the end of the "
                    "last. Default 0.05 s."));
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
    auto* control = new SliderSpin(controllerLabel(c), 10.0, 2000.0, SliderSpin::Scale::Log, 1, tr(" Hz"), this);
    control->setHelp(tr("Crossover frequency f_c of %1: Kp makes |L_DF(j2πf_c)| = 1. The paper uses 150 Hz for "
                        "the PID and Controller A, 200 Hz for Controller B; at most f_s/10.").arg(controllerLabel(c)));
    crossoverLayout_->addWidget(control);
    const std::string name = c.name;
    connect(control, &SliderSpin::edited, this, [this, name](double v) {
      if (!updating_) Q_EMIT edited(ParameterKey{Parameter::CrossoverHz, name}, v);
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
  // Start on the first Reset PID: it has the most to edit.
  int first = 0;
  for (std::size_t i = 0; i < design.controllers.size(); ++i)
    if (design.controllers[i].kind == ControllerKind::ResetPid) { first = static_cast<int>(i); break; }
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
  designControls_[Parameter::Mass]->setValue(stage.model.mass);
  designControls_[Parameter::Damping]->setValue(stage.model.damping);
  designControls_[Parameter::Stiffness]->setValue(stage.model.stiffness);
  designControls_[Parameter::DelayMs]->setValue(stage.delay * 1e3);
  designControls_[Parameter::SettleTime]->setValue(design.scenario.trajectory.settle);
  for (Parameter p : {Parameter::Mass, Parameter::Damping, Parameter::Stiffness}) {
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
    designControls_[Parameter::Mass]->setValue(study.fit->model.mass);
    designControls_[Parameter::Damping]->setValue(study.fit->model.damping);
    designControls_[Parameter::Stiffness]->setValue(study.fit->model.stiffness);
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
  const bool reset = c->kind == ControllerKind::ResetPid;
  const std::pair<QWidget*, Parameter> controls[] = {
      {gamma_, Parameter::Gamma},
      {gammaAuto_, Parameter::GammaAuto},
      {alpha_, Parameter::Alpha},
      {integratorRatio_, Parameter::IntegratorRatio},
      {derivativeRatio_, Parameter::DerivativeRatio},
      {lowPassRatio_, Parameter::LowPassRatio},
      {matchHf_, Parameter::GainRuleMatchHf}};
  for (const auto& [w, p] : controls) w->setEnabled(appliesTo(p, *c));
  gammaAuto_->setChecked(appliesTo(Parameter::GammaAuto, *c) && !c->gamma);
  gamma_->setValue(c->gamma ? *c->gamma : solvedGamma(c->name));
  alpha_->setValue(c->alpha);
  phaseMargin_->setValue(c->phaseMarginDeg);
  integratorRatio_->setValue(c->ratios.integrator);
  derivativeRatio_->setValue(c->ratios.derivative);
  lowPassRatio_->setValue(c->ratios.lowPass);
  matchHf_->setChecked(c->gainRule == GainRule::MatchHighFrequencyGain);
  const ControllerResult* tuned = study_ ? study_->find(c->name) : nullptr;
  int index = 0;
  for (std::size_t i = 0; i < design_.controllers.size(); ++i)
    if (design_.controllers[i].name == c->name) index = static_cast<int>(i);
  structure_->showController(*c, tuned, controllerColor(c->name, index), studyError_);
  phaseMargin_->setToolTip(reset && c->gamma ? tr("γ is fixed: the target phase margin is not used until γ is "
                                                  "automatic again.")
                                             : QString());
  updating_ = false;
}

void ParameterPanel::setStudy(std::shared_ptr<const StudyResult> study, const QString& error) {
  study_ = std::move(study);
  studyError_ = error.isEmpty() ? QString() : tr("The design cannot be computed: %1").arg(error);
  showSelected();
}

void ParameterPanel::setSolvedGammas(const std::map<std::string, double>& gammas) {
  solvedGammas_ = gammas;
  const ControllerSpec* c = design_.find(selectedController());
  if (c && appliesTo(Parameter::GammaAuto, *c) && !c->gamma) {
    updating_ = true;
    gamma_->setValue(solvedGamma(c->name));
    updating_ = false;
  }
}

double ParameterPanel::solvedGamma(const std::string& controller) const {
  const auto it = solvedGammas_.find(controller);
  return it == solvedGammas_.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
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

SliderSpin* ParameterPanel::designControl(Parameter p) const {
  const auto it = designControls_.find(p);
  return it == designControls_.end() ? nullptr : it->second;
}

}  // namespace resetlab::ui
