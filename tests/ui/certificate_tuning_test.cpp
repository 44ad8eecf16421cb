// SPDX-License-Identifier: GPL-3.0-or-later
// Tuning under a stability certificate, from the window and in the report: the window offers
// "Tune under H_β" for a controller no applicable certificate certifies (the paper's Reset PID B,
// whose base linear loop is unstable) and not for a certified one (the tuned Reset PID B of the
// h_beta_tuned_design example); for a HIGS, whose circle criterion the tuner cannot aim at, its
// notes give the criterion's reason instead. The link's one click starts the tuner with the h_beta
// constraint and the tracking objective, which Cancel stops leaving the design unchanged. The
// report states the certificate's cost from the study's certified controller of the same
// structure when there is one, and says that running the command finds it when there is not.
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QtTest>
#include <algorithm>

#include "builtin_resources.hpp"
#include "figures/display_format.hpp"
#include "figures/figure_helpers.hpp"
#include "report/report_content.hpp"
#include "report/report_data.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/stability/certificates.hpp"
#include "window/document.hpp"
#include "window/main_window.hpp"
#include "window/metrics_panel.hpp"
#include "window/optimise_dialog.hpp"
#include "window/session.hpp"
#include "window/tuning_settings_form.hpp"
#include "test_sources.hpp"

using namespace resetlab;
using namespace resetlab::ui;
using namespace resetlab::ui::testing;

namespace {

constexpr int kTimeoutMs = 120000;

// Waits until the result on screen answers the document's latest edit.
bool waitForResult(MainWindow& w) {
  QElapsedTimer t;
  t.start();
  const auto current = [&w] {
    const LiveResult* r = w.session()->currentResult();
    return r && r->editSerial == w.session()->document()->editSerial();
  };
  while (!current() && t.elapsed() < kTimeoutMs) QTest::qWait(20);
  return current();
}

bool offersTuning(MainWindow& w, const QString& controller) {
  const QLabel* links = w.metricsPanel()->certificateLinks();
  return links->isVisibleTo(w.metricsPanel()) && links->text().contains(QStringLiteral("href=\"%1\"").arg(controller));
}

QString nm(double metres) { return displayNanometres(metres) + QStringLiteral(" nm"); }

}  // namespace

class CertificateTuningTest : public QObject {
  Q_OBJECT

private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    initBuiltinResources();
  }
  void theWindowOffersTuningOnlyForUncertifiedControllers();
  void theNotesSayWhyAHigsIsNotCertified();
  void oneClickStartsTheTunerUnderTheCertificate();
  void theReportStatesTheCostFromTheCertifiedCounterpart();
  void withoutACounterpartTheReportSaysToRunTheCommand();
};

void CertificateTuningTest::theWindowOffersTuningOnlyForUncertifiedControllers() {
  MainWindow w;
  w.setSavePrompt([] { return QMessageBox::Discard; });
  w.show();
  QVERIFY(waitForResult(w));
  // The paper's design: Reset PID B's base linear loop is unstable, so no certificate holds.
  const ControllerResult* paperB = w.session()->currentResult()->study->find("reset_b");
  QVERIFY(paperB && !anyCertificateHolds(certificateRecords(paperB->controller, paperB->stability)));
  QVERIFY(offersTuning(w, QStringLiteral("reset_b")));
  QVERIFY(w.metricsPanel()->certificateLinks()->text().contains(QStringLiteral("Tune under H_β")));
  QVERIFY(!offersTuning(w, QStringLiteral("pid")));  // a linear controller has no certificate to fail

  QVERIFY(w.openExample(QStringLiteral("h_beta_tuned_design.json")));
  QVERIFY(waitForResult(w));
  const ControllerResult* tunedB = w.session()->currentResult()->study->find("reset_b");
  QVERIFY(tunedB && anyCertificateHolds(certificateRecords(tunedB->controller, tunedB->stability)));
  QVERIFY(!offersTuning(w, QStringLiteral("reset_b")));
  QVERIFY(offersTuning(w, QStringLiteral("reset_b_paper")));
}

// A HIGS's only certificate, the circle criterion, has no tuner constraint: where it fails the
// notes give its reason instead of a "Tune under" link; where it holds they say nothing of it.
void CertificateTuningTest::theNotesSayWhyAHigsIsNotCertified() {
  MainWindow w;
  w.setSavePrompt([] { return QMessageBox::Discard; });
  w.show();
  QVERIFY(w.openExample(QStringLiteral("higs_design.json")));
  QVERIFY(waitForResult(w));
  const StudyResult& study = *w.session()->currentResult()->study;
  const QString notes = w.metricsPanel()->problemsText();
  for (const char* name : {"higs_pid", "higs_lead"}) {
    const ControllerResult* c = study.find(name);
    QVERIFY(c && c->ok());
    const std::vector<CertificateRecord> records = certificateRecords(c->controller, c->stability);
    const auto circle = std::find_if(records.begin(), records.end(), [](const CertificateRecord& r) { return r.applies; });
    QVERIFY(circle != records.end());
    QCOMPARE(circle->key, std::string("circle_criterion"));
    const QString line = controllerLabel(*c) + QStringLiteral(": ") + QString::fromStdString(circle->reason) + QStringLiteral(".");
    QCOMPARE(notes.contains(line), !anyCertificateHolds(records));
    QVERIFY(!offersTuning(w, QString::fromLatin1(name)));
  }
  // The example has one of each (DESIGN §3.19's oracle: the lead's loop has an integrator at s = 0).
  QVERIFY(anyCertificateHolds(certificateRecords(study.find("higs_pid")->controller, study.find("higs_pid")->stability)));
  QVERIFY(!anyCertificateHolds(certificateRecords(study.find("higs_lead")->controller, study.find("higs_lead")->stability)));
}

void CertificateTuningTest::oneClickStartsTheTunerUnderTheCertificate() {
  MainWindow w;
  w.setSavePrompt([] { return QMessageBox::Discard; });
  w.show();
  QVERIFY(waitForResult(w));
  const std::string before = serializeDesign(w.session()->document()->design());
  QVERIFY(offersTuning(w, QStringLiteral("reset_b")));
  Q_EMIT w.metricsPanel()->certificateLinks()->linkActivated(QStringLiteral("reset_b"));
  auto* dialog = w.findChild<OptimiseDialog*>();
  QVERIFY(dialog);
  QVERIFY(dialog->isRunning());
  QSignalSpy finished(dialog, &OptimiseDialog::runFinished);
  dialog->cancelButton()->click();
  QVERIFY(finished.count() > 0 || finished.wait(kTimeoutMs));
  QVERIFY(!dialog->isRunning());
  QVERIFY2(dialog->message().contains(QStringLiteral("unchanged")), qPrintable(dialog->message()));
  // The problem it ran (the form reads it once the search stopped and the form is enabled again).
  const TuningSettings s = dialog->form()->settings();
  QCOMPARE(s.controller, std::string("reset_b"));
  QCOMPARE(s.objective, TuningObjective::Tracking);
  QCOMPARE(s.constraints.size(), std::size_t{1});
  QCOMPARE(toString(s.constraints.front()), std::string("h_beta"));
  QCOMPARE(s.vary, defaultVariables(*w.session()->document()->design().find("reset_b")));
  QCOMPARE(serializeDesign(w.session()->document()->design()), before);
  dialog->reject();
}

void CertificateTuningTest::theReportStatesTheCostFromTheCertifiedCounterpart() {
  ReportOptions o;
  o.landscape = false;
  const DesignSource source =
      readDesignFile((sourceDir() + QStringLiteral("/resources/examples/h_beta_tuned_design.json")).toStdString());
  const std::unique_ptr<ReportData> data = computeReportData(source, o);
  const QString text = allText(reportBlocks(*data, nullptr));
  const ControllerResult& certified = *data->study->find("reset_b");
  const ControllerResult& paper = *data->study->find("reset_b_paper");
  QVERIFY(anyCertificateHolds(certificateRecords(certified.controller, certified.stability)));
  QVERIFY(!anyCertificateHolds(certificateRecords(paper.controller, paper.stability)));
  // The two runs' RMS errors of the study, certified against uncertified.
  const QString tracking = QStringLiteral("tracking RMS is %1 against %2 here").arg(nm(certified.tracking->rms), nm(paper.tracking->rms));
  const QString precision = QStringLiteral("precision (noise RMS) %1 against %2").arg(nm(certified.noise->rms), nm(paper.noise->rms));
  QVERIFY2(text.contains(tracking), qPrintable(tracking));
  QVERIFY2(text.contains(precision), qPrintable(precision));
  QVERIFY(text.contains(QStringLiteral("What the certificate costs: <b>Reset PID B</b>")));
  QVERIFY(text.contains(QStringLiteral("--controller reset_b_paper --objective tracking --constraint h_beta")));
}

void CertificateTuningTest::withoutACounterpartTheReportSaysToRunTheCommand() {
  ReportOptions o;
  o.landscape = false;
  const std::unique_ptr<ReportData> data = computeReportData(paperDesignSource(), o);
  const QString text = allText(reportBlocks(*data, nullptr));
  QVERIFY(!text.contains(QStringLiteral("What the certificate costs")));
  QVERIFY(text.contains(QStringLiteral("resetlab tune --controller reset_b --objective tracking --constraint h_beta")));
  QVERIFY(text.contains(QStringLiteral("what that costs is found by running it")));
}

QTEST_MAIN(CertificateTuningTest)
#include "certificate_tuning_test.moc"
