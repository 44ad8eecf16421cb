// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/run_gui.hpp"

#include <QApplication>
#include <QIcon>
#include <QLocale>
#include <QMessageBox>

#include "builtin_resources.hpp"
#include "window/autosave.hpp"
#include "window/main_window.hpp"
#include "window/plot_pane.hpp"
#include "window/session.hpp"

namespace resetlab::ui {

int runGui(int& argc, char** argv, const std::string& designPath) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("ResetLab"));
  QApplication::setApplicationName(QStringLiteral("ResetLab"));
  QApplication::setApplicationVersion(QStringLiteral(RESETLAB_VERSION));
  initBuiltinResources();
  QApplication::setWindowIcon(QIcon(QStringLiteral(":/resetlab/icon.svg")));

  MainWindow window;
  window.restoreLayout();
  bool restored = false;
  const QString pending = Autosave::pendingRecovery();
  if (!pending.isEmpty()) {
    const QString source = Autosave::recoverySource();
    const QString when = QLocale().toString(Autosave::recoveryTime(), QLocale::ShortFormat);
    const auto answer = QMessageBox::question(
        nullptr, QObject::tr("Restore autosaved design?"),
        QObject::tr("ResetLab did not exit cleanly last time. A design with unsaved changes%1 was autosaved at %2.\n\n"
                    "Restore it?")
            .arg(source.isEmpty() ? QString() : QObject::tr(" (%1)").arg(source), when),
        QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
    if (answer == QMessageBox::Yes) restored = window.restoreAutosave(pending, source);
    else Autosave::discard();
  }
  if (!restored && !designPath.empty()) window.openFile(QString::fromStdString(designPath));
  // `resetlab bench` times a cold start: to the first result painted in every plot.
  if (qEnvironmentVariableIsSet("RESETLAB_EXIT_AFTER_FIRST_PAINT"))
    QObject::connect(window.plotPane(), &PlotPane::allPainted, &app, [&window] {
      if (window.session()->isUpToDate()) QMetaObject::invokeMethod(qApp, &QCoreApplication::quit, Qt::QueuedConnection);
    });
  window.show();
  return app.exec();
}

}  // namespace resetlab::ui
