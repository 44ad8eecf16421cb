// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file report_export.hpp
/// File → Export report…: the report (ui/report) of the session's design, computed as a job of
/// the session's runner (the Report lane) and drawn on the UI thread. The job is handed the study
/// on screen: when it answers the design, the report takes every part from it and computes only
/// what it lacks (the landscape of the first Reset PID when the window has not swept it, the
/// tuner's run of a design with a `tuning` object); otherwise it computes what changed. A
/// progress dialog shows the parts as they go; its Cancel stops the computation, and nothing is
/// written. The pages are then drawn and written, atomically, on the UI thread (their plots are
/// widgets), so a file is either the whole new report or left as it was.
#include <QObject>
#include <QPointer>
#include <QString>
#include <memory>

#include "window/job_runner.hpp"

class QProgressDialog;
class QWidget;

namespace resetlab::ui {

class Session;
struct ReportData;

class ReportExport : public QObject {
  Q_OBJECT

public:
  enum class Outcome { Written, Cancelled, Failed };
  Q_ENUM(Outcome)

  /// `dialogParent` parents the progress dialog (window-modal to it).
  ReportExport(Session* session, QWidget* dialogParent);
  ~ReportExport() override;

  /// Starts the report of the session's design to `path` (its format from the suffix, as
  /// `resetlab report`). Returns false, with the reason in `error`, if it cannot be written
  /// there; otherwise `finished` follows.
  bool start(const QString& path, QString* error);
  /// Stops the export in progress (as the dialog's Cancel does): nothing is written.
  void cancel();
  bool isRunning() const;
  /// Whether the export in progress (or the last one) was given a study that answers its design.
  bool tookShownStudy() const { return tookShownStudy_; }
  /// The data of the last export that finished computing (null before).
  const std::shared_ptr<const ReportData>& report() const { return report_; }
  /// The progress dialog of the export in progress (null when none runs).
  QProgressDialog* progressDialog() const { return dialog_; }

Q_SIGNALS:
  /// The export ended; `message` says what was written (pages, warnings), or why nothing was.
  void finished(resetlab::ui::ReportExport::Outcome outcome, const QString& message);

private:
  struct Computed;
  void onComputed(const std::shared_ptr<const Computed>& computed, const QString& path);
  void end(Outcome outcome, const QString& message);

  Session* session_;
  QWidget* dialogParent_;
  QPointer<QProgressDialog> dialog_;
  JobHandle job_;
  std::shared_ptr<const ReportData> report_;
  bool tookShownStudy_ = false;
  bool rendering_ = false;
};

}  // namespace resetlab::ui
