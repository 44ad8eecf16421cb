// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/slider_spin.hpp"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <algorithm>
#include <cmath>

namespace resetlab::ui {

SliderSpin::SliderSpin(const QString& label, double minimum, double maximum, Scale scale, int decimals,
                       const QString& suffix, QWidget* parent)
    : QWidget(parent),
      label_(new QLabel(label, this)),
      slider_(new QSlider(Qt::Horizontal, this)),
      spin_(new QDoubleSpinBox(this)),
      minimum_(minimum),
      maximum_(maximum),
      spinMinimum_(minimum),
      spinMaximum_(maximum),
      rangeMinimum_(minimum),
      rangeMaximum_(maximum),
      scale_(scale) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  label_->setMinimumWidth(64);
  slider_->setRange(0, kSteps);
  slider_->setMinimumWidth(90);
  spin_->setRange(minimum, maximum);
  spin_->setDecimals(decimals);
  spin_->setSuffix(suffix);
  spin_->setKeyboardTracking(false);
  spin_->setMinimumWidth(96);
  spin_->setAlignment(Qt::AlignRight);
  spin_->setSingleStep(scale == Scale::Log ? std::pow(10.0, std::floor(std::log10(minimum))) : (maximum - minimum) / 100.0);
  if (scale == Scale::Log) spin_->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
  layout->addWidget(label_);
  layout->addWidget(slider_, 1);
  layout->addWidget(spin_);

  connect(slider_, &QSlider::valueChanged, this, [this](int position) {
    if (updating_) return;
    const double v = fromSlider(position);
    updating_ = true;
    spin_->setValue(v);
    updating_ = false;
    Q_EMIT edited(spin_->value());
    if (!slider_->isSliderDown()) Q_EMIT editFinished();
  });
  connect(slider_, &QSlider::sliderReleased, this, &SliderSpin::editFinished);
  connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    if (updating_) return;
    updating_ = true;
    slider_->setValue(toSlider(v));
    updating_ = false;
    Q_EMIT edited(v);
    Q_EMIT editFinished();
  });
}

double SliderSpin::value() const { return spin_->value(); }

void SliderSpin::setValue(double value) {
  if (!std::isfinite(value)) return;
  updating_ = true;
  // setRange always asks the layout to re-measure the spin box: only when the range changes.
  const double lo = std::min(value, spinMinimum_);
  const double hi = std::max(value, spinMaximum_);
  if (lo != rangeMinimum_ || hi != rangeMaximum_) {
    spin_->setRange(lo, hi);
    rangeMinimum_ = lo;
    rangeMaximum_ = hi;
  }
  spin_->setValue(value);
  slider_->setValue(toSlider(value));
  updating_ = false;
}

void SliderSpin::setSpinRange(double minimum, double maximum) {
  spinMinimum_ = minimum;
  spinMaximum_ = maximum;
  updating_ = true;
  spin_->setRange(minimum, maximum);
  rangeMinimum_ = minimum;
  rangeMaximum_ = maximum;
  updating_ = false;
}

void SliderSpin::setHelp(const QString& text) {
  label_->setToolTip(text);
  slider_->setToolTip(text);
  spin_->setToolTip(text);
}

double SliderSpin::fromSlider(int position) const {
  const double t = static_cast<double>(position) / kSteps;
  if (scale_ == Scale::Log) return minimum_ * std::pow(maximum_ / minimum_, t);
  return minimum_ + (maximum_ - minimum_) * t;
}

int SliderSpin::toSlider(double value) const {
  const double v = std::clamp(value, minimum_, maximum_);  // the spin box may go further
  const double t = scale_ == Scale::Log ? std::log(v / minimum_) / std::log(maximum_ / minimum_)
                                        : (v - minimum_) / (maximum_ - minimum_);
  return static_cast<int>(std::lround(t * kSteps));
}

SliderSpin* addSliderSpin(QBoxLayout* layout, const QString& label, double minimum, double maximum,
                          SliderSpin::Scale scale, int decimals, const QString& suffix, const QString& help,
                          QWidget* parent) {
  auto* control = new SliderSpin(label, minimum, maximum, scale, decimals, suffix, parent);
  control->setHelp(help);
  layout->addWidget(control);
  return control;
}

}  // namespace resetlab::ui
