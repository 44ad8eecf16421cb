// SPDX-License-Identifier: GPL-3.0-or-later
// File → Export controller…: the dialog offers the design's controllers and the options of
// `resetlab export`, and the export it runs writes the same files as the command line (the same
// core function) or nothing, with a message, when the folder cannot take them. The report's
// appendix lists every controller's discrete coefficients.
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "report/report_content.hpp"
#include "report/report_data.hpp"
#include "resetlab/design/design_io.hpp"
#include "window/export_dialog.hpp"

using namespace resetlab;
using namespace resetlab::ui;

class ExportDialogTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void offersTheControllersAndTheirCNames() {
    const Design design = paperDesign();
    ExportDialog dialog(design, QDir::tempPath());
    const auto* controllers = dialog.findChild<QComboBox*>();
    QVERIFY(controllers);
    QCOMPARE(controllers->count(), static_cast<int>(design.controllers.size()));
    ExportChoices c;
    c.controller = "reset_b";
    c.format = ExportFormat::C;
    c.precision = ExportPrecision::Float32;
    c.folder = QStringLiteral("/somewhere");
    dialog.setChoices(c);
    const ExportChoices back = dialog.choices();
    QCOMPARE(QString::fromStdString(back.controller), QStringLiteral("reset_b"));
    QCOMPARE(QString::fromStdString(back.cName), QStringLiteral("reset_b"));
    QVERIFY(back.precision == ExportPrecision::Float32);
    QCOMPARE(back.folder, QStringLiteral("/somewhere"));
  }

  void writesWhatTheCommandLineWrites() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    ExportChoices c;
    c.controller = "reset_a";
    c.cName = "reset_a";
    c.folder = dir.path();
    const QStringList written = exportController(paperDesignSource(), c);
    QCOMPARE(written.size(), 2);
    QFile header(dir.filePath(QStringLiteral("resetlab_reset_a.h")));
    QVERIFY(header.open(QIODevice::ReadOnly));
    const ControllerExport e = controllerExport(paperDesignSource(), "reset_a");
    QCOMPARE(QString::fromUtf8(header.readAll()), QString::fromStdString(exportCHeader(e, ExportPrecision::Double)));
  }

  void refusesAFolderThatCannotTakeTheFiles() {
    ExportChoices c;
    c.controller = "pid";
    c.cName = "pid";
    c.folder = QStringLiteral("/proc");
    QVERIFY_THROWS_EXCEPTION(std::exception, (void)exportController(paperDesignSource(), c));
    QVERIFY(!QFile::exists(QStringLiteral("/proc/resetlab_pid.h")));
    c.folder.clear();
    QVERIFY_THROWS_EXCEPTION(std::exception, (void)exportController(paperDesignSource(), c));
  }

  void reportAppendixListsEveryController() {
    ReportOptions options;
    options.landscape = false;
    const auto data = computeReportData(paperDesignSource(), options);
    const std::vector<ReportBlock> blocks = reportBlocks(*data, nullptr);
    QString text;
    for (const ReportBlock& b : blocks) text += b.html;
    QVERIFY(text.contains(QStringLiteral("Appendix: the discrete controllers")));
    for (const char* name : {"(pid)", "(reset_a)", "(reset_b)"}) QVERIFY2(text.contains(QLatin1String(name)), name);
    QVERIFY(text.contains(QStringLiteral("A_ρ")));
  }
};

QTEST_MAIN(ExportDialogTest)
#include "export_dialog_test.moc"
