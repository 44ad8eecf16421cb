// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/edit_command.hpp"

#include <utility>

namespace resetlab::ui {

DesignEditCommand::DesignEditCommand(Apply apply, Design before, Design after, const QString& text, int mergeId,
                                     int mergeEpoch)
    : QUndoCommand(text),
      apply_(std::move(apply)),
      before_(std::move(before)),
      after_(std::move(after)),
      mergeId_(mergeId),
      mergeEpoch_(mergeEpoch) {}

void DesignEditCommand::undo() { apply_(before_); }

void DesignEditCommand::redo() { apply_(after_); }

bool DesignEditCommand::mergeWith(const QUndoCommand* other) {
  if (other->id() != mergeId_) return false;
  const auto* edit = static_cast<const DesignEditCommand*>(other);
  if (edit->mergeEpoch_ != mergeEpoch_) return false;
  after_ = edit->after_;
  return true;
}

}  // namespace resetlab::ui
