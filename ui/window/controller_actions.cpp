// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/controller_actions.hpp"

#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <exception>

#include "figures/figure_helpers.hpp"
#include "window/add_controller_dialog.hpp"
#include "window/controller_edit.hpp"
#include "window/document.hpp"
#include "window/parameter_panel.hpp"

namespace resetlab::ui {

namespace {


}  // namespace

ControllerActions::ControllerActions(Document* document, ParameterPanel* panel, ErrorReporter reportError,
                                     QWidget* dialogParent)
    : QObject(dialogParent),
      document_(document),
      panel_(panel),
      reportError_(std::move(reportError)),
      dialogParent_(dialogParent),
      add_(new QAction(tr("&Add controller…"), this)),
      remove_(new QAction(tr("&Remove current controller"), this)) {
  add_->setObjectName(QStringLiteral("addControllerAction"));
  add_->setStatusTip(tr("Add a PID, Reset PID, PID + CgLp, PID + Clegg integrator or PID + PCI to the design."));
  remove_->setObjectName(QStringLiteral("removeControllerAction"));
  remove_->setStatusTip(tr("Remove the controller the parameter panel edits (undo brings it back)."));
  connect(add_, &QAction::triggered, this, &ControllerActions::addInteractively);
  connect(remove_, &QAction::triggered, this, &ControllerActions::removeCurrent);
  connect(panel_, &ParameterPanel::addControllerRequested, this, &ControllerActions::addInteractively);
  connect(panel_, &ParameterPanel::removeControllerRequested, this,
          [this](const std::string& name) { removeController(name); });
}

void ControllerActions::addMenuTo(QMenuBar* bar) {
  QMenu* menu = bar->addMenu(tr("&Controller"));
  menu->addAction(add_);
  menu->addAction(remove_);
}

bool ControllerActions::addController(const ControllerSpec& spec) {
  Design after;
  try {
    after = withController(document_->design(), spec);
  } catch (const std::exception& e) {
    if (reportError_) reportError_(tr("Cannot add the controller"), QString::fromStdString(e.what()));
    return false;
  }
  document_->replace(after, tr("Add %1").arg(controllerLabel(spec)));
  panel_->selectController(spec.name);
  return true;
}

bool ControllerActions::removeController(const std::string& name) {
  Design after;
  const ControllerSpec* c = document_->design().find(name);
  const QString label = c ? controllerLabel(*c) : QString::fromStdString(name);
  try {
    after = withoutController(document_->design(), name);
  } catch (const std::exception& e) {
    if (reportError_) reportError_(tr("Cannot remove the controller"), QString::fromStdString(e.what()));
    return false;
  }
  document_->replace(after, tr("Remove %1").arg(label));
  return true;
}

void ControllerActions::addInteractively() {
  AddControllerDialog dialog(document_->design(), dialogParent_);
  if (dialog.exec() == QDialog::Accepted) addController(dialog.controller());
}

void ControllerActions::removeCurrent() { removeController(panel_->selectedController()); }

}  // namespace resetlab::ui
