// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file optimise_dialog.hpp
/// Design → Optimise…: the automatic tuner (DESIGN §3.15) on the document's design. The user
/// states the problem (TuningSettingsForm) and runs it; the tuner's job (tuning_run.hpp) searches
/// off the UI thread, on the window's job runner, with the same core tuner as `resetlab tune`; the
/// progress bar shows the evaluations and the best objective so far, and the best candidate so
/// far is drawn dashed over the window's figures. Cancel stops the search and leaves the design as it was; Apply replaces the design
/// by the tuned one as one undoable edit. Bad input and a search that finds no feasible candidate
/// are explained in the dialog.
#include <QDialog>
#include <functional>
#include <memory>
#include <string>

#include "figures/candidate_overlay.hpp"
#include "resetlab/tuning/autotune.hpp"
#include "window/job_runner.hpp"

class QLabel;
class QProgressBar;
class QPushButton;

namespace resetlab::ui {

class Document;
class Session;
class TuningSettingsForm;
struct TuningOutcome;
struct TuningProgress;

class OptimiseDialog : public QDialog {
  Q_OBJECT

public:
  /// Edits `document`; runs the tuner on `jobs`.
  OptimiseDialog(Document* document, JobRunner* jobs, QWidget* parent = nullptr);
  ~OptimiseDialog() override;

  TuningSettingsForm* form() const { return form_; }
  /// Where the best candidate so far is drawn (the window's figures); called with null to clear.
  using OverlaySink = std::function<void(std::shared_ptr<const CandidateOverlay>)>;
  void setOverlaySink(OverlaySink sink) { overlaySink_ = std::move(sink); }

  bool isRunning() const;
  /// The last finished run (null before one finished, or when it could not start).
  const AutotuneResult* result() const { return result_.get(); }
  /// The message under the progress bar (the best so far, the outcome, or what is wrong).
  QString message() const;
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  QPushButton* applyButton() const { return apply_; }

public Q_SLOTS:
  /// Validates the form and starts a search (refused, with a message, while one runs).
  void run();
  /// Stops the running search; the design is not touched.
  void cancel();
  /// Replaces the design by the tuned one as one undo step and closes the dialog.
  void apply();
  void reject() override;

Q_SIGNALS:
  /// A search ended (found, not found, cancelled, or it could not start).
  void runFinished();

private:
  void onProgress(const TuningProgress& progress);
  void onFinished(const TuningOutcome& outcome);
  void showError(const QString& text);
  void showOverlay(std::shared_ptr<const CandidateOverlay> overlay);
  void updateButtons();

  Document* document_;
  JobRunner* jobs_;
  TuningSettingsForm* form_;
  QProgressBar* progress_;
  QLabel* message_;
  QPushButton* run_;
  QPushButton* cancel_;
  QPushButton* apply_;
  JobHandle tuning_;
  std::shared_ptr<const AutotuneResult> result_;
  TuningSettings runSettings_;
  std::shared_ptr<const CandidateOverlay> lastOverlay_;
  quint64 runSerial_ = 0;  // the document's edit step the run started from
  OverlaySink overlaySink_;
};

/// Opens the dialog on `session`'s design, modal to `window`, with the best candidate drawn on the
/// session's figures; it deletes itself when closed.
OptimiseDialog* openOptimiseDialog(Session& session, QWidget* window);

/// The one click of an uncertified controller: opens the dialog on `controller`, with its
/// default variables, the tracking objective and `constraint` (a tuner constraint, "h_beta") as
/// the only constraint — the problem of certificateTuneCommand — and starts the search. The
/// dialog shows the progress, cancels, and shows the tracking and precision before and after.
OptimiseDialog* openCertificateTuning(Session& session, QWidget* window, const std::string& controller,
                                      const std::string& constraint);

}  // namespace resetlab::ui
