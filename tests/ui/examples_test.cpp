// SPDX-License-Identifier: GPL-3.0-or-later
// File → Open Example on the offscreen platform: the menu holds one entry per example of the
// index (resources/examples/examples.json), and each opens from it unmodified, equal to its file
// in the source tree, and is computed without an error. Its metrics show no Δ: they are not a
// change from the example opened before it.
#include <QAction>
#include <QDir>
#include <QElapsedTimer>
#include <QMenu>
#include <QMenuBar>
#include <QStandardPaths>
#include <QtTest>
#include <filesystem>

#include "resetlab/base/errors.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/study/study.hpp"
#include "window/session.hpp"
#include "window/autosave.hpp"
#include "window/document.hpp"
#include "window/example_menu.hpp"
#include "window/live_result.hpp"
#include "window/main_window.hpp"
#include "window/metrics_model.hpp"
#include "window/metrics_panel.hpp"
#include "window/recompute_engine.hpp"
#include "test_sources.hpp"

using namespace resetlab;
using namespace resetlab::ui;
using namespace resetlab::ui::testing;

namespace {

constexpr int kTimeoutMs = 120000;

QString examplesDir() {
  return sourceDir() + QStringLiteral("/resources/examples");
}

QMenu* exampleMenu(MainWindow& w) {
  for (QAction* top : w.menuBar()->actions())
    if (top->menu())
      for (QAction* a : top->menu()->actions())
        if (a->menu() && a->text().remove(QLatin1Char('&')) == QStringLiteral("Open Example")) return a->menu();
  return nullptr;
}

}  // namespace

class ExamplesTest : public QObject {
  Q_OBJECT

private Q_SLOTS:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
  void theMenuHasOneEntryPerExample();
  void eachOpensFromTheMenuUnmodifiedAndComputes();
  void anUnknownExampleIsRefused();
};

void ExamplesTest::theMenuHasOneEntryPerExample() {
  MainWindow w;
  QMenu* menu = exampleMenu(w);
  QVERIFY(menu);
  const std::vector<Example> examples = builtinExamples();
  QCOMPARE(menu->actions().size(), static_cast<qsizetype>(examples.size()));
  for (std::size_t i = 0; i < examples.size(); ++i) {
    const QAction* a = menu->actions().at(static_cast<qsizetype>(i));
    QCOMPARE(a->text(), examples[i].title);
    QCOMPARE(a->statusTip(), examples[i].description);
    QVERIFY(a->isEnabled());
  }
}

void ExamplesTest::eachOpensFromTheMenuUnmodifiedAndComputes() {
  MainWindow w;
  w.session()->autosave()->setEnabled(false);
  QStringList errors;
  w.setErrorReporter([&errors](const QString& title, const QString& text) { errors << title + QStringLiteral(": ") + text; });
  w.setSavePrompt([] { return QMessageBox::Discard; });
  w.session()->setIdentificationEnabled(false);
  w.show();
  QMenu* menu = exampleMenu(w);
  QVERIFY(menu);
  for (QAction* action : menu->actions()) {
    const QString file = action->data().toString();
    const std::string where = file.toStdString();
    action->trigger();
    QVERIFY2(errors.isEmpty(), qPrintable(errors.join(QLatin1Char('\n'))));
    QVERIFY2(!w.session()->document()->isModified(), where.c_str());
    QVERIFY2(w.session()->document()->filePath().isEmpty(), where.c_str());
    // The design is the file's, its data read from the examples folder of the data location.
    const std::filesystem::path source = (examplesDir() + QLatin1Char('/') + file).toStdString();
    const Design expected = loadDesign(source);
    const Design& shown = w.session()->document()->design();
    const std::filesystem::path dataDir = shown.plant.frfFile.empty() ? source.parent_path()
                                                                      : std::filesystem::path(shown.plant.frfFile).parent_path();
    QCOMPARE(QString::fromStdString(serializeDesign(shown, dataDir)),
             QString::fromStdString(serializeDesign(expected, source.parent_path())));
    if (!shown.plant.frfFile.empty()) {
      QCOMPARE(QString::fromStdString(dataDir.string()), QDir::cleanPath(exampleDataFolder()));
      QVERIFY(shown.plant.frf && expected.plant.frf);
      QVERIFY(shown.plant.frf->response == expected.plant.frf->response);
    }
    // Computed: every controller tuned, with its runs.
    QElapsedTimer t;
    t.start();
    while ((!w.session()->isUpToDate() || w.session()->engine()->busy()) && t.elapsed() < kTimeoutMs) QTest::qWait(10);
    QVERIFY2(w.session()->isUpToDate(), where.c_str());
    const LiveResult* result = w.session()->currentResult();
    QVERIFY(result);
    QVERIFY2(!result->error, (where + ": " + result->error.value_or("")).c_str());
    QCOMPARE(result->study->controllers.size(), expected.controllers.size());
    for (const ControllerResult& c : result->study->controllers) {
      QVERIFY2(c.ok(), (where + ": " + c.spec.name + ": " + c.error.value_or("")).c_str());
      QVERIFY2(!c.timeDomainError, (where + ": " + c.spec.name + ": " + c.timeDomainError.value_or("")).c_str());
    }
    const MetricsModel* metrics = w.metricsPanel()->model();
    for (int column = 2; column < metrics->columnCount(); column += 2)  // metric, then value and Δ
      for (int row = 0; row < metrics->rowCount(); ++row)
        QVERIFY2(metrics->data(metrics->index(row, column), Qt::DisplayRole).toString().isEmpty(),
                 qPrintable(QStringLiteral("%1: a Δ in row %2, column %3").arg(file).arg(row).arg(column)));
  }
}

void ExamplesTest::anUnknownExampleIsRefused() {
  QVERIFY_THROWS_EXCEPTION(InputError, loadBuiltinExample(QStringLiteral("no_such_example.json")));
}

QTEST_MAIN(ExamplesTest)
#include "examples_test.moc"
