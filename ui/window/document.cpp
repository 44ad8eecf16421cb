// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/document.hpp"

#include <exception>

#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"
#include "window/edit_command.hpp"

namespace resetlab::ui {

Document::Document(QObject* parent) : QObject(parent), design_(paperDesign()) {
  connect(&undoStack_, &QUndoStack::cleanChanged, this, [this](bool clean) { Q_EMIT modifiedChanged(!clean); });
}

void Document::edit(const ParameterKey& key, const ParameterValue& value) {
  Design after = design_;
  applyEdit(after, key, value);
  const int id = mergeId(design_, key);
  // A push that merges into the command on top continues the current edit step.
  const QUndoCommand* top = undoStack_.index() > 0 && undoStack_.index() == undoStack_.count()
                                ? undoStack_.command(undoStack_.index() - 1)
                                : nullptr;
  const bool merges = top && top->id() == id && static_cast<const DesignEditCommand*>(top)->mergeEpoch() == mergeEpoch_;
  if (!merges) ++editSerial_;
  pushing_ = true;
  undoStack_.push(new DesignEditCommand(applier(), design_, std::move(after),
                                        QString::fromStdString(editDescription(design_, key)), id, mergeEpoch_));
  pushing_ = false;
}

void Document::replace(const Design& after, const QString& text) {
  ++editSerial_;
  ++mergeEpoch_;
  pushing_ = true;
  undoStack_.push(new DesignEditCommand(applier(), design_, after, text, -1, mergeEpoch_));  // id −1: never merges
  pushing_ = false;
}

void Document::apply(const Design& design) {
  if (!pushing_) ++editSerial_;  // undo or redo
  design_ = design;
  Q_EMIT changed();
}

void Document::reset(const Design& design, const QString& filePath, bool modified) {
  undoStack_.clear();
  ++mergeEpoch_;
  ++editSerial_;
  openedSerial_ = editSerial_;
  design_ = design;
  if (modified) undoStack_.resetClean();
  else undoStack_.setClean();
  if (filePath != filePath_) {
    filePath_ = filePath;
    Q_EMIT filePathChanged(filePath_);
  }
  Q_EMIT modifiedChanged(modified);
  Q_EMIT changed();
}

bool Document::open(const QString& path, QString* error) {
  Design loaded;
  try {
    loaded = loadDesign(path.toStdString());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  reset(loaded, path);
  return true;
}

bool Document::save(const QString& path, QString* error) {
  try {
    saveDesign(design_, path.toStdString());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  undoStack_.setClean();
  ++mergeEpoch_;  // an edit after saving is a new step, so undo can return to the saved state
  if (path != filePath_) {
    filePath_ = path;
    Q_EMIT filePathChanged(filePath_);
  }
  return true;
}

}  // namespace resetlab::ui
