// SPDX-License-Identifier: GPL-3.0-or-later
// The reset structures in the window and the report: switching a controller's structure changes
// the study (a Clegg integrator with γ = 1 is the linear PID), adding and removing controllers is
// one undo step that undo and redo restore exactly, the block diagram lists each structure's
// blocks with their transfer functions, and the report has a structure section for every
// controller.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QStandardPaths>
#include <QUndoStack>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <set>

#include "figures/block_diagram.hpp"
#include "figures/display_format.hpp"
#include "figures/figures.hpp"
#include "figures/plot_style.hpp"
#include "resetlab/structures/structure_registry.hpp"
#include "report/report_content.hpp"
#include "report/report_data.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/structures/structures.hpp"
#include "test_helpers.hpp"
#include "window/add_controller_dialog.hpp"
#include "window/autosave.hpp"
#include "window/block_diagram_view.hpp"
#include "window/controller_actions.hpp"
#include "window/controller_edit.hpp"
#include "window/document.hpp"
#include "window/main_window.hpp"
#include "window/parameter_panel.hpp"
#include "window/recompute_engine.hpp"
#include "window/slider_spin.hpp"
#include "window/session.hpp"
#include "window/structure_panel.hpp"
#include "test_sources.hpp"

using namespace resetlab;
using namespace resetlab::ui;
using namespace resetlab::ui::testing;

namespace {

constexpr int kTimeoutMs = 120000;

bool waitUpToDate(MainWindow& w) {
  QElapsedTimer t;
  t.start();
  while ((!w.session()->isUpToDate() || w.session()->engine()->busy()) && t.elapsed() < kTimeoutMs) QTest::qWait(10);
  return w.session()->isUpToDate();
}

struct Fixture {
  Fixture() {
    window.session()->autosave()->setEnabled(false);
    window.setErrorReporter([this](const QString& title, const QString& text) { errors << title + QStringLiteral(": ") + text; });
    window.setSavePrompt([] { return QMessageBox::Discard; });
    window.session()->setIdentificationEnabled(false);
    window.show();
  }
  const ControllerResult& result(const std::string& name) const {
    const ControllerResult* c = window.session()->currentResult()->study->find(name);
    if (!c) qFatal("no controller %s in the study", name.c_str());
    return *c;
  }
  ControllerActions& actions() { return *window.findChild<ControllerActions*>(); }
  MainWindow window;
  QStringList errors;
};

// Chooses `kind` in the structure box as a user does.
void chooseStructure(StructurePanel& panel, const std::string& kind) {
  QComboBox* box = panel.structureBox();
  const int index = box->findData(QString::fromStdString(kind));
  QVERIFY(index >= 0);
  box->setCurrentIndex(index);
  Q_EMIT box->activated(index);
}

std::vector<ChainBlock::Role> rolesOf(const Controller& c) {
  std::vector<ChainBlock::Role> roles;
  for (const ChainBlock& b : chainBlocks(c)) roles.push_back(b.role);
  return roles;
}

bool near(double a, double b, double rel) { return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)); }
bool near(cd a, cd b, double rel) { return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)); }

PidParameters somePid() { return {2.0, 30.0, 200.0, 1800.0, 4000.0}; }

}  // namespace

class StructuresTest : public QObject {
  Q_OBJECT

private Q_SLOTS:
  void initTestCase();
  void cleggWithUnitGammaInTheWindowIsThePid();
  void structureSwitchIsOneUndoStep();
  void structureParametersReachTheDesign();
  void addAndRemoveAreUndoneExactly();
  void refusedEditsSayWhyAndChangeNothing();
  void diagramListsTheBlocksOfEachStructure();
  void transferFunctionsReadAsWritten();
  void controllersBeyondThePapersThreeHaveTheirOwnColours();
  void reportHasTheStructureSection_data();
  void reportHasTheStructureSection();
};

void StructuresTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("ResetLabTest"));
  QCoreApplication::setApplicationName(QStringLiteral("structures_test"));
  Autosave::discard();
}

void StructuresTest::cleggWithUnitGammaInTheWindowIsThePid() {
  // Reset PID A has the PID's targets (150 Hz, 45°, the same ratios): as a PID whose integrator
  // is a Clegg integrator that never resets (γ = 1), it is the linear PID.
  Fixture f;
  MainWindow& w = f.window;
  QVERIFY(waitUpToDate(w));
  ParameterPanel& panel = *w.parameterPanel();
  panel.selectController("reset_a");
  chooseStructure(*panel.structurePanel(), "clegg");
  QCOMPARE(w.session()->document()->design().find("reset_a")->kind, std::string("clegg"));
  QVERIFY(panel.control("gamma")->isEnabled());
  QVERIFY(!panel.autoBox("gamma"));  // a Clegg integrator needs a number
  QVERIFY(!panel.control("alpha"));  // and has no α
  panel.control("gamma")->spinBox()->setValue(1.0);
  QCOMPARE(*w.session()->document()->design().find("reset_a")->parameters.number("gamma"), 1.0);
  QVERIFY(waitUpToDate(w));
  const ControllerResult& clegg = f.result("reset_a");
  const ControllerResult& pid = f.result("pid");
  QVERIFY2(clegg.ok(), clegg.error ? clegg.error->c_str() : "");
  QCOMPARE(clegg.spec.kind, std::string("clegg"));
  QVERIFY(near(clegg.kp, pid.kp, 1e-9));
  QVERIFY(near(*clegg.metrics.crossover, *pid.metrics.crossover, 1e-9));
  QVERIFY(near(*clegg.metrics.phaseMarginDeg, *pid.metrics.phaseMarginDeg, 1e-9));
  QVERIFY(near(clegg.metrics.peakSensitivityDb, pid.metrics.peakSensitivityDb, 1e-9));
  QVERIFY(near(clegg.metrics.highFrequencyGainDb, pid.metrics.highFrequencyGainDb, 1e-9));
  for (double omega : {10.0, 900.0, 5000.0})
    QVERIFY(near(controllerResponse(clegg.controller, omega), controllerResponse(pid.controller, omega), 1e-9));
  // The sampled loop: R is discretised by the ZOH of its state equation, the linear blocks by
  // Tustin, so the Clegg integrator that never resets differs from the PID's Tustin integrator
  // by the methods' difference, of order (ω_c h)² at the crossover.
  QVERIFY(clegg.tracking && pid.tracking);
  const double wh = clegg.crossover / w.session()->document()->design().samplingHz;
  QVERIFY2(near(clegg.tracking->rms, pid.tracking->rms, wh * wh),
           qPrintable(QStringLiteral("%1 vs %2").arg(clegg.tracking->rms).arg(pid.tracking->rms)));
  // The window draws the tuned chain: R (the Clegg integrator), C_par = 1, C_pos.
  BlockDiagramView* diagram = panel.structurePanel()->diagram();
  QVERIFY(diagram->controller().has_value());
  QVERIFY(diagram->controller()->resetElement.has_value());
  const std::vector<ChainBlock::Role> expected{ChainBlock::Role::Reset, ChainBlock::Role::Parallel, ChainBlock::Role::Post};
  QVERIFY(rolesOf(*diagram->controller()) == expected);
}

void StructuresTest::structureSwitchIsOneUndoStep() {
  Fixture f;
  MainWindow& w = f.window;
  Document& doc = *w.session()->document();
  const std::string before = serializeDesign(doc.design());
  const int steps = doc.undoStack()->count();
  w.parameterPanel()->selectController("pid");
  chooseStructure(*w.parameterPanel()->structurePanel(), "cglp");
  QCOMPARE(doc.undoStack()->count(), steps + 1);
  QCOMPARE(doc.design().find("pid")->kind, std::string("cglp"));
  const std::string after = serializeDesign(doc.design());
  QVERIFY(after != before);
  chooseStructure(*w.parameterPanel()->structurePanel(), "pci");
  QCOMPARE(doc.undoStack()->count(), steps + 2);  // a second choice is a second step
  doc.undoStack()->undo();
  QCOMPARE(serializeDesign(doc.design()), after);
  doc.undoStack()->undo();
  QCOMPARE(serializeDesign(doc.design()), before);
  doc.undoStack()->redo();
  QCOMPARE(serializeDesign(doc.design()), after);
  QVERIFY(waitUpToDate(w));
  const ControllerResult& cglp = f.result("pid");
  QVERIFY2(cglp.ok(), cglp.error ? cglp.error->c_str() : "");
  QVERIFY(cglp.lead.reset.has_value());
  // γ was solved for the CgLp's 20° at ω_c and Kp for |L_DF(jω_c)| = 1: the CgLp alone,
  // [1/(s/(αω_r) + 1)]_γ (s/ω_r + 1)/(s/ω_t + 1), rebuilt from its tuned corners.
  double fr = 0.0, alpha = 0.0, ft = 0.0;
  for (const TunedValue& v : cglp.tunedValues) {
    if (v.key == "cglp.reset_corner_hz") fr = v.value;
    if (v.key == "cglp.alpha") alpha = v.value;
    if (v.key == "cglp.taming_hz") ft = v.value;
  }
  const CglpParameters cg{kTwoPi * fr, alpha, kTwoPi * ft, *cglp.gamma};
  QVERIFY(near(radToDeg(std::arg(describingFunction(resetElementOf(cg), cglp.crossover) * leadOf(cg).at(cglp.crossover))),
               20.0, 1e-6));
  QVERIFY(near(*cglp.metrics.crossover, cglp.crossover, 1e-6));
}

void StructuresTest::structureParametersReachTheDesign() {
  Fixture f;
  MainWindow& w = f.window;
  Document& doc = *w.session()->document();
  ParameterPanel& panel = *w.parameterPanel();
  StructurePanel& structure = *panel.structurePanel();
  panel.selectController("reset_b");
  chooseStructure(structure, "pci");
  QVERIFY(structure.control("pci_weight")->isVisibleTo(&panel));
  QVERIFY(!structure.control("cglp_phase_deg"));
  structure.control("pci_weight")->spinBox()->setValue(0.25);
  QCOMPARE(doc.design().find("reset_b")->parameters.number("pci_weight"), 0.25);
  chooseStructure(structure, "cglp");
  QVERIFY(!structure.control("pci_weight"));
  structure.control("reset_ratio")->spinBox()->setValue(4.0);
  structure.control("taming_ratio")->spinBox()->setValue(12.0);
  structure.control("cglp_phase_deg")->spinBox()->setValue(25.0);
  const ControllerSpec& c = *doc.design().find("reset_b");
  QCOMPARE(c.parameters.number("reset_ratio"), 4.0);
  QCOMPARE(c.parameters.number("taming_ratio"), 12.0);
  QCOMPARE(c.parameters.number("cglp_phase_deg"), 25.0);
  // The shaping filter: on, then its corner; the filter is the window's lead at that corner.
  structure.shapingBox()->setChecked(true);
  QVERIFY(doc.design().find("reset_b")->shapingFilter.has_value());
  structure.shapingCornerControl()->spinBox()->setValue(40.0);
  const TransferFunction cs = *doc.design().find("reset_b")->shapingFilter;
  const double ws = kTwoPi * 40.0;
  for (double omega : {10.0, ws, 30.0 * ws})
    QVERIFY(near(cs.at(omega), (cd(0, omega) / ws + 1.0) / (cd(0, omega) / (10.0 * ws) + 1.0), 1e-12));
  QVERIFY(near(shapingCornerHz(cs), 40.0, 1e-9));
  QVERIFY(waitUpToDate(w));
  const ControllerResult& shaped = f.result("reset_b");
  QVERIFY2(shaped.ok(), shaped.error ? shaped.error->c_str() : "");
  QVERIFY(shaped.controller.shapingFilter.has_value());
  QVERIFY(rolesOf(shaped.controller).front() == ChainBlock::Role::Shaping);
  // A Reset PID's placement after Σ_nr puts Σ_nr/Kp in C_pre.
  panel.selectController("reset_a");
  QComboBox* placement = structure.choiceBox("placement");
  QVERIFY(placement && placement->isVisibleTo(&panel));
  placement->setCurrentIndex(1);
  Q_EMIT placement->activated(1);
  QCOMPARE(doc.design().find("reset_a")->parameters.text("placement"), std::string("after"));
  QVERIFY(waitUpToDate(w));
  const std::vector<ChainBlock::Role> after{ChainBlock::Role::Pre, ChainBlock::Role::Reset, ChainBlock::Role::Post};
  QVERIFY(rolesOf(f.result("reset_a").controller) == after);
  // Switching to a PID drops the shaping filter: a PID has nothing to trigger.
  panel.selectController("reset_b");
  chooseStructure(structure, "pid");
  QVERIFY(!doc.design().find("reset_b")->shapingFilter.has_value());
  QVERIFY(!structure.shapingBox()->isVisibleTo(&panel));
  QVERIFY(f.errors.isEmpty());
}

void StructuresTest::addAndRemoveAreUndoneExactly() {
  Fixture f;
  MainWindow& w = f.window;
  Document& doc = *w.session()->document();
  const std::string original = serializeDesign(doc.design());
  const int steps = doc.undoStack()->count();
  for (const Structure* s : choosableStructures()) {
    const auto [name, label] = suggestedNameAndLabel(doc.design(), s->info().kind);
    QVERIFY(f.actions().addController(newController(s->info().kind, name, label.toStdString())));
  }
  QCOMPARE(doc.undoStack()->count(), steps + static_cast<int>(choosableStructures().size()));
  QCOMPARE(doc.design().controllers.size(), std::size_t{3} + choosableStructures().size());
  QCOMPARE(w.parameterPanel()->selectedController(), doc.design().controllers.back().name);  // the new one is edited
  try {
    validate(doc.design());
  } catch (const std::exception& e) {
    QFAIL(e.what());
  }
  const std::string added = serializeDesign(doc.design());
  // Every added structure is tuned and drawn in every plot.
  QVERIFY(waitUpToDate(w));
  for (const ControllerSpec& c : doc.design().controllers) {
    const ControllerResult& r = f.result(c.name);
    QVERIFY2(r.ok(), qPrintable(QString::fromStdString(c.name + ": " + r.error.value_or(""))));
  }
  QVERIFY(f.actions().removeController("reset_b"));
  QVERIFY(!doc.design().find("reset_b"));
  const std::string removed = serializeDesign(doc.design());
  doc.undoStack()->undo();
  QCOMPARE(serializeDesign(doc.design()), added);
  doc.undoStack()->redo();
  QCOMPARE(serializeDesign(doc.design()), removed);
  while (doc.undoStack()->index() > steps) doc.undoStack()->undo();
  QCOMPARE(serializeDesign(doc.design()), original);
  while (doc.undoStack()->canRedo()) doc.undoStack()->redo();
  QCOMPARE(serializeDesign(doc.design()), removed);
  // The design file reads back as it was written.
  QCOMPARE(serializeDesign(parseDesign(removed, "window design")), removed);
  QVERIFY(f.errors.isEmpty());
}

void StructuresTest::refusedEditsSayWhyAndChangeNothing() {
  Fixture f;
  Document& doc = *f.window.session()->document();
  const std::string original = serializeDesign(doc.design());
  QVERIFY(!f.actions().addController(newController("cglp", "Bad Name", "bad")));
  QVERIFY(!f.actions().addController(newController("cglp", "reset_a", "again")));
  QCOMPARE(f.errors.size(), 2);
  QVERIFY(f.errors[0].contains(QStringLiteral("lower-case letters")));
  QVERIFY(f.errors[1].contains(QStringLiteral("already has a controller named 'reset_a'")));
  // Reset PID B matching the PID's high-frequency gain keeps the PID.
  doc.edit({"gain_rule", "reset_b"}, std::string("match_pid_hf"));
  QCOMPARE(doc.design().find("reset_b")->parameters.text("reference"), std::string("pid"));
  const std::string matched = serializeDesign(doc.design());
  QVERIFY(!f.actions().removeController("pid"));
  QVERIFY(f.errors.last().contains(QStringLiteral("high-frequency gain")));
  QCOMPARE(serializeDesign(doc.design()), matched);
  doc.undoStack()->undo();
  QCOMPARE(serializeDesign(doc.design()), original);
  QVERIFY(f.actions().removeController("reset_a"));
  QVERIFY(f.actions().removeController("reset_b"));
  QVERIFY(!f.actions().removeController("pid"));  // the last one
  QVERIFY(f.errors.last().contains(QStringLiteral("at least one controller")));
  QVERIFY_THROWS_EXCEPTION(InputError, withStructure(newController("pid", "x", "x"), "reset"));
  QVERIFY_THROWS_EXCEPTION(InputError, doc.edit({"gamma", "pid"}, 0.5));  // a PID has no γ
  QVERIFY_THROWS_EXCEPTION(InputError, doc.edit({"placement", "reset_a"}, std::string("sideways")));
}

void StructuresTest::diagramListsTheBlocksOfEachStructure() {
  using R = ChainBlock::Role;
  const PidParameters pid = somePid();
  const double wi = pid.integratorCorner, p = 0.3, w = 700.0;
  const ResetPidParameters rp{3.0, 30.0, 200.0, 4000.0, 0.7, 0.2, ResetPlacement::BeforeLinearPart};
  ResetPidParameters after = rp;
  after.placement = ResetPlacement::AfterLinearPart;
  const CglpPidParameters cglp{pid, {100.0, 0.8, 2000.0, 0.1}};
  QVERIFY(rolesOf(makePid(pid)) == std::vector<R>{R::Post});
  QVERIFY(rolesOf(makeResetPid(rp)) == (std::vector<R>{R::Reset, R::Post}));
  QVERIFY(rolesOf(makeResetPid(after)) == (std::vector<R>{R::Pre, R::Reset, R::Post}));
  QVERIFY(rolesOf(makeResetPid(rp, lead(50.0, 500.0))) == (std::vector<R>{R::Shaping, R::Reset, R::Post}));
  QVERIFY(rolesOf(makeCglpPid(cglp)) == (std::vector<R>{R::Reset, R::Post}));
  QVERIFY(rolesOf(makeCleggPid({pid, 0.0})) == (std::vector<R>{R::Reset, R::Parallel, R::Post}));
  QVERIFY(rolesOf(makePciPid({pid, p})) == (std::vector<R>{R::Reset, R::Parallel, R::Post}));

  // The blocks' transfer functions against the structures' closed forms (structures.hpp).
  const cd s(0.0, w);
  const auto blockOf = [](const Controller& c, R role) {
    for (const ChainBlock& b : chainBlocks(c))
      if (b.role == role) return b.transferFunction;
    qFatal("no such block");
    return TransferFunction{};
  };
  const Controller pci = makePciPid({pid, p});
  QVERIFY(near(blockOf(pci, R::Reset).at(w), p * wi / s, 1e-12));
  QVERIFY(near(blockOf(pci, R::Parallel).at(w), 1.0 + (1.0 - p) * wi / s, 1e-12));
  const cd pd = pid.kp * (s / pid.derivativeCorner + 1.0) / (s / pid.tamingCorner + 1.0) / (s / pid.lowPassCorner + 1.0);
  QVERIFY(near(blockOf(pci, R::Post).at(w), pd, 1e-12));
  const Controller cg = makeCglpPid(cglp);
  QVERIFY(near(blockOf(cg, R::Reset).at(w), 1.0 / (s / (0.8 * 100.0) + 1.0), 1e-12));
  QVERIFY(near(blockOf(cg, R::Post).at(w), (s / 100.0 + 1.0) / (s / 2000.0 + 1.0) * pd * (1.0 + wi / s), 1e-12));
  const Controller ra = makeResetPid(after);
  const cd sigmaNr = (1.0 + rp.integratorCorner / s) * (1.0 + s / rp.derivativeCorner) / (s / rp.lowPassCorner + 1.0);
  QVERIFY(near(blockOf(ra, R::Pre).at(w), sigmaNr, 1e-12));
  QVERIFY(near(blockOf(ra, R::Post).at(w), cd(rp.kp), 1e-12));

  // The equations name every block, A_ρ and C_s; the drawing fits its size and is not blank.
  const QStringList eq = chainEquations(makeResetPid(rp, lead(50.0, 500.0)));
  QCOMPARE(eq.size(), 3);
  QVERIFY(eq[0].startsWith(QStringLiteral("C_s(s) = (0.02 s + 1)/(0.002 s + 1)")));
  QVERIFY(eq[1].contains(QStringLiteral("A_ρ = 0.2")));
  QVERIFY(eq[2].startsWith(QStringLiteral("C_pos(s) = ")));
  const QImage image = chainDiagramImage(pci, QColor(31, 95, 191), 2.0);
  QVERIFY(!image.isNull());
  QVERIFY(std::abs(image.width() - 2.0 * chainDiagramSize(pci).width()) <= 1.0);
  std::set<QRgb> colours;
  for (int y = 0; y < image.height(); y += 3)
    for (int x = 0; x < image.width(); x += 3) colours.insert(image.pixel(x, y));
  QVERIFY(colours.size() > 10);
}

void StructuresTest::transferFunctionsReadAsWritten() {
  QCOMPARE(displayTransferFunction(lead(10.0, 100.0)), QStringLiteral("(0.1 s + 1)/(0.01 s + 1)"));
  QCOMPARE(displayTransferFunction({{2.0, 0.0}, {1.0}}), QStringLiteral("2 s"));
  QCOMPARE(displayTransferFunction({{1.0}, {1.0, 0.0}}), QStringLiteral("1/s"));
  QCOMPARE(displayPolynomial({1.0, -3.0, 2.5e6}), QStringLiteral("s² − 3 s + 2.5·10⁶"));
  QCOMPARE(displayPolynomial({-1.5e-5, 0.0, 1.0}), QStringLiteral("−1.5·10⁻⁵ s² + 1"));
  QCOMPARE(displayPolynomial({0.0}), QStringLiteral("0"));
}

void StructuresTest::controllersBeyondThePapersThreeHaveTheirOwnColours() {
  std::set<QRgb> seen;
  const std::vector<std::string> names{"pid", "reset_a", "reset_b", "reset_a_shaped", "cglp", "clegg", "pci"};
  for (std::size_t i = 0; i < names.size(); ++i) seen.insert(controllerColor(names[i], static_cast<int>(i)).rgb());
  QCOMPARE(seen.size(), names.size());
  // A new structure first in the design is not drawn like the PID after it.
  QVERIFY(controllerColor("cglp", 0) != controllerColor("pid", 1));
}

void StructuresTest::reportHasTheStructureSection_data() {
  QTest::addColumn<QString>("design");
  QTest::newRow("remedy") << QStringLiteral("remedy");
  QTest::newRow("structures") << QStringLiteral("structures");
}

void StructuresTest::reportHasTheStructureSection() {
  QFETCH(QString, design);
  DesignSource source;
  if (design == QStringLiteral("remedy")) {
    source = readDesignFile((sourceDir() + QStringLiteral("/resources/examples/remedy_design.json")).toStdString());
  } else {
    source = paperDesignSource();
    Design& d = source.design;
    d.controllers.resize(1);  // the PID
    for (const char* k : {"cglp", "clegg", "pci"}) d = withController(d, newController(k, k, structureOf(k).info().name));
    d.controllers[2].parameters.set("gamma", 0.3);
    d.controllers[3].shapingFilter = shapingLead(60.0);
    source.text = serializeDesign(d);
  }
  ReportOptions options;
  options.landscape = false;
  const std::unique_ptr<ReportData> data = computeReportData(source, options);
  const std::vector<ReportBlock> blocks = reportBlocks(*data, nullptr);
  const auto section = std::find_if(blocks.begin(), blocks.end(), [](const ReportBlock& b) {
    return b.html.contains(QStringLiteral("Controller structures"));
  });
  QVERIFY(section != blocks.end());
  for (const ControllerSpec& c : source.design.controllers) {
    const QString stem = QStringLiteral("structure_") + QString::fromStdString(c.name);
    const auto image = std::find_if(blocks.begin(), blocks.end(), [&](const ReportBlock& b) { return b.fileStem == stem; });
    QVERIFY2(image != blocks.end(), qPrintable(stem));
    QCOMPARE(image->kind, ReportBlock::Kind::Image);
    QVERIFY(!image->image.isNull());
    QVERIFY(image > section);
    // The heading before it names the structure; the block after it holds the equations.
    QVERIFY((image - 1)->html.contains(QString::fromStdString(structureOf(c).info().name).toHtmlEscaped()));
    const QString text = (image + 1)->html;
    QVERIFY(text.contains(QStringLiteral("C_pos(s) = ")));
    if (c.kind != "pid") QVERIFY(text.contains(QStringLiteral("A_ρ = ")));
    QCOMPARE(text.contains(QStringLiteral("C_s(s) = ")), c.shapingFilter.has_value());
  }
}

QTEST_MAIN(StructuresTest)
#include "structures_test.moc"
