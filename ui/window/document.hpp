// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file document.hpp
/// The design being edited: one resetlab::Design, its file and its undo history. Every edit is a
/// QUndoCommand on the document's stack; the document emits one `changed` signal whatever changed
/// it (an edit, undo, redo, new or open).
#include <functional>

#include <QObject>
#include <QString>
#include <QUndoStack>

#include "resetlab/design/design.hpp"
#include "window/design_edit.hpp"

namespace resetlab::ui {

class Document : public QObject {
  Q_OBJECT

public:
  explicit Document(QObject* parent = nullptr);

  const Design& design() const { return design_; }
  QUndoStack* undoStack() { return &undoStack_; }

  /// The file the design was read from or last saved to; empty for an untitled design.
  const QString& filePath() const { return filePath_; }
  bool isModified() const { return !undoStack_.isClean(); }

  /// Counts edit steps: a new command, an undo, a redo, new or open. Consecutive merged slider
  /// moves of one control are one step.
  quint64 editSerial() const { return editSerial_; }
  /// The edit step of the last New, Open or restore (reset): the first of the design now open.
  quint64 openedSerial() const { return openedSerial_; }

  /// Pushes an edit of one parameter. Consecutive edits of the same control merge into one undo
  /// step until endEditGroup() (slider released, spin box done). Throws InputError as applyEdit.
  void edit(const ParameterKey& key, const ParameterValue& value);
  /// Replaces the design by `after` as one undo step named `text` (an import, a switch of the
  /// stage): undo restores the design before it exactly.
  void replace(const Design& after, const QString& text);
  /// Ends the current merge group: the next edit starts a new undo step.
  void endEditGroup() { ++mergeEpoch_; }

  /// Replaces the design (New, Open, restore): clears the history. `modified` marks it unsaved.
  void reset(const Design& design, const QString& filePath, bool modified = false);

  /// Reads a design file. On failure the current design is untouched, `error` gets the loader's
  /// message and false is returned.
  bool open(const QString& path, QString* error);
  /// Writes the design atomically (resetlab::saveDesign) and marks it clean. On failure the
  /// previous file is untouched, `error` gets the message and false is returned.
  bool save(const QString& path, QString* error);

Q_SIGNALS:
  /// The design changed (any reason).
  void changed();
  void modifiedChanged(bool modified);
  void filePathChanged(const QString& path);

private:
  /// Makes `design` the document's: what an undo command does on undo and redo.
  void apply(const Design& design);
  /// apply, as the function an undo command holds.
  std::function<void(const Design&)> applier() {
    return [this](const Design& design) { apply(design); };
  }

  Design design_;
  QUndoStack undoStack_;
  QString filePath_;
  quint64 editSerial_ = 0;
  quint64 openedSerial_ = 0;
  int mergeEpoch_ = 0;
  bool pushing_ = false;
};

}  // namespace resetlab::ui
