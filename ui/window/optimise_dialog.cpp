// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/optimise_dialog.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <exception>

#include "figures/figure_helpers.hpp"
#include "figures/display_format.hpp"
#include "figures/tuning_text.hpp"
#include "window/document.hpp"
#include "window/session.hpp"
#include "window/tuning_run.hpp"
#include "window/tuning_settings_form.hpp"

namespace resetlab::ui {

namespace {

QString nm(double metres) { return displayNanometres(metres) + QStringLiteral(" nm"); }

QString valueOr(const std::optional<double>& v, int decimals, const QString& unit) {
  return v ? displayFixed(*v, decimals) + unit : QStringLiteral("none");
}

// The loop and the runs of a candidate, in one line.
QString metricsText(const CandidateMetrics& m) {
  if (!m.computed) return QString::fromStdString(m.failure);
  return QStringLiteral("tracking RMS %1, precision RMS %2, PM %3, peak |S| %4 dB")
      .arg(nm(m.tracking.rms), nm(m.precision.rms), valueOr(m.phaseMarginDeg, 1, QStringLiteral("°")),
           displayFixed(m.peakSensitivityDb, 2));
}

QString controllerName(const Design& design, const std::string& name) {
  const ControllerSpec* spec = design.find(name);
  return spec ? controllerLabel(*spec) : QString::fromStdString(name);
}

}  // namespace

OptimiseDialog::OptimiseDialog(Document* document, JobRunner* jobs, QWidget* parent)
    : QDialog(parent),
      document_(document),
      jobs_(jobs),
      form_(new TuningSettingsForm),
      progress_(new QProgressBar),
      message_(new QLabel),
      run_(new QPushButton(tr("Run"))),
      cancel_(new QPushButton(tr("Cancel"))),
      apply_(new QPushButton(tr("Apply"))) {
  setObjectName(QStringLiteral("optimiseDialog"));
  setWindowTitle(tr("Optimise the design"));
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel(tr("Searches the controller's design parameters for the lowest objective on the sampled "
                              "loop, under the constraints, with the tuner of <tt>resetlab tune</tt>: every candidate "
                              "is tuned, analysed and simulated. The best candidate so far is drawn dashed on the plots."));
  intro->setWordWrap(true);
  layout->addWidget(intro);
  layout->addWidget(form_);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setFormat(tr("not started"));
  layout->addWidget(progress_);
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  message_->setMinimumHeight(3 * message_->fontMetrics().height());
  message_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  layout->addWidget(message_);
  auto* buttons = new QHBoxLayout;
  auto* close = new QPushButton(tr("Close"));
  run_->setDefault(true);
  run_->setToolTip(tr("Start the search"));
  cancel_->setToolTip(tr("Stop the search; the design stays as it is"));
  apply_->setToolTip(tr("Replace the controller's parameters by the best candidate (one undoable edit)"));
  close->setToolTip(tr("Close without changing the design"));
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  buttons->addWidget(apply_);
  buttons->addStretch(1);
  buttons->addWidget(close);
  layout->addLayout(buttons);
  connect(run_, &QPushButton::clicked, this, &OptimiseDialog::run);
  connect(cancel_, &QPushButton::clicked, this, &OptimiseDialog::cancel);
  connect(apply_, &QPushButton::clicked, this, &OptimiseDialog::apply);
  connect(close, &QPushButton::clicked, this, &OptimiseDialog::reject);
  form_->setDesign(document_->design());
  updateButtons();
}

OptimiseDialog::~OptimiseDialog() { tuning_.discard(); }

bool OptimiseDialog::isRunning() const { return tuning_.isRunning(); }

QString OptimiseDialog::message() const { return message_->text(); }

void OptimiseDialog::showError(const QString& text) {
  message_->setStyleSheet(QStringLiteral("color: #b03020;"));
  message_->setText(text);
}

void OptimiseDialog::showOverlay(std::shared_ptr<const CandidateOverlay> overlay) {
  if (overlaySink_) overlaySink_(std::move(overlay));
}

void OptimiseDialog::run() {
  if (isRunning()) return;
  const TuningSettings s = form_->settings();
  const Design& design = document_->design();
  if (s.vary.empty()) {
    showError(tr("Choose at least one variable to vary."));
    return;
  }
  try {
    validateTuningSettings(s, design, "tuning");
  } catch (const std::exception& e) {
    showError(tr("Cannot start: %1").arg(QString::fromStdString(e.what())));
    return;
  }
  result_.reset();
  lastOverlay_.reset();
  showOverlay(nullptr);
  runSettings_ = s;
  runSerial_ = document_->editSerial();
  progress_->setFormat(tr("%v / %m evaluations"));
  progress_->setRange(0, s.budget);
  progress_->setValue(0);
  message_->setStyleSheet(QString());
  message_->setText(tr("Evaluating the starting design…"));
  // A run started before (finished) is superseded: whatever it still posts is dropped.
  tuning_ = startTuningRun(
      *jobs_, this, design, s, (controllerName(design, s.controller) + tr(": best so far")).toStdString(),
      [this](const TuningProgress& p) { onProgress(p); }, [this](const TuningOutcome& o) { onFinished(o); });
  updateButtons();
}

void OptimiseDialog::cancel() {
  if (!isRunning()) return;
  tuning_.cancel();
  message_->setText(tr("Cancelling…"));
  cancel_->setEnabled(false);
}

void OptimiseDialog::onProgress(const TuningProgress& p) {
  progress_->setMaximum(static_cast<int>(p.budget));
  progress_->setValue(static_cast<int>(std::min(p.evaluations, p.budget)));
  if (p.best && p.best->feasible && p.best->objective)
    progress_->setFormat(tr("%v / %m evaluations, best J = %1").arg(displayFixed(*p.best->objective, 4)));
  if (p.best && !tuning_.isCancelled())
    message_->setText(tr("Best so far (%1 evaluations): %2 at %3\n%4")
                          .arg(QString::number(p.evaluations), objectiveText(*p.best),
                               variableValues(runSettings_.vary, p.best->values), metricsText(p.best->metrics)));
  if (p.overlay && !tuning_.isCancelled()) {
    lastOverlay_ = p.overlay;
    showOverlay(p.overlay);
  }
}

void OptimiseDialog::onFinished(const TuningOutcome& outcome) {
  const std::shared_ptr<const AutotuneResult>& r = outcome.result;
  const QString& error = outcome.error;
  // The tuned design stays drawn until it is applied or the dialog is closed.
  showOverlay(r && r->found ? lastOverlay_ : nullptr);
  lastOverlay_.reset();
  if (!r) {
    showError(tr("Cannot run: %1").arg(error));
  } else if (r->cancelled) {
    message_->setText(tr("Cancelled after %1 evaluations; the design is unchanged.").arg(QString::number(r->evaluations.size())));
  } else if (!r->found) {
    showError(tr("No candidate satisfied every constraint in %1 evaluations. The best one, at %2, fails %3. Widen the "
                 "bounds or relax the constraints.")
                  .arg(QString::number(r->evaluations.size()), variableValues(runSettings_.vary, r->bestEvaluation().values),
                       QString::fromStdString(describeFailedConstraints(r->bestEvaluation()))));
  } else {
    result_ = r;
    const TuningEvaluation& best = r->bestEvaluation();
    const CandidateMetrics& start = r->start().metrics;
    message_->setText(tr("Found %1 in %2 evaluations (%3 s) at %4.\nTracking RMS %5 → %6, precision RMS %7 → %8. "
                         "Apply sets these parameters of %9 (one undoable edit).")
                          .arg(objectiveText(best), QString::number(r->evaluations.size()),
                               displayFixed(r->search.seconds, 1), variableValues(runSettings_.vary, best.values),
                               nm(start.tracking.rms), nm(best.metrics.tracking.rms), nm(start.precision.rms),
                               nm(best.metrics.precision.rms), controllerName(r->tuned, runSettings_.controller)));
  }
  if (r && !r->cancelled) progress_->setValue(progress_->maximum());
  updateButtons();
  Q_EMIT runFinished();
}

void OptimiseDialog::apply() {
  if (isRunning() || !result_ || !result_->found) return;
  if (document_->editSerial() != runSerial_) {
    showError(tr("The design changed since the search started: run it again."));
    return;
  }
  document_->replace(result_->tuned, tr("Optimise %1").arg(controllerName(result_->tuned, runSettings_.controller)));
  showOverlay(nullptr);
  accept();
}

void OptimiseDialog::reject() {
  tuning_.discard();  // stops the run; nothing of it arrives any more
  showOverlay(nullptr);
  QDialog::reject();
}

void OptimiseDialog::updateButtons() {
  const bool running = isRunning();
  run_->setEnabled(!running);
  cancel_->setEnabled(running);
  apply_->setEnabled(!running && result_ && result_->found);
  form_->setEnabled(!running);
}

OptimiseDialog* openOptimiseDialog(Session& session, QWidget* window) {
  auto* dialog = new OptimiseDialog(session.document(), session.jobs(), window);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowModality(Qt::WindowModal);
  dialog->setOverlaySink([&session](std::shared_ptr<const CandidateOverlay> o) { session.showCandidate(std::move(o)); });
  dialog->show();
  return dialog;
}

OptimiseDialog* openCertificateTuning(Session& session, QWidget* window, const std::string& controller,
                                      const std::string& constraint) {
  OptimiseDialog* dialog = openOptimiseDialog(session, window);
  TuningSettings s = dialog->form()->settings();
  s.controller = controller;
  s.vary.clear();  // the controller's defaults
  s.bounds.clear();
  s.objective = TuningObjective::Tracking;
  s.constraints = {parseConstraint(constraint)};
  dialog->form()->setSettings(s);
  dialog->run();
  return dialog;
}

}  // namespace resetlab::ui
