// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/report_export.hpp"

#include <QApplication>
#include <QCoreApplication>
#include <QFileInfo>
#include <QProgressDialog>
#include <QTimer>
#include <exception>
#include <filesystem>

#include "report/report.hpp"
#include "report/report_data.hpp"
#include "resetlab/design/design_io.hpp"
#include "window/document.hpp"
#include "window/recompute_engine.hpp"
#include "window/session.hpp"

namespace resetlab::ui {

namespace {

// How long an export runs before its progress dialog shows, ms: one that takes the study on
// screen and needs nothing more does not flash a dialog.
constexpr int kDialogAfterMs = 400;

std::filesystem::path fsPath(const QString& path) { return std::filesystem::path(path.toStdString()); }

QString partText(ReportProgress::Part part) {
  switch (part) {
    case ReportProgress::Part::Study:
      return ReportExport::tr("Tuning, analysing and simulating the design…");
    case ReportProgress::Part::Identification:
      return ReportExport::tr("Identifying S and T on the sampled loop…");
    case ReportProgress::Part::Landscape:
      return ReportExport::tr("Sweeping the design landscape…");
    case ReportProgress::Part::Tuning:
      return ReportExport::tr("Running the tuner of the design's tuning settings…");
  }
  return {};
}

}  // namespace

// What the job hands over: the report's data, or why it could not compute them.
struct ReportExport::Computed {
  std::shared_ptr<const ReportData> data;
  QString error;
};

ReportExport::ReportExport(Session* session, QWidget* dialogParent)
    : QObject(dialogParent), session_(session), dialogParent_(dialogParent) {}

ReportExport::~ReportExport() { job_.discard(); }

bool ReportExport::isRunning() const { return job_.isRunning() || rendering_; }

bool ReportExport::start(const QString& path, QString* error) {
  if (isRunning()) {
    if (error) *error = tr("a report is being written already");
    return false;
  }
  ReportOptions options;
  try {
    options = checkReportOutput(fsPath(path), options);
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  const Document& document = *session_->document();
  DesignSource source;
  source.design = document.design();
  source.text = serializeDesign(source.design);
  source.origin = document.filePath().isEmpty() ? std::string("unsaved design")
                                                : QFileInfo(document.filePath()).fileName().toStdString();
  // Whatever is on screen is handed over: the core takes from it only the parts whose inputs are
  // those of this design, so for the design on screen that is every part it has.
  std::shared_ptr<const StudyResult> shown = session_->shownStudy();
  tookShownStudy_ = session_->isUpToDate();
  std::shared_ptr<LandscapeCache> landscapes = session_->engine()->landscapes();

  if (dialog_) dialog_->deleteLater();
  dialog_ = new QProgressDialog(tr("Writing the report of the design…"), tr("Cancel"), 0, 0, dialogParent_);
  dialog_->setWindowTitle(tr("Export report"));
  dialog_->setWindowModality(Qt::WindowModal);
  dialog_->setMinimumDuration(kDialogAfterMs);
  dialog_->setAutoClose(false);
  dialog_->setAutoReset(false);
  connect(dialog_, &QProgressDialog::canceled, this, &ReportExport::cancel);

  job_ = session_->jobs()->start(
      JobLane::Report, this,
      [source, options, shown, landscapes](JobContext& job) {
        auto out = std::make_shared<Computed>();
        ReportInputs inputs;
        inputs.study = shown;
        inputs.landscapeCache = landscapes.get();
        inputs.cancel = job.cancelFlag();
        inputs.progress = [&job](const ReportProgress& p) {
          job.progress(static_cast<int>(p.done), static_cast<int>(p.total), partText(p.part));
        };
        try {
          out->data = computeReportData(source, options, inputs);
        } catch (const std::exception& e) {
          out->error = QString::fromStdString(e.what());
        }
        return std::shared_ptr<const Computed>(std::move(out));
      },
      [this, path](const std::shared_ptr<const Computed>& computed) { onComputed(computed, path); },
      [this](const JobProgress& p) {
        if (!dialog_ || dialog_->wasCanceled()) return;
        dialog_->setLabelText(p.text);
        dialog_->setRange(0, p.total);
        dialog_->setValue(p.done);
      });
  return true;
}

void ReportExport::cancel() {
  if (!job_.isRunning()) return;
  job_.cancel();
  if (dialog_) dialog_->setLabelText(tr("Cancelling…"));
}

void ReportExport::onComputed(const std::shared_ptr<const Computed>& computed, const QString& path) {
  if (!computed || !computed->data) {
    end(Outcome::Failed, computed ? computed->error : tr("the report could not be computed"));
    return;
  }
  if (computed->data->cancelled) {
    end(Outcome::Cancelled, tr("Report export cancelled; nothing was written to %1.").arg(path));
    return;
  }
  report_ = computed->data;
  rendering_ = true;
  if (dialog_) {
    dialog_->setLabelText(tr("Drawing and writing the pages…"));
    dialog_->setCancelButton(nullptr);  // drawing runs on this thread: nothing could take the click
    dialog_->setRange(0, 0);
  }
  // Once the dialog has repainted with the new text.
  QTimer::singleShot(0, this, [this, path, data = computed->data] {
    QApplication::setOverrideCursor(Qt::WaitCursor);
    ReportResult result;
    QString error;
    try {
      result = renderReport(*data, fsPath(path));
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    QApplication::restoreOverrideCursor();
    rendering_ = false;
    if (!error.isEmpty()) {
      end(Outcome::Failed, error);
      return;
    }
    QString text = tr("Report written to %1 (%n page(s))", nullptr, result.pages).arg(path);
    for (const std::string& w : result.warnings) text += QStringLiteral("; ") + QString::fromStdString(w);
    end(Outcome::Written, text);
  });
}

void ReportExport::end(Outcome outcome, const QString& message) {
  if (dialog_) {
    dialog_->hide();
    dialog_->deleteLater();
  }
  Q_EMIT finished(outcome, message);
}

}  // namespace resetlab::ui
