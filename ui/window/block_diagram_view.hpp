// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file block_diagram_view.hpp
/// A small widget that draws a tuned controller's chain with drawChainDiagram (the report draws
/// it with the same function), or a message while there is no tuned controller to draw. Its
/// tooltip lists the blocks' transfer functions.
#include <QColor>
#include <QString>
#include <QWidget>
#include <optional>

#include "resetlab/reset/controller.hpp"
#include "resetlab/structures/structure.hpp"

namespace resetlab::ui {

class BlockDiagramView : public QWidget {
  Q_OBJECT

public:
  explicit BlockDiagramView(QWidget* parent = nullptr);

  /// Draws `controller` with `accent` on its reset element, its blocks captioned by `labels`.
  void setController(const Controller& controller, const QColor& accent, const ChainLabels& labels = {});
  /// Draws `message` instead (e.g. while the structure is being tuned).
  void showMessage(const QString& message);

  /// The controller drawn, if any.
  const std::optional<Controller>& controller() const { return controller_; }
  const QString& message() const { return message_; }

  QSize sizeHint() const override;
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int width) const override;

protected:
  void paintEvent(QPaintEvent* event) override;

private:
  std::optional<Controller> controller_;
  QColor accent_;
  ChainLabels labels_;
  QString message_;
};

}  // namespace resetlab::ui
