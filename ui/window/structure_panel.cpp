// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/structure_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QStringList>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

#include "figures/display_format.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/reset/band_describing_function.hpp"
#include "resetlab/structures/structure_registry.hpp"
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

QString text(const std::string& s) { return QString::fromStdString(s); }

QString suffixOf(const ParameterDescriptor& d) {
  if (d.unit.empty()) return {};
  return d.unit == "°" ? text(d.unit) : QStringLiteral(" ") + text(d.unit);
}

QLabel* note(QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setWordWrap(true);
  label->setStyleSheet(QStringLiteral("color: #555;"));
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return label;
}

}  // namespace

StructurePanel::StructurePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("Structure"), this));
  structure_ = new QComboBox(this);
  for (const Structure* s : choosableStructures()) structure_->addItem(text(s->info().name), text(s->info().kind));
  structure_->setToolTip(tr("The controller's structure, every one the chain e → C_pre → [R ∥ C_par] → C_pos → u "
                            "with a reset element R (none for the PID). Switching keeps f_c, the phase margin and "
                            "the parameters both structures have; a general reset chain is edited in its design "
                            "file."));
  row->addWidget(structure_, 1);
  layout->addLayout(row);
  connect(structure_, &QComboBox::activated, this, [this](int index) {
    const QVariant kind = structure_->itemData(index);
    if (kind.isValid()) emitEdit(kStructure, kind.toString().toStdString(), true);
  });
  summary_ = note(this);
  layout->addWidget(summary_);
  diagram_ = new BlockDiagramView(this);
  layout->addWidget(diagram_);
  pages_ = new QVBoxLayout;
  pages_->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(pages_);

  shaping_ = new QCheckBox(tr("Shaping filter C_s in the reset trigger"), this);
  shaping_->setToolTip(tr("R resets when C_s·v crosses zero instead of v. The window's C_s is the lead "
                          "(s/ω_s + 1)/(s/(10ω_s) + 1): it advances the reset instant and can remove the extra resets "
                          "per period that spoil the describing function's prediction."));
  layout->addWidget(shaping_);
  connect(shaping_, &QCheckBox::toggled, this, [this](bool on) { emitEdit(kShapingFilter, on ? 1.0 : 0.0, true); });
  shapingCorner_ = addSliderSpin(layout, tr("f_s"), 1.0, 2000.0, SliderSpin::Scale::Log, 1, tr(" Hz"),
                                 tr("Corner f_s = ω_s/2π of the shaping filter (s/ω_s + 1)/(s/(10ω_s) + 1). Moving it "
                                    "replaces a filter read from the design file by this form."),
                                 this);
  connect(shapingCorner_, &SliderSpin::edited, this, [this](double v) { emitEdit(kShapingCornerHz, v, false); });
  connect(shapingCorner_, &SliderSpin::editFinished, this, &StructurePanel::editFinished);
  shapingNote_ = note(this);
  layout->addWidget(shapingNote_);

  auto* lawRow = new QHBoxLayout;
  lawLabel_ = new QLabel(tr("Reset law"), this);
  lawRow->addWidget(lawLabel_);
  law_ = new QComboBox(this);
  for (const char* name : {"zero crossing", "band", "dwell", "band and dwell"}) law_->addItem(tr(name), QString::fromLatin1(name));
  law_->setToolTip(tr("When R resets (DESIGN §3.18): on the zero crossing of its trigger; when the trigger enters a band "
                      "[−δ, δ] from outside (or jumps across it); at most once per dwell Δ (a reset asked sooner is "
                      "dropped); or both. Band and dwell tame the resets a quantised, noisy error causes."));
  lawRow->addWidget(law_, 1);
  layout->addLayout(lawRow);
  connect(law_, &QComboBox::activated, this,
          [this](int index) { emitEdit(kResetLaw, law_->itemData(index).toString().toStdString(), true); });
  band_ = addSliderSpin(layout, tr("δ"), 0.01, 1000.0, SliderSpin::Scale::Log, 2, tr(" nm"),
                        tr("Reset band δ, in the trigger signal's units (nm of the error for the paper's Reset PID)."),
                        this);
  connect(band_, &SliderSpin::edited, this, [this](double v) { emitEdit(kResetBandNm, v, false); });
  connect(band_, &SliderSpin::editFinished, this, &StructurePanel::editFinished);
  dwell_ = addSliderSpin(layout, tr("Δ"), 0.05, 50.0, SliderSpin::Scale::Log, 2, tr(" ms"),
                         tr("Dwell Δ: no reset sooner than ⌈Δ f_s⌉ samples after the last one."), this);
  connect(dwell_, &SliderSpin::edited, this, [this](double v) { emitEdit(kResetDwellMs, v, false); });
  connect(dwell_, &SliderSpin::editFinished, this, &StructurePanel::editFinished);
  dfAmplitude_ = addSliderSpin(layout, tr("DF at A"), 1.0, 10000.0, SliderSpin::Scale::Log, 1, tr(" nm"),
                               tr("The amplitude of the error e at which the band's describing function is shown: "
                                  "the band resets asin(δ/A) early, so its DF depends on A (default: the scenario's "
                                  "identification amplitude)."),
                               this);
  connect(dfAmplitude_, &SliderSpin::edited, this, [this](double) {
    amplitudeChosen_ = true;
    showLawNote();
  });
  lawNote_ = note(this);
  layout->addWidget(lawNote_);
}

void StructurePanel::setDefaultDfAmplitude(double amplitude) {
  if (amplitudeChosen_) return;
  const bool was = updating_;
  updating_ = true;
  dfAmplitude_->setValue(amplitude * 1e9);
  updating_ = was;
  showLawNote();
}

// The band's DF at the chosen amplitude against the zero crossing's, at the design crossover.
void StructurePanel::showLawNote() {
  const ResetLaw& law = shownSpec_.resetLaw;
  QString text;
  if (law.dwell > 0.0)
    text += tr("Dwell %1 ms: the DF is the zero crossing's while Δ is shorter than half a period (%2 Hz and below); "
               "above, resets are dropped and the DF does not hold. ")
                .arg(displayFixed(law.dwell * 1e3, 2), displayFixed(1.0 / (2.0 * law.dwell), 0));
  if (law.band > 0.0 && shownController_ && shownController_->resetElement) {
    const double amplitude = dfAmplitude_->value() * 1e-9;
    const double wc = hzToRadPerSec(shownSpec_.crossoverHz);
    Controller zc = *shownController_;
    zc.resetLaw = {};
    const double withBand = radToDeg(std::arg(controllerResponseAt(*shownController_, wc, amplitude)));
    const double without = radToDeg(std::arg(controllerResponse(zc, wc)));
    text += tr("Band %1 nm: its DF depends on the amplitude (the resets come asin(δ/A) early, the shaped-trigger "
               "HOSIDF at φ = −asin(δ/A)). At A = %2 nm and f_c = %3 Hz: ∠C = %4° against %5° for the zero "
               "crossing, a change of %6°. The loop metrics above are the zero crossing's DF.")
                .arg(displayFixed(law.band * 1e9, 2), displayFixed(amplitude * 1e9, 1),
                     displayFixed(shownSpec_.crossoverHz, 0), displayFixed(withBand, 2), displayFixed(without, 2),
                     displayFixed(withBand - without, 2));
  }
  lawNote_->setText(text);
  lawNote_->setVisible(!text.isEmpty());
}

StructurePanel::Page& StructurePanel::pageOf(const Structure& structure) {
  const auto found = pageByKind_.find(structure.info().kind);
  if (found != pageByKind_.end()) return found->second;
  Page& page = pageByKind_[structure.info().kind];
  page.widget = new QWidget(this);
  auto* layout = new QVBoxLayout(page.widget);
  layout->setContentsMargins(0, 0, 0, 0);
  QStringList fromFile;
  for (const ParameterDescriptor& d : structure.parameters()) {
    if (d.key == "crossover_hz") continue;  // every controller's, in the crossover group
    const std::string key = d.key;
    if (!d.editable || d.type == ParameterType::Block || d.type == ParameterType::Matrix) {
      if (d.type != ParameterType::Name) fromFile << text(d.symbol);
      continue;
    }
    if (d.type == ParameterType::Choice) {
      auto* row = new QHBoxLayout;
      row->addWidget(new QLabel(text(d.symbol), page.widget));
      auto* box = new QComboBox(page.widget);
      for (const ParameterChoice& c : d.choices) box->addItem(text(c.label), text(c.value));
      box->setToolTip(text(d.description));
      row->addWidget(box, 1);
      layout->addLayout(row);
      connect(box, &QComboBox::activated, this,
              [this, box, key](int index) { emitEdit(key, box->itemData(index).toString().toStdString(), true); });
      page.choices[key] = box;
      continue;
    }
    SliderSpin* control =
        addSliderSpin(layout, text(d.symbol), d.sliderLow, d.sliderHigh,
                      d.logarithmic ? SliderSpin::Scale::Log : SliderSpin::Scale::Linear, d.decimals, suffixOf(d),
                      text(d.description), page.widget);
    connect(control, &SliderSpin::edited, this, [this, key](double v) { emitEdit(key, v, false); });
    connect(control, &SliderSpin::editFinished, this, &StructurePanel::editFinished);
    page.numbers[key] = control;
    if (d.autoAllowed) {
      auto* box = new QCheckBox(tr("auto: %1 solved by the tuning rule").arg(text(d.symbol)), page.widget);
      box->setToolTip(tr("On: the structure's rule solves %1. Off: %1 stays at the slider's value. %2")
                          .arg(text(d.symbol), text(d.description)));
      layout->addWidget(box);
      connect(box, &QCheckBox::toggled, this, [this, control, key](bool on) {
        const double shown = control->value();
        emitEdit(key, on ? ParameterValue(Auto{}) : ParameterValue(std::isfinite(shown) ? shown : 0.0), true);
      });
      page.autos[key] = box;
    }
  }
  if (!fromFile.isEmpty()) {
    page.fileNote = note(page.widget);
    page.fileNote->setText(tr("%1: from the design file (edit them there).").arg(fromFile.join(QStringLiteral(", "))));
    layout->addWidget(page.fileNote);
  }
  pages_->addWidget(page.widget);
  return page;
}

void StructurePanel::showValues(Page& page, const Structure& structure, const ControllerSpec& spec,
                                const ControllerResult* tuned) {
  for (auto& [key, control] : page.numbers) {
    const ParameterValue v = structure.parameter(key)->valueIn(spec);
    if (const double* x = std::get_if<double>(&v)) {
      control->setValue(*x);
    } else {
      const auto solved = tuned ? tuned->solved.find(key) : std::map<std::string, double>::const_iterator{};
      control->setValue(tuned && solved != tuned->solved.end() ? solved->second
                                                               : std::numeric_limits<double>::quiet_NaN());
    }
    if (const auto box = page.autos.find(key); box != page.autos.end()) box->second->setChecked(std::holds_alternative<Auto>(v));
  }
  for (auto& [key, box] : page.choices) box->setCurrentIndex(box->findData(text(std::get<std::string>(structure.parameter(key)->valueIn(spec)))));
  // A target has an effect only while what it solves is automatic.
  for (const ParameterDescriptor& d : structure.parameters()) {
    if (d.targetOf.empty()) continue;
    const bool used = std::holds_alternative<Auto>(structure.parameter(d.targetOf)->valueIn(spec));
    const QString hint = used ? QString() : tr("%1 is fixed: %2 has no effect until %1 is automatic again.")
                                                .arg(text(structure.parameter(d.targetOf)->symbol), text(d.symbol));
    if (SliderSpin* c = control(d.key)) {
      c->setEnabled(used);
      c->setToolTip(hint);
    }
  }
}

void StructurePanel::emitEdit(const std::string& key, const ParameterValue& value, bool finished) {
  if (updating_ || controller_.empty()) return;
  Q_EMIT edited(ParameterKey{key, controller_}, value);
  if (finished) Q_EMIT editFinished();
}

SliderSpin* StructurePanel::control(const std::string& key) const {
  const auto page = pageByKind_.find(kind_);
  if (page == pageByKind_.end()) return nullptr;
  const auto it = page->second.numbers.find(key);
  return it == page->second.numbers.end() ? nullptr : it->second;
}

QCheckBox* StructurePanel::autoBox(const std::string& key) const {
  const auto page = pageByKind_.find(kind_);
  if (page == pageByKind_.end()) return nullptr;
  const auto it = page->second.autos.find(key);
  return it == page->second.autos.end() ? nullptr : it->second;
}

QComboBox* StructurePanel::choiceBox(const std::string& key) const {
  const auto page = pageByKind_.find(kind_);
  if (page == pageByKind_.end()) return nullptr;
  const auto it = page->second.choices.find(key);
  return it == page->second.choices.end() ? nullptr : it->second;
}

void StructurePanel::showController(const ControllerSpec& spec, const ControllerResult* tuned, const QColor& accent,
                                    const QString& unavailable) {
  updating_ = true;
  controller_ = spec.name;
  const Structure& structure = structureOf(spec);
  const StructureInfo& info = structure.info();
  // A structure the window does not build (a general chain) is shown as it is, not chosen.
  for (int i = structure_->count() - 1; i >= 0; --i)
    if (!isChoosable(structure_->itemData(i).toString().toStdString())) structure_->removeItem(i);
  if (!info.choosable) structure_->addItem(tr("%1 (from the file)").arg(text(info.name)), text(info.kind));
  structure_->setCurrentIndex(structure_->findData(text(info.kind)));
  structure_->setEnabled(info.choosable);
  summary_->setText(text(info.summary));

  kind_ = info.kind;
  Page& page = pageOf(structure);
  for (auto& [kind, other] : pageByKind_) other.widget->setVisible(kind == kind_);
  // The values "auto" took: from the last tuning of this controller, until the next one arrives.
  showValues(page, structure, spec, tuned);
  const bool sameTuning = tuned && tuned->spec == spec;

  shaping_->setVisible(info.triggered());
  shaping_->setChecked(spec.shapingFilter.has_value());
  shapingCorner_->setVisible(info.triggered() && spec.shapingFilter);
  QString shapingText;
  if (spec.shapingFilter) {
    shapingCorner_->setValue(shapingCornerHz(*spec.shapingFilter));
    if (!isWindowShapingFilter(*spec.shapingFilter))
      shapingText = tr("C_s(s) = %1, order %2, from the design file; f_s shows its lowest zero.")
                        .arg(displayTransferFunction(*spec.shapingFilter, 3))
                        .arg(spec.shapingFilter->order());
  }
  shapingNote_->setText(shapingText);
  shapingNote_->setVisible(info.triggered() && !shapingText.isEmpty());

  law_->setVisible(info.triggered());
  lawLabel_->setVisible(info.triggered());
  law_->setCurrentIndex(law_->findData(text(lawName(spec.resetLaw))));
  band_->setVisible(info.triggered() && spec.resetLaw.band > 0.0);
  band_->setValue(spec.resetLaw.band * 1e9);
  dwell_->setVisible(info.triggered() && spec.resetLaw.dwell > 0.0);
  dwell_->setValue(spec.resetLaw.dwell * 1e3);
  dfAmplitude_->setVisible(info.triggered() && spec.resetLaw.band > 0.0);
  shownSpec_ = spec;
  shownController_.reset();
  if (sameTuning && tuned->ok()) shownController_ = tuned->controller;
  showLawNote();

  if (sameTuning && tuned->ok()) diagram_->setController(tuned->controller, accent, tuned->chainLabels);
  else if (sameTuning) diagram_->showMessage(tr("%1 cannot be tuned: %2").arg(text(spec.label), text(*tuned->error)));
  else diagram_->showMessage(unavailable.isEmpty() ? tr("Tuning…") : unavailable);
  updating_ = false;
}

}  // namespace resetlab::ui
