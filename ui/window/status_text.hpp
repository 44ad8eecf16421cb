// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file status_text.hpp
/// The one-line status message of the window. A new message repaints the line and nothing else:
/// a QLabel asks the window's layout to recompute on every new text, which every recompute of a
/// slider move would pay for. A message longer than the line ends in "…"; the tooltip then holds it
/// in full.
#include <QString>
#include <QWidget>

namespace resetlab::ui {

class StatusText : public QWidget {
  Q_OBJECT

public:
  explicit StatusText(QWidget* parent = nullptr);

  void setText(const QString& text);
  const QString& text() const { return text_; }

  /// One line of the font; the width is the layout's to give (the text never widens the window).
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

private:
  void updateToolTip();

  QString text_;
};

}  // namespace resetlab::ui
