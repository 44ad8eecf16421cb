// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file slider_spin.hpp
/// A slider with a linked spin box for one real parameter, on a linear or logarithmic scale.
/// User changes (slider or spin box) emit `edited`; setValue() from code does not.
#include <QWidget>

class QBoxLayout;
class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace resetlab::ui {

class SliderSpin : public QWidget {
  Q_OBJECT

public:
  enum class Scale { Linear, Log };

  /// `minimum` < `maximum`; for Scale::Log both > 0. `decimals` of the spin box; `suffix` e.g. " Hz".
  SliderSpin(const QString& label, double minimum, double maximum, Scale scale, int decimals,
             const QString& suffix, QWidget* parent = nullptr);

  double value() const;
  /// Shows `value` without emitting `edited`. A value beyond the spin box's range (a design file
  /// may hold one) widens that range to show it as it is; the slider then stays at its end.
  void setValue(double value);
  /// Lets the spin box go beyond the slider's range (e.g. down to 0 under a log slider).
  void setSpinRange(double minimum, double maximum);
  /// Tooltip on the label, slider and spin box.
  void setHelp(const QString& text);

  QSlider* slider() const { return slider_; }
  QDoubleSpinBox* spinBox() const { return spin_; }

  static constexpr int kSteps = 1000;  ///< slider positions

Q_SIGNALS:
  /// The user changed the value.
  void edited(double value);
  /// The user finished a change (slider released, spin box editing finished).
  void editFinished();

private:
  double fromSlider(int position) const;
  int toSlider(double value) const;

  QLabel* label_;
  QSlider* slider_;
  QDoubleSpinBox* spin_;
  double minimum_;  // of the slider
  double maximum_;
  double spinMinimum_;  // of the spin box, as configured
  double spinMaximum_;
  double rangeMinimum_;  // of the spin box now: widened to show an out-of-range value
  double rangeMaximum_;
  Scale scale_;
  bool updating_ = false;
};

/// A new control with its tooltip `help`, appended to `layout` (the panels' rows).
SliderSpin* addSliderSpin(QBoxLayout* layout, const QString& label, double minimum, double maximum,
                          SliderSpin::Scale scale, int decimals, const QString& suffix, const QString& help,
                          QWidget* parent);

}  // namespace resetlab::ui
