// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file edit_command.hpp
/// The undo command of one design edit: it keeps the design before and after, so undo restores
/// it exactly, and gives each to `apply` (the document's). Consecutive edits of the same control
/// within one merge group merge (mergeWith).
#include <functional>

#include <QUndoCommand>

#include "resetlab/design/design.hpp"

namespace resetlab::ui {

class DesignEditCommand : public QUndoCommand {
public:
  using Apply = std::function<void(const Design&)>;

  DesignEditCommand(Apply apply, Design before, Design after, const QString& text, int mergeId, int mergeEpoch);

  void undo() override;
  void redo() override;
  int id() const override { return mergeId_; }
  bool mergeWith(const QUndoCommand* other) override;

  int mergeEpoch() const { return mergeEpoch_; }

private:
  Apply apply_;
  Design before_;
  Design after_;
  int mergeId_;
  int mergeEpoch_;
};

}  // namespace resetlab::ui
