// SPDX-License-Identifier: GPL-3.0-or-later
// The design window on the offscreen platform: edits reach the plots and the metrics, undo
// restores them exactly, files round-trip, a malformed file is reported and changes nothing, and a
// burst of edits ends with the plots of the last edit (no stale result wins).
#include <QCheckBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QHeaderView>
#include <QScreen>
#include <QTableView>
#include <QtTest>
#include <cmath>
#include <exception>
#include <utility>
#include <vector>

#include "figures/figures.hpp"
#include "figures/qcustomplot_include.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/study/study.hpp"
#include "window/autosave.hpp"
#include "window/document.hpp"
#include "window/live_result.hpp"
#include "window/main_window.hpp"
#include "window/session.hpp"
#include "window/metrics_panel.hpp"
#include "window/metrics_model.hpp"
#include "window/parameter_panel.hpp"
#include "window/plot_pane.hpp"
#include "window/plot_view.hpp"
#include "window/recompute_engine.hpp"
#include "window/report_export.hpp"
#include "window/slider_spin.hpp"

using namespace resetlab;
using namespace resetlab::ui;

namespace {

constexpr int kTimeoutMs = 120000;

// Name and (key, value) points of every graph of a plot, in plot order.
using Curves = std::vector<std::pair<QString, std::vector<std::pair<double, double>>>>;

Curves curvesOf(const QCustomPlot& plot, const QString& prefix = {}) {
  Curves out;
  for (int i = 0; i < plot.graphCount(); ++i) {
    const QCPGraph* g = plot.graph(i);
    if (!prefix.isEmpty() && !g->name().startsWith(prefix)) continue;
    std::vector<std::pair<double, double>> points;
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) points.emplace_back(it->key, it->value);
    out.emplace_back(g->name(), std::move(points));
  }
  return out;
}

std::size_t pointCount(const Curves& curves) {
  std::size_t n = 0;
  for (const auto& c : curves) n += c.second.size();
  return n;
}

QCustomPlot& plotOf(const MainWindow& w, FigureKind kind) { return *w.plotPane()->view(kind)->plot(); }

bool waitUpToDate(MainWindow& w) {
  QElapsedTimer t;
  t.start();
  while (!w.session()->isUpToDate() && t.elapsed() < kTimeoutMs) QTest::qWait(5);
  return w.session()->isUpToDate();
}

bool waitIdle(MainWindow& w) {
  QElapsedTimer t;
  t.start();
  while ((!w.session()->isUpToDate() || w.session()->engine()->busy()) && t.elapsed() < kTimeoutMs) QTest::qWait(10);
  QTest::qWait(PlotPane::kStreamIntervalMs * 3);  // the last streamed S/T refresh
  return w.session()->isUpToDate() && !w.session()->engine()->busy();
}

// A window with message boxes replaced by records, and optionally no streamed parts.
struct Fixture {
  explicit Fixture(bool streaming) {
    window.session()->autosave()->setEnabled(false);
    window.setErrorReporter([this](const QString& title, const QString& text) { errors.push_back(title + QStringLiteral(": ") + text); });
    window.setSavePrompt([] { return QMessageBox::Discard; });
    if (!streaming) window.session()->setIdentificationEnabled(false);
    window.show();
  }
  MainWindow window;
  QStringList errors;
};

}  // namespace

class WindowTest : public QObject {
  Q_OBJECT

private Q_SLOTS:
  void initTestCase();
  void metricsAgreeWithTheCore();
  void anEditSignalsOnlyTheMetricsItChanged();
  void gammaSliderChangesControllerAAndUndoRestoresIt();
  void sliderDragIsOneUndoStep();
  void saveOpenRoundTrip();
  void malformedFileIsReportedAndChangesNothing();
  void unreachablePhaseMarginShowsAMessage();
  void valueBeyondTheSliderIsShownAsItIs();
  void draftCurvesAreThinAndRefinedOnesKeepTheirWidth();
  void hoverOnThePseudoSensitivityShowsItsHarmonics();
  void burstOfEditsEndsWithTheLastEdit();
  void exportWritesEachFormatAndReportsFailure();
  void autosaveIsOfferedUntilACleanExit();
  void theNotesFollowTheShownControllers();
  void aWideMetricsTableScrollsInsteadOfWideningTheWindow();
};

void WindowTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("ResetLabTest"));
  QCoreApplication::setApplicationName(QStringLiteral("window_test"));
  QSettings().clear();
  Autosave::discard();
}

void WindowTest::metricsAgreeWithTheCore() {
  Fixture f(false);
  MainWindow& w = f.window;
  QVERIFY(waitUpToDate(w));
  StudyRequest request;
  request.timeDomain = true;
  const auto study = runStudy(paperDesign(), request);
  const MetricsModel& m = *w.metricsPanel()->model();
  for (const ControllerResult& c : study->controllers) {
    const std::string& n = c.spec.name;
    QVERIFY(c.ok() && c.tracking && c.noise);
    QCOMPARE(*m.value("kp", n), c.kp);
    QCOMPARE(*m.value("crossover_hz", n), radPerSecToHz(*c.metrics.crossover));
    QCOMPARE(*m.value("phase_margin_deg", n), *c.metrics.phaseMarginDeg);
    QCOMPARE(*m.value("peak_sensitivity_db", n), c.metrics.peakSensitivityDb);
    QCOMPARE(*m.value("tracking.rms_nm", n), c.tracking->rms * 1e9);
    QCOMPARE(*m.value("noise.max_nm", n), c.noise->max * 1e9);
    QCOMPARE(m.text("stability.h_beta", n), QString::fromUtf8(toString(c.stability.hBeta)));
  }
}

// A new γ for Reset PID A: its value and Δ columns change; the PID's and B's (tuned to the PID's
// high-frequency gain) do not, and the model is not reset (which would repaint every cell).
void WindowTest::anEditSignalsOnlyTheMetricsItChanged() {
  MetricsModel model;
  Design design = paperDesign();
  const StudyResult before = *runStudy(design);
  model.setStudy(before, MetricsModel::Baseline::ShownSoFar);
  const int columns = model.columnCount();
  QCOMPARE(columns, 7);  // metric, then value and Δ of PID, A, B
  std::vector<QString> shown;
  for (int r = 0; r < model.rowCount(); ++r)
    for (int c = 0; c < columns; ++c) shown.push_back(model.data(model.index(r, c), Qt::DisplayRole).toString());

  for (ControllerSpec& c : design.controllers)
    if (c.name == "reset_a") c.parameters.set("gamma", 0.3);
  StudyRequest reuse;
  reuse.previous = &before;
  const StudyResult after = *runStudy(design, reuse);
  QSignalSpy resets(&model, &QAbstractItemModel::modelReset);
  QSignalSpy changes(&model, &QAbstractItemModel::dataChanged);
  model.setStudy(after, MetricsModel::Baseline::ShownSoFar);
  QCOMPARE(resets.count(), 0);
  QVERIFY(changes.count() > 0);
  const auto signalled = [&](int r, int c) {
    for (const QList<QVariant>& args : changes) {
      const auto from = args[0].value<QModelIndex>();
      const auto to = args[1].value<QModelIndex>();
      if (r >= from.row() && r <= to.row() && c >= from.column() && c <= to.column()) return true;
    }
    return false;
  };
  for (int r = 0; r < model.rowCount(); ++r)
    for (int c = 0; c < columns; ++c) {
      const QString now = model.data(model.index(r, c), Qt::DisplayRole).toString();
      if (now != shown[static_cast<std::size_t>(r * columns) + static_cast<std::size_t>(c)])
        QVERIFY2(signalled(r, c), qPrintable(QStringLiteral("row %1, column %2 changed unsignalled").arg(r).arg(c)));
      if (c != 3 && c != 4) QVERIFY2(!signalled(r, c), qPrintable(QStringLiteral("row %1, column %2").arg(r).arg(c)));
    }
  QCOMPARE(*model.value("gamma", "reset_a"), 0.3);
  QCOMPARE(*model.value("kp", "reset_a"), after.find("reset_a")->kp);
  QVERIFY(!model.data(model.index(MetricsModel::rowOf("phase_margin_deg"), 4), Qt::DisplayRole)
               .toString()
               .isEmpty());  // its Δ
}

void WindowTest::gammaSliderChangesControllerAAndUndoRestoresIt() {
  Fixture f(false);
  MainWindow& w = f.window;
  QVERIFY(waitUpToDate(w));
  // The paper's numbers for Controller A with the default stage (DESIGN §4, paper §V.A).
  QVERIFY(w.metricsPanel()->model()->value("kp", "reset_a").has_value());
  QVERIFY(std::abs(*w.metricsPanel()->model()->value("kp", "reset_a") / 9.24e5 - 1.0) < 0.01);
  QVERIFY(std::abs(*w.metricsPanel()->model()->value("phase_margin_deg", "reset_a") - 45.0) < 0.1);

  ParameterPanel* panel = w.parameterPanel();
  panel->selectController("reset_a");
  panel->autoBox("gamma")->setChecked(false);
  QVERIFY(w.session()->document()->design().find("reset_a")->parameters.number("gamma").has_value());
  QVERIFY(waitUpToDate(w));

  const QString a = QStringLiteral("Reset PID A");
  const QString pid = QStringLiteral("PID");
  const Curves bodeA = curvesOf(plotOf(w, FigureKind::OpenLoopBode), a);
  const Curves bodePid = curvesOf(plotOf(w, FigureKind::OpenLoopBode), pid);
  const Curves sensA = curvesOf(plotOf(w, FigureKind::Sensitivity), a);
  const Curves trackA = curvesOf(plotOf(w, FigureKind::Tracking), a);
  QVERIFY(pointCount(bodeA) > 100);
  QVERIFY(pointCount(bodePid) > 100);
  QVERIFY(pointCount(trackA) > 100);
  const auto pm = w.metricsPanel()->model()->value("phase_margin_deg", "reset_a");
  const auto rms = w.metricsPanel()->model()->value("tracking.rms_nm", "reset_a");
  const auto gammaBefore = w.session()->document()->design().find("reset_a")->parameters.number("gamma");
  QVERIFY(pm && rms && gammaBefore);

  QSlider* slider = panel->control("gamma")->slider();
  slider->setValue(slider->value() - 100);  // γ − 0.199: more reset
  const double gammaAfter = *w.session()->document()->design().find("reset_a")->parameters.number("gamma");
  QVERIFY(std::abs(gammaAfter - (*gammaBefore - 0.199)) < 2e-3);
  QVERIFY(waitUpToDate(w));
  QCOMPARE(*w.metricsPanel()->model()->value("gamma", "reset_a"), gammaAfter);
  QVERIFY(curvesOf(plotOf(w, FigureKind::OpenLoopBode), a) != bodeA);
  QVERIFY(curvesOf(plotOf(w, FigureKind::Sensitivity), a) != sensA);
  QVERIFY(curvesOf(plotOf(w, FigureKind::Tracking), a) != trackA);
  QVERIFY(*w.metricsPanel()->model()->value("phase_margin_deg", "reset_a") != *pm);
  QVERIFY(*w.metricsPanel()->model()->value("tracking.rms_nm", "reset_a") != *rms);
  // γ of A does not touch the PID.
  QVERIFY(curvesOf(plotOf(w, FigureKind::OpenLoopBode), pid) == bodePid);

  w.session()->document()->undoStack()->undo();
  QVERIFY(waitUpToDate(w));
  QCOMPARE(*w.session()->document()->design().find("reset_a")->parameters.number("gamma"), *gammaBefore);
  QVERIFY(curvesOf(plotOf(w, FigureKind::OpenLoopBode), a) == bodeA);
  QVERIFY(curvesOf(plotOf(w, FigureKind::Sensitivity), a) == sensA);
  QVERIFY(curvesOf(plotOf(w, FigureKind::Tracking), a) == trackA);
  QCOMPARE(*w.metricsPanel()->model()->value("phase_margin_deg", "reset_a"), *pm);
  QCOMPARE(*w.metricsPanel()->model()->value("tracking.rms_nm", "reset_a"), *rms);
  QVERIFY(std::abs(panel->control("gamma")->value() - *gammaBefore) < 1e-3);
}

void WindowTest::sliderDragIsOneUndoStep() {
  Fixture f(false);
  MainWindow& w = f.window;
  QVERIFY(waitUpToDate(w));
  w.parameterPanel()->selectController("reset_b");
  const double alpha0 = w.session()->document()->design().find("reset_b")->parameters.number("alpha").value();
  QSlider* slider = w.parameterPanel()->control("alpha")->slider();
  const int count0 = w.session()->document()->undoStack()->count();
  slider->setSliderDown(true);
  for (int k = 1; k <= 5; ++k) slider->setValue(slider->value() + 10);
  slider->setSliderDown(false);
  QCOMPARE(w.session()->document()->undoStack()->count(), count0 + 1);
  QVERIFY(w.session()->document()->design().find("reset_b")->parameters.number("alpha").value() > alpha0 + 0.05);
  // A second, separate move is a second step.
  slider->setValue(slider->value() + 10);
  QCOMPARE(w.session()->document()->undoStack()->count(), count0 + 2);
  w.session()->document()->undoStack()->undo();
  w.session()->document()->undoStack()->undo();
  QCOMPARE(w.session()->document()->design().find("reset_b")->parameters.number("alpha").value(), alpha0);
  QVERIFY(!w.session()->document()->isModified());
}

void WindowTest::saveOpenRoundTrip() {
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const QString path = dir.filePath(QStringLiteral("round_trip.json"));
  Fixture f(false);
  MainWindow& w = f.window;
  QVERIFY(waitUpToDate(w));
  w.parameterPanel()->selectController("reset_a");
  w.parameterPanel()->control("alpha")->spinBox()->setValue(0.85);
  w.parameterPanel()->designControl(kMass)->spinBox()->setValue(2.5);
  QVERIFY(w.session()->document()->isModified());
  QVERIFY(w.isWindowModified());
  const std::string saved = serializeDesign(w.session()->document()->design());

  QVERIFY(w.saveFile(path));
  QVERIFY(f.errors.isEmpty());
  QVERIFY(!w.session()->document()->isModified());
  QVERIFY(!w.isWindowModified());
  QCOMPARE(w.session()->document()->filePath(), path);
  QVERIFY(w.windowTitle().startsWith(QStringLiteral("round_trip.json")));
  QFile file(path);
  QVERIFY(file.open(QIODevice::ReadOnly));
  const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
  QCOMPARE(json.value(QStringLiteral("schema")).toString(), QStringLiteral("resetlab.design/1"));
  QCOMPARE(json.value(QStringLiteral("plant")).toObject().value(QStringLiteral("mass_kg")).toDouble(), 2.5);

  w.newDesign();
  QCOMPARE(w.session()->document()->design().find("reset_a")->parameters.number("alpha").value(), 0.7);
  QVERIFY(w.session()->document()->filePath().isEmpty());

  QVERIFY(w.openFile(path));
  QCOMPARE(serializeDesign(w.session()->document()->design()), saved);
  QCOMPARE(w.session()->document()->design().find("reset_a")->parameters.number("alpha").value(), 0.85);
  QCOMPARE(w.session()->document()->design().plant.model.mass, 2.5);
  QVERIFY(!w.session()->document()->isModified());
  QCOMPARE(w.session()->document()->undoStack()->count(), 0);
  QVERIFY(waitUpToDate(w));
  QCOMPARE(w.parameterPanel()->control("alpha")->value(), 0.85);
  QCOMPARE(w.session()->currentResult()->study->design.plant.model.mass, 2.5);
}

void WindowTest::malformedFileIsReportedAndChangesNothing() {
  QTemporaryDir dir;
  Fixture f(false);
  MainWindow& w = f.window;
  QVERIFY(waitUpToDate(w));
  w.parameterPanel()->selectController("reset_a");
  w.parameterPanel()->control("alpha")->spinBox()->setValue(0.9);
  QVERIFY(waitUpToDate(w));
  const std::string before = serializeDesign(w.session()->document()->design());
  const int steps = w.session()->document()->undoStack()->count();
  const Curves bode = curvesOf(plotOf(w, FigureKind::OpenLoopBode));

  const std::vector<QByteArray> bad = {
      QByteArray("{ \"schema\": \"resetlab.design/1\", \"plant\": "),                            // not JSON
      QByteArray("{ \"schema\": \"resetlab.design/1\", \"plant\": { \"mass_kg\": -1 } }"),       // bad value
      QByteArray("{ \"schema\": \"resetlab.design/7\" }"),                                         // wrong schema
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const QString path = dir.filePath(QStringLiteral("bad%1.json").arg(i));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(bad[i]);
    file.close();
    // The loader's own message is what the user must see.
    QString expected;
    try {
      loadDesign(path.toStdString());
      QFAIL("the loader accepted a malformed file");
    } catch (const std::exception& e) {
      expected = QString::fromStdString(e.what());
    }
    f.errors.clear();
    QVERIFY(!w.openFile(path));
    QCOMPARE(f.errors.size(), 1);
    QVERIFY2(f.errors.front().contains(expected), qPrintable(f.errors.front()));
    QVERIFY(w.statusText().contains(expected));
    QCOMPARE(serializeDesign(w.session()->document()->design()), before);
    QCOMPARE(w.session()->document()->undoStack()->count(), steps);
    QVERIFY(w.session()->document()->isModified());
    QVERIFY(w.session()->document()->filePath().isEmpty());
  }
  QTest::qWait(50);
  QVERIFY(w.session()->isUpToDate());
  QVERIFY(curvesOf(plotOf(w, FigureKind::OpenLoopBode)) == bode);
}

void WindowTest::unreachablePhaseMarginShowsAMessage() {
  Fixture f(false);
  MainWindow& w = f.window;
  QVERIFY(waitUpToDate(w));
  w.parameterPanel()->selectController("reset_a");
  // With γ solved in (−1, 1) the reset lead cannot reach an 85° phase margin at 150 Hz.
  w.parameterPanel()->control("phase_margin_deg")->spinBox()->setValue(85.0);
  QVERIFY(waitUpToDate(w));
  const ControllerResult* a = w.session()->currentResult()->study->find("reset_a");
  QVERIFY(a && !a->ok());
  QCOMPARE(w.metricsPanel()->model()->text("kp", "reset_a"), QStringLiteral("cannot compute"));
  QVERIFY(!w.metricsPanel()->model()->value("phase_margin_deg", "reset_a").has_value());
  QVERIFY(w.metricsPanel()->problemsText().contains(QString::fromStdString(*a->error)));
  // No curve of A anywhere, and no NaN in any curve.
  for (FigureKind kind : kPlotGridFigures) {
    const Curves curves = curvesOf(plotOf(w, kind));
    for (const auto& [name, points] : curves) {
      QVERIFY2(!name.startsWith(QStringLiteral("Reset PID A")) || points.empty(), qPrintable(name));
      for (const auto& [x, y] : points) QVERIFY(std::isfinite(x) && std::isfinite(y));
    }
  }
  // The other controllers are still drawn.
  QVERIFY(pointCount(curvesOf(plotOf(w, FigureKind::OpenLoopBode), QStringLiteral("Reset PID B"))) > 100);
}

// A design file may hold a phase margin of 89° (valid: 0 < PM < 180°) while the slider spans
// 5–85°: the box must show 89°, not the 85° the slider stops at.
void WindowTest::valueBeyondTheSliderIsShownAsItIs() {
  ParameterPanel panel;
  Design d = paperDesign();
  d.controllers[1].phaseMarginDeg = 89.0;
  panel.setDesign(d);
  panel.selectController("reset_a");
  SliderSpin* pm = panel.control("phase_margin_deg");
  QCOMPARE(pm->spinBox()->value(), 89.0);
  QCOMPARE(pm->slider()->value(), pm->slider()->maximum());
  panel.setDesign(paperDesign());
  panel.selectController("reset_a");
  QCOMPARE(pm->spinBox()->value(), 45.0);
  QCOMPARE(pm->spinBox()->maximum(), 85.0);  // back to its own range
}

// While results keep coming the curves are drawn 1 px wide; full quality gives them back their
// widths, and so does every export.
void WindowTest::draftCurvesAreThinAndRefinedOnesKeepTheirWidth() {
  const auto study = runStudy(paperDesign());
  FigureData data;
  data.study = study.get();
  PlotView view(FigureKind::OpenLoopBode);
  const auto widest = [&view] {
    double w = 0.0;
    for (int i = 0; i < view.plot()->graphCount(); ++i) w = std::max(w, view.plot()->graph(i)->pen().widthF());
    return w;
  };
  view.showData(data);
  const double full = widest();
  QVERIFY(full > 1.0);
  view.setDraft(true);
  QCOMPARE(widest(), 1.0);
  view.showData(data);  // a new result while in draft: thin at once
  QCOMPARE(widest(), 1.0);
  QTemporaryDir dir;
  QVERIFY(view.exportTo(dir.filePath(QStringLiteral("bode.png"))));
  QCOMPARE(widest(), 1.0);  // still a draft on screen after the export
  view.refine();
  QCOMPARE(widest(), full);
}

// DESIGN §3.11 in the window: hovering the |S_∞| curve of Reset PID A names the harmonics it sums.
void WindowTest::hoverOnThePseudoSensitivityShowsItsHarmonics() {
  Fixture f(false);
  MainWindow& w = f.window;
  QVERIFY(waitUpToDate(w));
  PlotView* view = w.plotPane()->view(FigureKind::Sensitivity);
  QCustomPlot& plot = *view->plot();
  plot.replot();
  const QCPGraph* pseudo = nullptr;
  for (int i = 0; i < plot.graphCount(); ++i)
    if (plot.graph(i)->name() == QStringLiteral("Reset PID A |S_∞|")) pseudo = plot.graph(i);
  QVERIFY(pseudo);
  const auto point = pseudo->data()->findBegin(300.0);  // a frequency where the curve stands alone
  const QPointF pixel(pseudo->keyAxis()->coordToPixel(point->key), pseudo->valueAxis()->coordToPixel(point->value));
  QMouseEvent move(QEvent::MouseMove, pixel, plot.mapToGlobal(pixel.toPoint()), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
  QCoreApplication::sendEvent(&plot, &move);
  const QString text = view->readoutText();
  QVERIFY2(text.contains(QStringLiteral("|S¹|")) && text.contains(QStringLiteral("|S³|")) && text.contains(QStringLiteral("resets per period")),
           qPrintable(text));
}

void WindowTest::burstOfEditsEndsWithTheLastEdit() {
  Fixture f(true);  // identification streaming on: it must be cancelled and restarted
  MainWindow& w = f.window;
  QVERIFY(waitUpToDate(w));
  ParameterPanel* panel = w.parameterPanel();
  panel->selectController("reset_a");
  panel->autoBox("gamma")->setChecked(false);
  QSlider* gamma = panel->control("gamma")->slider();
  QSlider* crossover = panel->crossoverControl("reset_b")->slider();
  for (int k = 0; k < 40; ++k) {
    gamma->setValue(gamma->value() + ((k % 3) ? -7 : 5));
    if (k % 4 == 0) crossover->setValue(crossover->value() + 3);
    if (k == 2) panel->designControl(kMass)->spinBox()->setValue(1.9);
    // Let some requests start so that later ones cancel work in progress, and a few finish.
    if (k % 10 == 9) QTest::qWait(60);
    else if (k % 5 == 0) QTest::qWait(3);
  }
  QVERIFY(waitIdle(w));
  const Design last = w.session()->document()->design();
  QCOMPARE(serializeDesign(w.session()->currentResult()->study->design), serializeDesign(last));
  QCOMPARE(*w.metricsPanel()->model()->value("gamma", "reset_a"), *last.find("reset_a")->parameters.number("gamma"));

  // Once results stop, every figure is redrawn in full quality.
  for (PlotView* v : w.plotPane()->views()) QTRY_VERIFY_WITH_TIMEOUT(!v->isDraft(), 5000);

  // The plots equal the figures built directly from the last design by a fresh study, with the
  // points computed by the figures themselves (not kept from result to result as the window's are).
  StudyRequest request;
  request.harmonics = true;
  request.timeDomain = true;
  request.identification = true;
  const auto reference = runStudy(last, request);
  FigureData expectedData;
  expectedData.study = reference.get();
  expectedData.identified = identifiedPoints(*reference);
  expectedData.compact = true;
  for (FigureKind kind : kPlotGridFigures) {
    QCustomPlot expected;
    expected.resize(plotOf(w, kind).size());
    buildFigure(kind, expected, expectedData);
    QVERIFY2(curvesOf(plotOf(w, kind)) == curvesOf(expected), qPrintable(figureTitle(kind)));
  }
}

void WindowTest::exportWritesEachFormatAndReportsFailure() {
  QTemporaryDir dir;
  Fixture f(false);
  MainWindow& w = f.window;
  QVERIFY(waitUpToDate(w));
  PlotView* view = w.plotPane()->view(FigureKind::OpenLoopBode);
  QStringList reported;
  view->setErrorReporter([&reported](const QString& text) { reported << text; });
  for (const char* suffix : {"png", "pdf", "svg"}) {
    const QString path = dir.filePath(QStringLiteral("bode.") + QString::fromLatin1(suffix));
    QVERIFY(view->exportTo(path));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray head = file.read(8);
    if (QByteArray(suffix) == "png") QVERIFY(head.startsWith("\x89PNG"));
    if (QByteArray(suffix) == "pdf") QVERIFY(head.startsWith("%PDF"));
    if (QByteArray(suffix) == "svg") QVERIFY(head.startsWith("<?xml"));
  }
  QCOMPARE(QImage(dir.filePath(QStringLiteral("bode.png"))).width(), 2 * view->plot()->width());
  QVERIFY(reported.isEmpty());
  QVERIFY(!view->exportTo(dir.filePath(QStringLiteral("missing/folder/bode.png"))));
  QVERIFY(!view->exportTo(dir.filePath(QStringLiteral("bode.bmp"))));
  QCOMPARE(reported.size(), 2);
  QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("bode.bmp"))));

  // The report of the design on screen, through the report renderer.
  const QString report = dir.filePath(QStringLiteral("report.pdf"));
  QSignalSpy exported(w.reportExport(), &ReportExport::finished);
  QVERIFY(w.exportReportTo(report));
  QVERIFY(exported.wait(kTimeoutMs));
  QCOMPARE(exported.front().front().value<ReportExport::Outcome>(), ReportExport::Outcome::Written);
  QFile pdf(report);
  QVERIFY(pdf.open(QIODevice::ReadOnly));
  QVERIFY(pdf.read(4) == "%PDF");
  QVERIFY(f.errors.isEmpty());
  QVERIFY(!w.exportReportTo(dir.filePath(QStringLiteral("missing/folder/report.pdf"))));
  QCOMPARE(f.errors.size(), 1);
}

void WindowTest::autosaveIsOfferedUntilACleanExit() {
  Autosave::discard();
  QSettings().remove(QStringLiteral("autosave"));
  std::string edited;
  {
    Fixture f(false);
    MainWindow& w = f.window;
    w.parameterPanel()->selectController("reset_b");
    w.parameterPanel()->control("alpha")->spinBox()->setValue(1.1);
    edited = serializeDesign(w.session()->document()->design());
    QVERIFY(w.session()->autosave()->saveNow());
    QVERIFY(QFile::exists(Autosave::path()));
    QCOMPARE(Autosave::pendingRecovery(), QFileInfo(Autosave::path()).absoluteFilePath());
    // The window is destroyed without a clean exit, as in a crash.
  }
  QVERIFY(!Autosave::pendingRecovery().isEmpty());
  {
    Fixture f(false);
    MainWindow& w = f.window;
    QVERIFY(w.restoreAutosave(Autosave::pendingRecovery(), Autosave::recoverySource()));
    QCOMPARE(serializeDesign(w.session()->document()->design()), edited);
    QVERIFY(w.session()->document()->isModified());
    w.close();  // Discard at the prompt: a clean exit
  }
  QVERIFY(!QFile::exists(Autosave::path()));
  QVERIFY(Autosave::pendingRecovery().isEmpty());
}

QTEST_MAIN(WindowTest)
// The notes under the metrics speak of the controllers the plots and the metrics show: A and B
// of the paper both have an unstable base linear loop (γ = 1), and hiding B drops its note.
void WindowTest::theNotesFollowTheShownControllers() {
  Fixture f(false);
  MainWindow& w = f.window;
  QVERIFY(waitUpToDate(w));
  const QString unstableA = QStringLiteral("Reset PID A: the base linear loop (γ = 1) is unstable");
  const QString unstableB = QStringLiteral("Reset PID B: the base linear loop (γ = 1) is unstable");
  QVERIFY2(w.metricsPanel()->problemsText().contains(unstableA) && w.metricsPanel()->problemsText().contains(unstableB), qPrintable(w.metricsPanel()->problemsText()));
  w.session()->setShownControllers({"pid", "reset_a"});
  QVERIFY(w.metricsPanel()->problemsText().contains(unstableA));
  QVERIFY2(!w.metricsPanel()->problemsText().contains(unstableB), qPrintable(w.metricsPanel()->problemsText()));
  w.session()->setShownControllers({"pid"});
  QVERIFY2(w.metricsPanel()->problemsText().isEmpty(), qPrintable(w.metricsPanel()->problemsText()));
  w.session()->setShownControllers({"pid", "reset_a", "reset_b"});
  QVERIFY(w.metricsPanel()->problemsText().contains(unstableB));
}

// Four controllers (the remedy example) need a metrics table wider than its share of the screen
// (40 %): the table stops there and scrolls, with its scroll bar below the last row, so no row is
// hidden and the table does not push the window past the screen's edge.
void WindowTest::aWideMetricsTableScrollsInsteadOfWideningTheWindow() {
  Fixture f(false);
  MainWindow& w = f.window;
  QVERIFY(w.openExample(QStringLiteral("remedy_design.json")));
  QVERIFY(waitUpToDate(w));
  QTableView* table = nullptr;
  for (QTableView* t : w.findChildren<QTableView*>())
    if (t->model() == w.metricsPanel()->model()) table = t;
  QVERIFY(table);
  const int cap = static_cast<int>(0.4 * table->screen()->availableGeometry().width());
  const int content = table->horizontalHeader()->length() + 2 * table->frameWidth();
  QVERIFY2(table->minimumWidth() <= cap, qPrintable(QStringLiteral("%1 > %2").arg(table->minimumWidth()).arg(cap)));
  QVERIFY(content > cap);  // four controllers: nine columns
  QCOMPARE(table->horizontalScrollBarPolicy(), Qt::ScrollBarAlwaysOn);
  const int rows = table->verticalHeader()->length();
  QVERIFY2(table->viewport()->height() >= rows,
           qPrintable(QStringLiteral("viewport %1 < rows %2").arg(table->viewport()->height()).arg(rows)));
}

#include "window_test.moc"
