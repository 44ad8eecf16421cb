// SPDX-License-Identifier: GPL-3.0-or-later
// The window on a measured stage (DESIGN §3.12): File > Import measured FRF… makes the data the
// stage in one undo step, the Stage tab draws them with the fitted model, the switch between data
// and model is one undo step each way, and a malformed file changes nothing. The oracle for the
// numbers is the model the data were computed from (the paper's Kp for Controller A).
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTextStream>
#include <QUndoStack>
#include <QtTest>
#include <cmath>

#include "figures/qcustomplot_include.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/lti/loop_metrics.hpp"
#include "window/autosave.hpp"
#include "window/design_edit.hpp"
#include "window/parameter_panel.hpp"
#include "window/slider_spin.hpp"
#include "window/document.hpp"
#include "window/main_window.hpp"
#include "window/session.hpp"
#include "window/metrics_panel.hpp"
#include "window/stage_pane.hpp"
#include "window/metrics_model.hpp"
#include "window/plot_view.hpp"
#include "window/recompute_engine.hpp"

using namespace resetlab;
using namespace resetlab::ui;

namespace {

constexpr int kTimeoutMs = 60000;

bool waitUpToDate(MainWindow& w) {
  QElapsedTimer t;
  t.start();
  while (!w.session()->isUpToDate() && t.elapsed() < kTimeoutMs) QTest::qWait(5);
  return w.session()->isUpToDate();
}

// The default stage 1/(ms² + cs + k) at 2000 points from 1 Hz to 10 kHz, as a measurement file.
QString writeDefaultStage(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Text)) return {};
  QTextStream out(&f);
  out << "hz,re,im\n";
  const MassSpringDamper m = paperDesign().plant.model;
  for (double w : logspace(2.0 * M_PI, 2.0 * M_PI * 1e4, 2000)) {
    const std::complex<double> s(0.0, w);
    const std::complex<double> p = 1.0 / (m.mass * s * s + m.damping * s + m.stiffness);
    out << QString::number(w / (2.0 * M_PI), 'g', 17) << ',' << QString::number(p.real(), 'g', 17) << ','
        << QString::number(p.imag(), 'g', 17) << '\n';
  }
  return path;
}

std::size_t pointsOfGraphStartingWith(QCustomPlot& plot, const QString& prefix) {
  for (int i = 0; i < plot.graphCount(); ++i)
    if (plot.graph(i)->name().startsWith(prefix)) return static_cast<std::size_t>(plot.graph(i)->data()->size());
  return 0;
}

// A window with message boxes replaced by records and no identification sweep.
struct Window {
  Window() {
    window.session()->autosave()->setEnabled(false);
    window.setErrorReporter([this](const QString& title, const QString& text) { errors << title + QStringLiteral(": ") + text; });
    window.session()->setIdentificationEnabled(false);
    window.show();
  }
  MainWindow window;
  QStringList errors;
};

}  // namespace

class StageWindowTest : public QObject {
  Q_OBJECT

private Q_SLOTS:
  void importSwitchAndUndo();
  void malformedFileChangesNothing();
};

void StageWindowTest::importSwitchAndUndo() {
  QTemporaryDir dir;
  Window f;
  MainWindow& w = f.window;
  QStringList& errors = f.errors;
  QVERIFY(waitUpToDate(w));
  const std::string original = serializeDesign(w.session()->document()->design());
  const QString csv = writeDefaultStage(dir.filePath(QStringLiteral("stage.csv")));
  QVERIFY(!csv.isEmpty());

  QVERIFY(w.importFrfFile(csv));
  QVERIFY2(errors.isEmpty(), qPrintable(errors.join(QLatin1Char('\n'))));
  QCOMPARE(w.session()->document()->design().plant.kind, PlantKind::MeasuredFrf);
  QCOMPARE(w.session()->document()->undoStack()->count(), 1);
  QVERIFY(waitUpToDate(w));
  // The data are the model: the paper's Kp for Controller A, PM 45°.
  const auto kp = w.metricsPanel()->model()->value("kp", "reset_a");
  QVERIFY(kp && std::abs(*kp / 9.24e5 - 1.0) < 0.01);
  QVERIFY(std::abs(*w.metricsPanel()->model()->value("phase_margin_deg", "reset_a") - 45.0) < 0.05);

  // The Stage tab: the 2000 measured points, the full-order model the time domain runs, and the
  // mass-spring-damper fit the feedforward takes its mass from.
  w.tabs()->setCurrentWidget(w.stagePane());
  QTest::qWait(50);
  QCustomPlot& stage = *w.stagePane()->plot();
  QCOMPARE(pointsOfGraphStartingWith(stage, QStringLiteral("measured FRF")), std::size_t{2000});
  QVERIFY(pointsOfGraphStartingWith(stage, QStringLiteral("full-order model")) > 100);
  QVERIFY(pointsOfGraphStartingWith(stage, QStringLiteral("mass-spring-damper fit")) > 100);

  // The model order in the stage panel: "auto" (0) by default; 6 makes the time domain run a
  // model of order 6, in one undo step; an order beyond 30 is refused and changes nothing.
  SliderSpin* order = w.parameterPanel()->designControl(kModelOrder);
  QVERIFY(order && order->isEnabled());
  QCOMPARE(order->spinBox()->value(), 0.0);
  const int before = w.session()->document()->undoStack()->count();
  order->spinBox()->setValue(6.0);
  QCOMPARE(w.session()->document()->design().plant.modelOrder, std::optional<int>(6));
  QCOMPARE(w.session()->document()->undoStack()->count(), before + 1);
  QVERIFY(waitUpToDate(w));
  const std::shared_ptr<const StudyResult> fitted = w.session()->currentResult()->study;
  QVERIFY(fitted->fullOrderFit && fitted->fullOrderFit->order() == 6);
  Design tooHigh = w.session()->document()->design();
  QVERIFY_THROWS_EXCEPTION(InputError, applyEdit(tooHigh, ParameterKey{kModelOrder, std::string()}, 31.0));
  QCOMPARE(tooHigh.plant.modelOrder, std::optional<int>(6));
  w.session()->document()->undoStack()->undo();
  QVERIFY(!w.session()->document()->design().plant.modelOrder);
  QVERIFY(waitUpToDate(w));

  // To the model: the fit of noise-free data is the stage itself (0.1 %).
  QVERIFY(w.useMeasuredStage(false));
  QCOMPARE(w.session()->document()->undoStack()->count(), 2);
  const PlantSpec& model = w.session()->document()->design().plant;
  QCOMPARE(model.kind, PlantKind::MassSpringDamper);
  QVERIFY(std::abs(model.model.mass / 1.759 - 1.0) < 1e-3);
  QVERIFY(std::abs(model.model.damping / 24.52 - 1.0) < 1e-3);
  QVERIFY(std::abs(model.model.stiffness / 2.137e5 - 1.0) < 1e-3);
  QVERIFY(waitUpToDate(w));

  // Back to the data, then undo everything: the design is the one we started from.
  QVERIFY(w.useMeasuredStage(true));
  QCOMPARE(w.session()->document()->design().plant.kind, PlantKind::MeasuredFrf);
  while (w.session()->document()->undoStack()->canUndo()) w.session()->document()->undoStack()->undo();
  QCOMPARE(serializeDesign(w.session()->document()->design()), original);
  QVERIFY(waitUpToDate(w));
  QVERIFY(std::abs(*w.metricsPanel()->model()->value("kp", "reset_a") / 9.24e5 - 1.0) < 0.01);
}

void StageWindowTest::malformedFileChangesNothing() {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("bad.csv"));
  {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Text));
    f.write("hz,re,im\n10,1e-6,0\n5,1e-6,0\n");
  }
  Window f;
  MainWindow& w = f.window;
  QStringList& errors = f.errors;
  QVERIFY(waitUpToDate(w));
  const std::string before = serializeDesign(w.session()->document()->design());
  QVERIFY(!w.importFrfFile(path));
  QCOMPARE(errors.size(), 1);
  QVERIFY2(errors.front().contains(QStringLiteral("bad.csv:3")), qPrintable(errors.front()));
  QCOMPARE(serializeDesign(w.session()->document()->design()), before);
  QCOMPARE(w.session()->document()->undoStack()->count(), 0);
  // And to the data without data: a message, nothing changes.
  errors.clear();
  QVERIFY(!w.useMeasuredStage(true));
  QCOMPARE(errors.size(), 1);
  QCOMPARE(serializeDesign(w.session()->document()->design()), before);
}

QTEST_MAIN(StageWindowTest)
#include "stage_window_test.moc"
