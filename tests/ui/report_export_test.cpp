// SPDX-License-Identifier: GPL-3.0-or-later
// File → Export report in the window: the report of the design on screen is drawn from the study
// on screen (the same objects); the report of a design with a `tuning` object runs its tuner off
// the UI thread, which goes on processing events, with a progress dialog whose Cancel stops it and
// leaves the folder as it was.
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <algorithm>

#include "report/report_data.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/study/study.hpp"
#include "window/autosave.hpp"
#include "window/document.hpp"
#include "window/main_window.hpp"
#include "window/recompute_engine.hpp"
#include "window/report_export.hpp"
#include "window/session.hpp"

using namespace resetlab;
using namespace resetlab::ui;

namespace {

constexpr int kTimeoutMs = 120000;

struct Fixture {
  Fixture() {
    window.session()->autosave()->setEnabled(false);
    window.setErrorReporter(
        [this](const QString& title, const QString& text) { errors << title + QStringLiteral(": ") + text; });
    window.setSavePrompt([] { return QMessageBox::Discard; });
    window.show();
  }
  // Up to date, with every streamed part in.
  bool waitIdle() {
    QElapsedTimer t;
    t.start();
    Session& s = *window.session();
    while ((!s.isUpToDate() || s.engine()->busy()) && t.elapsed() < kTimeoutMs) QTest::qWait(10);
    return s.isUpToDate() && !s.engine()->busy();
  }
  MainWindow window;
  QStringList errors;
};

// The paper's design keeping the settings of a search far longer than the test waits.
Design designWithTuning() {
  Design d = paperDesign();
  TuningSettings s;
  s.controller = "reset_b";
  s.objective = TuningObjective::Weighted;
  s.seed = 1;
  s.budget = 200000;
  d.tuning = s;
  return d;
}

}  // namespace

class ReportExportTest : public QObject {
  Q_OBJECT

private Q_SLOTS:
  void initTestCase();
  void theReportOfTheDesignOnScreenIsDrawnFromItsStudy();
  void theTunerRunsOffTheUiThreadAndCancelStopsIt();
};

void ReportExportTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("ResetLabTest"));
  QCoreApplication::setApplicationName(QStringLiteral("report_export_test"));
  QSettings().clear();
  Autosave::discard();
}

void ReportExportTest::theReportOfTheDesignOnScreenIsDrawnFromItsStudy() {
  Fixture f;
  QVERIFY(f.waitIdle());
  const std::shared_ptr<const StudyResult> shown = f.window.session()->shownStudy();
  QVERIFY(shown && shown->find("reset_a")->identification);  // the sweep is in
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("report.pdf"));
  QSignalSpy finished(f.window.reportExport(), &ReportExport::finished);
  QVERIFY(f.window.exportReportTo(path));
  QVERIFY(finished.wait(kTimeoutMs));
  QCOMPARE(finished.front().front().value<ReportExport::Outcome>(), ReportExport::Outcome::Written);
  QVERIFY2(f.errors.isEmpty(), qPrintable(f.errors.join(QLatin1Char('\n'))));
  QVERIFY(f.window.reportExport()->tookShownStudy());
  const ReportData& report = *f.window.reportExport()->report();
  for (const ControllerResult& c : shown->controllers) {
    const ControllerResult* r = report.study->find(c.spec.name);
    QVERIFY(r);
    QVERIFY(r->responses == c.responses);
    QVERIFY(r->trackingRun == c.trackingRun);
    QVERIFY(r->noiseRun == c.noiseRun);
    QVERIFY(r->identification == c.identification);
  }
  QVERIFY(report.study->landscape);  // what the window had not computed, the report did
  QFile pdf(path);
  QVERIFY(pdf.open(QIODevice::ReadOnly));
  QVERIFY(pdf.read(5) == "%PDF-");
  QVERIFY(f.window.statusText().startsWith(QStringLiteral("Report written to")));
}

void ReportExportTest::theTunerRunsOffTheUiThreadAndCancelStopsIt() {
  Fixture f;
  f.window.session()->document()->replace(designWithTuning(), QStringLiteral("keep tuning settings"));
  QVERIFY(f.waitIdle());
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("tuned-report.pdf"));
  const QString earlier = dir.filePath(QStringLiteral("earlier.pdf"));
  {
    QFile file(earlier);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("an earlier report");
  }

  // A tick every 10 ms on the UI thread: the longest gap between ticks is how long the UI thread
  // was kept from its events.
  QElapsedTimer clock;
  qint64 lastTick = 0;
  qint64 longestGap = 0;
  int ticks = 0;
  QTimer tick;
  tick.setInterval(10);
  connect(&tick, &QTimer::timeout, this, [&] {
    const qint64 now = clock.elapsed();
    longestGap = std::max(longestGap, now - lastTick);
    lastTick = now;
    ++ticks;
  });

  ReportExport& exporter = *f.window.reportExport();
  QSignalSpy finished(&exporter, &ReportExport::finished);
  QVERIFY(f.window.exportReportTo(path));
  QVERIFY(exporter.isRunning());
  QProgressDialog* dialog = exporter.progressDialog();
  QVERIFY(dialog);
  // Until the tuner runs (the study parts come from the screen or are computed first) ...
  QTRY_VERIFY_WITH_TIMEOUT(dialog->labelText().contains(QStringLiteral("tuner")), kTimeoutMs);
  const int evaluations = dialog->value();
  // ... then a second of its search, during which the UI thread keeps ticking.
  clock.start();
  tick.start();
  QTest::qWait(1000);
  tick.stop();
  qInfo("%d ticks in 1 s of tuning, longest gap %lld ms", ticks, static_cast<long long>(longestGap));
  QVERIFY2(longestGap < 250, qPrintable(QStringLiteral("the UI thread was blocked for %1 ms").arg(longestGap)));
  QVERIFY(ticks > 20);
  QVERIFY(exporter.isRunning());
  QVERIFY2(dialog->value() > evaluations, "the progress dialog follows the tuner's evaluations");
  QVERIFY(finished.isEmpty());

  // Cancel, with the dialog's button.
  auto* cancel = dialog->findChild<QPushButton*>();
  QVERIFY(cancel && cancel->isEnabled());
  QElapsedTimer cancelled;
  cancelled.start();
  cancel->click();
  QVERIFY(finished.wait(5000));
  qInfo("cancelled in %lld ms", static_cast<long long>(cancelled.elapsed()));
  QCOMPARE(finished.front().front().value<ReportExport::Outcome>(), ReportExport::Outcome::Cancelled);
  QVERIFY(!exporter.isRunning());
  QVERIFY(f.errors.isEmpty());
  // Nothing was written: no report, no temporary file, the earlier file as it was.
  QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot),
           QStringList{QStringLiteral("earlier.pdf")});
  QFile file(earlier);
  QVERIFY(file.open(QIODevice::ReadOnly));
  QCOMPARE(file.readAll(), QByteArray("an earlier report"));
}

QTEST_MAIN(ReportExportTest)
#include "report_export_test.moc"
