// SPDX-License-Identifier: GPL-3.0-or-later
// The guided tour: the window steps through the whole built-in tour; each step's design is
// applied as one undoable edit, "Show me" makes the question's edit, Check answers from the live
// model, and the end restores the user's design and shown controllers. A broken tour file is
// refused with its message and the design unchanged. The handout has one section per step with
// figures drawn from the model, and `resetlab report --tour` writes it.
#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "builtin_resources.hpp"
#include "report/tour_handout.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/tour/tour.hpp"
#include "window/document.hpp"
#include "window/main_window.hpp"
#include "window/session.hpp"
#include "window/parameter_panel.hpp"
#include "window/plot_pane.hpp"
#include "window/plot_view.hpp"
#include "window/tour_panel.hpp"

using namespace resetlab;
using namespace resetlab::ui;

namespace {

constexpr int kTimeoutMs = 120000;

std::string text(const Design& d) { return serializeDesign(d); }

}  // namespace

class TourTest : public QObject {
  Q_OBJECT

private Q_SLOTS:
  void initTestCase();
  void stepsThroughTheWholeTourAndRestoresTheUsersDesign();
  void eachStepIsOneUndoableEdit();
  void aBrokenTourFileIsRefused();
  void theHandoutHasOneSectionPerStepDrawnFromTheModel();
  void theCommandLineWritesTheHandout();
};

void TourTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);
  initBuiltinResources();
}

void TourTest::stepsThroughTheWholeTourAndRestoresTheUsersDesign() {
  MainWindow w;
  w.session()->setIdentificationEnabled(false);
  w.setSavePrompt([] { return QMessageBox::Discard; });
  QStringList errors;
  w.setErrorReporter([&errors](const QString& title, const QString& t) { errors << title + QStringLiteral(": ") + t; });
  w.show();
  // The user's own design: the PID at 170 Hz, Reset PID B hidden.
  Design user = w.session()->document()->design();
  user.controllers[0].crossoverHz = 170.0;
  w.session()->document()->replace(user, QStringLiteral("user edit"));
  std::vector<std::string> shown = {"pid", "reset_a"};
  w.session()->setShownControllers(shown);
  const int userIndex = w.session()->document()->undoStack()->index();

  QVERIFY(w.startTour());
  TourPanel& tour = *w.tourPanel();
  QVERIFY(tour.isRunning());
  QVERIFY(w.session()->identificationEnabled());  // the S plot's reset counts need the sweep
  const Tour expected = builtinTour();
  QCOMPARE(tour.stepCount(), expected.steps.size());
  for (std::size_t i = 0; i < expected.steps.size(); ++i) {
    const TourStep& step = expected.steps[i];
    QCOMPARE(tour.stepIndex(), i);
    QCOMPARE(text(w.session()->document()->design()), text(step.design));
    if (!step.shown.empty()) QCOMPARE(w.session()->shownControllers(), step.shown);
    // The window's figures the step names are framed; the others are drawn in the panel.
    std::size_t inPanel = 0;
    for (const std::string& stem : step.figures) {
      bool inGrid = false;
      for (PlotView* v : w.plotPane()->views())
        if (figureFileStem(v->kind()).toStdString() == stem) {
          inGrid = true;
          QVERIFY2(v->isHighlighted(), stem.c_str());
        }
      if (!inGrid) ++inPanel;
    }
    QCOMPARE(tour.plots().size(), inPanel);
    QCOMPARE(w.session()->figureData().highlights.size(), step.highlights.size());

    // Answer as a student: make the question's edit, then check each choice until one is right.
    const TourQuestion& q = *step.question;
    if (q.tried) {
      tour.showMe();
      QCOMPARE(text(w.session()->document()->design()), text(*q.tried));
    }
    bool right = false;
    for (std::size_t c = 0; c < q.choices.size() && !right; ++c) {
      QSignalSpy done(&tour, &TourPanel::checked);
      tour.choose(c);
      QVERIFY2(done.wait(kTimeoutMs), step.id.c_str());
      QVERIFY2(tour.answer()->taskDone, tour.answer()->explanation.c_str());
      QVERIFY2(tour.answer()->right.has_value(), tour.answer()->explanation.c_str());
      right = tour.answer()->correct;
      if (!right) QVERIFY(tour.answer()->explanation.find("the live model says") != std::string::npos);
    }
    QVERIFY2(right, step.id.c_str());
    tour.next();
  }
  QVERIFY(!tour.isRunning());
  QCOMPARE(text(w.session()->document()->design()), text(user));
  QCOMPARE(w.session()->document()->undoStack()->index(), userIndex);
  QCOMPARE(w.session()->shownControllers(), shown);
  QVERIFY(!w.session()->identificationEnabled());
  QVERIFY(w.session()->figureData().highlights.empty());
  for (PlotView* v : w.plotPane()->views()) QVERIFY(!v->isHighlighted());
  QVERIFY2(errors.isEmpty(), qPrintable(errors.join(QLatin1Char('\n'))));
}

void TourTest::eachStepIsOneUndoableEdit() {
  MainWindow w;
  w.session()->setIdentificationEnabled(false);
  w.setSavePrompt([] { return QMessageBox::Discard; });
  const std::string before = text(w.session()->document()->design());
  QVERIFY(w.startTour());
  TourPanel& tour = *w.tourPanel();
  const Tour& t = tour.tour();
  QUndoStack& undo = *w.session()->document()->undoStack();
  const int first = undo.index();
  tour.next();
  tour.next();  // step 3 (gfore_phase)
  QCOMPARE(undo.index(), first + 2);
  QCOMPARE(text(w.session()->document()->design()), text(t.steps[2].design));
  undo.undo();
  QCOMPARE(text(w.session()->document()->design()), text(t.steps[1].design));
  undo.redo();
  tour.back();  // going back is a new edit to the earlier step's design
  QCOMPARE(text(w.session()->document()->design()), text(t.steps[1].design));
  tour.end();
  QCOMPARE(text(w.session()->document()->design()), before);
}

void TourTest::aBrokenTourFileIsRefused() {
  MainWindow w;
  w.session()->setIdentificationEnabled(false);
  QStringList errors;
  w.setErrorReporter([&errors](const QString& title, const QString& t) { errors << title + QStringLiteral(": ") + t; });
  const std::string before = text(w.session()->document()->design());
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("broken_tour.json"));
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(R"({"schema": "resetlab.tour/1", "title": "t", "steps": [{"id": "a", "title": "A", "text": ["p"],
             "equation": "e", "learned": "l", "figures": ["sensitivity"], "show": ["reset_z"]}]})");
  f.close();
  QVERIFY(!w.startTour(path));
  QVERIFY(!w.tourPanel()->isRunning());
  QCOMPARE(errors.size(), 1);
  QVERIFY2(errors.front().contains(QStringLiteral("steps[0].show[0]")) && errors.front().contains(QStringLiteral("reset_z")),
           qPrintable(errors.front()));
  QCOMPARE(text(w.session()->document()->design()), before);
}

void TourTest::theHandoutHasOneSectionPerStepDrawnFromTheModel() {
  const Tour tour = builtinTour();
  const TourStudies studies = computeTourStudies(tour);
  const std::vector<ReportBlock> blocks = tourHandoutBlocks(tour, studies);
  std::size_t sections = 0, figures = 0, expectedFigures = 0;
  for (const TourStep& s : tour.steps) expectedFigures += s.figures.size();
  for (const ReportBlock& b : blocks) {
    if (b.html.contains(QRegularExpression(QStringLiteral(">Step \\d+\\. ")))) ++sections;
    if (b.kind == ReportBlock::Kind::Figure) {
      ++figures;
      QVERIFY(b.build);          // drawn from the model when the page is painted
      QVERIFY(b.image.isNull());  // not a picture
    }
    QVERIFY(b.kind != ReportBlock::Kind::Image);
  }
  QCOMPARE(sections, tour.steps.size());
  QCOMPARE(figures, expectedFigures);
  // The studies are of the steps' designs.
  for (std::size_t i = 0; i < tour.steps.size(); ++i)
    QCOMPARE(serializeDesign(studies.step[i]->design), serializeDesign(tour.steps[i].design));
}

void TourTest::theCommandLineWritesTheHandout() {
  QTemporaryDir dir;
  const QString out = dir.filePath(QStringLiteral("tour.pdf"));
  QProcess p;
  p.start(QStringLiteral(RESETLAB_BINARY), {QStringLiteral("report"), QStringLiteral("--tour"), QStringLiteral("-o"), out});
  QVERIFY(p.waitForFinished(kTimeoutMs));
  QCOMPARE(p.exitCode(), 0);
  QVERIFY(QFile::exists(out));
  QVERIFY(QString::fromUtf8(p.readAllStandardOutput()).contains(QStringLiteral("%1 steps").arg(builtinTour().steps.size())));

  const QString broken = dir.filePath(QStringLiteral("broken.json"));
  QFile f(broken);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write("{\"schema\": \"resetlab.tour/1\", \"title\": \"t\"}");
  f.close();
  const QString out2 = dir.filePath(QStringLiteral("broken.pdf"));
  p.start(QStringLiteral(RESETLAB_BINARY), {QStringLiteral("report"), QStringLiteral("--tour"), QStringLiteral("--tour-file"), broken,
                                            QStringLiteral("-o"), out2});
  QVERIFY(p.waitForFinished(kTimeoutMs));
  QCOMPARE(p.exitCode(), 2);
  QVERIFY(QString::fromUtf8(p.readAllStandardError()).contains(QStringLiteral("steps must be an array of at least one step")));
  QVERIFY(!QFile::exists(out2));
}

QTEST_MAIN(TourTest)
#include "tour_test.moc"
