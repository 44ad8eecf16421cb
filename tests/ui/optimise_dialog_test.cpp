// SPDX-License-Identifier: GPL-3.0-or-later
// The Optimise… dialog on the offscreen platform: a small-budget search on the paper design runs
// the core tuner (the dialog's result is the one `resetlab tune` writes for the same settings),
// Apply is one undo step that undo reverts exactly, Cancel stops within 100 ms and changes
// nothing, bad input is explained, and the best candidate is drawn dashed on the window's plots.
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "figures/candidate_overlay.hpp"
#include "figures/figures.hpp"
#include "figures/qcustomplot_include.hpp"
#include "resetlab/structures/structure_registry.hpp"
#include "resetlab/tuning/autotune.hpp"
#include "resetlab/design/design_io.hpp"
#include "window/autosave.hpp"
#include "window/document.hpp"
#include "window/job_runner.hpp"
#include "window/main_window.hpp"
#include "window/session.hpp"
#include "window/optimise_dialog.hpp"
#include "window/plot_pane.hpp"
#include "window/plot_view.hpp"
#include "window/tuning_settings_form.hpp"

using namespace resetlab;
using namespace resetlab::ui;

namespace {

constexpr int kTimeoutMs = 120000;

// Reset PID B over γ, α and f_c, a budget small enough for a test.
TuningSettings smallProblem(int budget = 40) {
  TuningSettings s;
  s.controller = "reset_b";
  s.objective = TuningObjective::Weighted;
  s.trackingWeight = 0.5;
  s.vary = {"gamma", "alpha", "crossover"};
  s.bounds["gamma"] = {-0.5, 0.8};
  s.bounds["alpha"] = {0.5, 1.5};
  s.bounds["crossover"] = {150.0, 260.0};
  s.constraints = {parseConstraint("pm>=40"), parseConstraint("peak_s_db<=6")};
  s.seed = 7;
  s.budget = budget;
  return s;
}

bool waitFinished(OptimiseDialog& d) {
  QSignalSpy finished(&d, &OptimiseDialog::runFinished);
  return d.isRunning() ? finished.wait(kTimeoutMs) : finished.count() > 0;
}

}  // namespace

class OptimiseDialogTest : public QObject {
  Q_OBJECT

private Q_SLOTS:
  void initTestCase();
  void formShowsTheSettingsItIsGiven();
  void applyIsOneUndoStepOfTheCoreTunersDesign();
  void tunedDesignIsTheOneTheCommandLineWrites();
  void cancelStopsWithin100msAndChangesNothing();
  void badInputIsExplained();
  void infeasibleConstraintsAreExplained();
  void bestCandidateIsDrawnDashedOnThePlots();
};

void OptimiseDialogTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("ResetLabTest"));
  QCoreApplication::setApplicationName(QStringLiteral("optimise_dialog_test"));
  QSettings().clear();
  Autosave::discard();
}

void OptimiseDialogTest::formShowsTheSettingsItIsGiven() {
  Document doc;
  JobRunner jobs;
  OptimiseDialog d(&doc, &jobs);
  const TuningSettings s = smallProblem();
  d.form()->setSettings(s);
  QCOMPARE(d.form()->settings(), s);
  // A PID has no γ, α or derivative ratio to vary.
  TuningSettings pid;
  pid.controller = "pid";
  d.form()->setSettings(pid);
  QVERIFY(!d.form()->varyBox("gamma")->isEnabled());
  QVERIFY(d.form()->varyBox("crossover")->isChecked());
  QCOMPARE(d.form()->settings().vary, defaultVariables(*doc.design().find("pid")));
}

void OptimiseDialogTest::applyIsOneUndoStepOfTheCoreTunersDesign() {
  Document doc;
  JobRunner jobs;
  const std::string before = serializeDesign(doc.design());
  OptimiseDialog d(&doc, &jobs);
  d.form()->setSettings(smallProblem());
  d.run();
  QVERIFY(d.isRunning());
  QVERIFY(waitFinished(d));
  QVERIFY2(d.result() && d.result()->found, qPrintable(d.message()));
  QVERIFY(d.applyButton()->isEnabled());
  QCOMPARE(serializeDesign(doc.design()), before);  // nothing changes before Apply

  d.apply();
  QCOMPARE(doc.undoStack()->count(), 1);
  const std::string after = serializeDesign(doc.design());
  QVERIFY(after != before);
  // The core tuner, called directly with the same settings and seed, gives the same design.
  const AutotuneResult core = autotune(paperDesign(), smallProblem());
  QVERIFY(core.found);
  QCOMPARE(after, serializeDesign(core.tuned));

  doc.undoStack()->undo();
  QCOMPARE(serializeDesign(doc.design()), before);
  doc.undoStack()->redo();
  QCOMPARE(serializeDesign(doc.design()), after);
}

void OptimiseDialogTest::tunedDesignIsTheOneTheCommandLineWrites() {
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const QString out = dir.filePath(QStringLiteral("tuned.json"));
  QProcess p;
  p.start(QStringLiteral(RESETLAB_BINARY),
          {QStringLiteral("tune"), QStringLiteral("--controller"), QStringLiteral("reset_b"), QStringLiteral("--objective"),
           QStringLiteral("weighted"), QStringLiteral("--vary"), QStringLiteral("gamma,alpha,crossover"),
           QStringLiteral("--bounds"), QStringLiteral("gamma=-0.5:0.8"), QStringLiteral("--bounds"),
           QStringLiteral("alpha=0.5:1.5"), QStringLiteral("--bounds"), QStringLiteral("crossover=150:260"),
           QStringLiteral("--constraint"), QStringLiteral("pm>=40"), QStringLiteral("--constraint"),
           QStringLiteral("peak_s_db<=6"), QStringLiteral("--seed"), QStringLiteral("7"), QStringLiteral("--budget"),
           QStringLiteral("40"), QStringLiteral("-o"), out});
  QVERIFY(p.waitForFinished(kTimeoutMs));
  QCOMPARE(p.exitCode(), 0);

  Document doc;
  JobRunner jobs;
  OptimiseDialog d(&doc, &jobs);
  d.form()->setSettings(smallProblem());
  d.run();
  QVERIFY(waitFinished(d));
  QVERIFY2(d.result() && d.result()->found, qPrintable(d.message()));
  d.apply();
  QCOMPARE(serializeDesign(doc.design()), serializeDesign(loadDesign(out.toStdString())));
}

void OptimiseDialogTest::cancelStopsWithin100msAndChangesNothing() {
  Document doc;
  JobRunner jobs;
  const std::string before = serializeDesign(doc.design());
  OptimiseDialog d(&doc, &jobs);
  d.form()->setSettings(smallProblem(100000));
  QSignalSpy finished(&d, &OptimiseDialog::runFinished);
  d.run();
  QVERIFY(d.isRunning());
  QTest::qWait(400);  // well into the search
  QVERIFY(d.isRunning());
  QElapsedTimer t;
  t.start();
  d.cancel();
  while (finished.count() == 0 && t.elapsed() < 5000) QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
  const qint64 ms = t.elapsed();
  qInfo("cancel returned in %lld ms", static_cast<long long>(ms));
  QCOMPARE(finished.count(), 1);
  QVERIFY2(ms < 100, qPrintable(QStringLiteral("cancel took %1 ms").arg(ms)));
  QVERIFY(!d.isRunning());
  QVERIFY(d.result() == nullptr);
  QVERIFY(!d.applyButton()->isEnabled());
  QVERIFY(d.message().contains(QStringLiteral("unchanged")));
  QCOMPARE(doc.undoStack()->count(), 0);
  QCOMPARE(serializeDesign(doc.design()), before);
}

void OptimiseDialogTest::badInputIsExplained() {
  Document doc;
  JobRunner jobs;
  OptimiseDialog d(&doc, &jobs);
  TuningSettings s = smallProblem();
  d.form()->setSettings(s);
  d.form()->highBox("gamma")->setValue(-0.5);  // empty bounds: low = high
  d.run();
  QVERIFY(!d.isRunning());
  QVERIFY2(d.message().contains(QStringLiteral("gamma")) && d.message().contains(QStringLiteral("empty")),
           qPrintable(d.message()));

  for (const TuningVariable& v : tuningVariableNames()) d.form()->varyBox(v)->setChecked(false);
  d.run();
  QVERIFY(!d.isRunning());
  QVERIFY2(d.message().contains(QStringLiteral("at least one variable")), qPrintable(d.message()));

  d.form()->setSettings(s);
  d.form()->varyBox("phase_margin")->setChecked(true);  // γ and the PM together
  d.run();
  QVERIFY(!d.isRunning());
  QVERIFY2(d.message().contains(QStringLiteral("phase_margin")), qPrintable(d.message()));
  QCOMPARE(doc.undoStack()->count(), 0);
}

void OptimiseDialogTest::infeasibleConstraintsAreExplained() {
  Document doc;
  JobRunner jobs;
  const std::string before = serializeDesign(doc.design());
  OptimiseDialog d(&doc, &jobs);
  TuningSettings s = smallProblem(20);
  s.constraints = {parseConstraint("pm>=89"), parseConstraint("peak_s_db<=0.5")};
  d.form()->setSettings(s);
  d.run();
  QVERIFY(waitFinished(d));
  QVERIFY(d.result() == nullptr);
  QVERIFY2(d.message().contains(QStringLiteral("No candidate satisfied every constraint")), qPrintable(d.message()));
  QVERIFY(!d.applyButton()->isEnabled());
  QCOMPARE(serializeDesign(doc.design()), before);
}

void OptimiseDialogTest::bestCandidateIsDrawnDashedOnThePlots() {
  MainWindow w;
  w.session()->setIdentificationEnabled(false);
  w.show();
  QElapsedTimer t;
  t.start();
  while (!w.session()->isUpToDate() && t.elapsed() < kTimeoutMs) QTest::qWait(5);
  QVERIFY(w.session()->isUpToDate());
  OptimiseDialog* d = openOptimiseDialog(*w.session(), &w);
  d->form()->setSettings(smallProblem());
  d->run();
  QVERIFY(waitFinished(*d));
  QVERIFY2(d->result() && d->result()->found, qPrintable(d->message()));
  // The candidate travels in the figure data, and every plot that shows it draws it dashed.
  QVERIFY(w.session()->figureData().candidate);
  QCOMPARE(w.session()->figureData().candidate->controller, std::string("reset_b"));
  for (FigureKind kind : {FigureKind::OpenLoopBode, FigureKind::Sensitivity, FigureKind::Tracking}) {
    const QCustomPlot& plot = *w.plotPane()->view(kind)->plot();
    int dashed = 0;
    for (int i = 0; i < plot.graphCount(); ++i)
      if (plot.graph(i)->name().endsWith(QStringLiteral("best so far")) && plot.graph(i)->pen().style() == Qt::DashLine &&
          !plot.graph(i)->data()->isEmpty())
        ++dashed;
    QVERIFY2(dashed >= 1, qPrintable(figureTitle(kind)));
  }
  d->reject();  // closing the dialog takes the candidate off the plots
  QVERIFY(!w.session()->figureData().candidate);
}

QTEST_MAIN(OptimiseDialogTest)
#include "optimise_dialog_test.moc"
