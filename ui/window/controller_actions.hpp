// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file controller_actions.hpp
/// The Controller menu: add a controller (its structure and name) and remove the one the
/// parameter panel edits. Each is one undo step on the document; a refused edit is reported
/// with its reason and leaves the design as it was.
#include <QObject>
#include <QString>
#include <functional>
#include <string>

#include "resetlab/design/design.hpp"

class QAction;
class QMenuBar;
class QWidget;

namespace resetlab::ui {

class Document;
class ParameterPanel;

class ControllerActions : public QObject {
  Q_OBJECT

public:
  using ErrorReporter = std::function<void(const QString& title, const QString& text)>;

  /// `dialogParent` parents the Add controller dialog.
  ControllerActions(Document* document, ParameterPanel* panel, ErrorReporter reportError, QWidget* dialogParent);

  /// Adds the Controller menu to `bar`.
  void addMenuTo(QMenuBar* bar);

  QAction* addAction() const { return add_; }
  QAction* removeAction() const { return remove_; }

  /// Adds `spec` as one undo step and selects it in the panel; reports why not and returns false.
  bool addController(const ControllerSpec& spec);
  /// Removes the controller `name` as one undo step; reports why not and returns false.
  bool removeController(const std::string& name);

public Q_SLOTS:
  /// Asks for the new controller's structure and name, then adds it.
  void addInteractively();
  /// Removes the controller the parameter panel edits.
  void removeCurrent();

private:
  Document* document_;
  ParameterPanel* panel_;
  ErrorReporter reportError_;
  QWidget* dialogParent_;
  QAction* add_;
  QAction* remove_;
};

}  // namespace resetlab::ui
