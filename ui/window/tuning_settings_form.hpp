// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file tuning_settings_form.hpp
/// The part of the Optimise… dialog that states a tuning problem (resetlab::TuningSettings,
/// DESIGN §3.15): the controller; the decision variables, each with its bounds (f_c in Hz, the
/// phase margin in degrees); the objective; the constraints (phase margin, peak |S_DF| or
/// |S_∞|, no divergence, base-linear stability, H_β); the seed and the budget. It only states
/// the problem: validation is resetlab::validateTuningSettings', run by the dialog.
#include <QWidget>
#include <map>
#include <vector>

#include "resetlab/design/design.hpp"
#include "resetlab/design/tuning_settings.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace resetlab::ui {

class TuningSettingsForm : public QWidget {
  Q_OBJECT

public:
  explicit TuningSettingsForm(QWidget* parent = nullptr);

  /// Fills the form for `design`: from its `tuning` object when it has one, otherwise the
  /// defaults for its last Reset PID (or its first controller).
  void setDesign(const Design& design);
  /// Shows `settings` (its controller must be one of the design's). Constraints the form has no
  /// control for (e.g. gm_db>=6 from a design file) are kept and listed.
  void setSettings(const TuningSettings& settings);
  /// The problem as the form states it; not validated. An empty `vary` means no variable was
  /// ticked (the dialog refuses it rather than taking the defaults).
  TuningSettings settings() const;

  QComboBox* controllerBox() const { return controller_; }
  QCheckBox* varyBox(const TuningVariable& v) const { return rows_.at(v).vary; }
  QDoubleSpinBox* lowBox(const TuningVariable& v) const { return rows_.at(v).low; }
  QDoubleSpinBox* highBox(const TuningVariable& v) const { return rows_.at(v).high; }

Q_SIGNALS:
  /// The user changed something.
  void changed();

private:
  struct VariableRow {
    QCheckBox* vary = nullptr;
    QDoubleSpinBox* low = nullptr;
    QDoubleSpinBox* high = nullptr;
  };

  QWidget* buildVariables();
  QWidget* buildObjective();
  QWidget* buildConstraints();
  /// The defaults for the chosen controller: its kind's variables, bounds around its spec.
  void showDefaultsFor(const std::string& controller);
  void updateEnabled();

  Design design_;
  QComboBox* controller_;
  std::map<TuningVariable, VariableRow> rows_;
  std::vector<TuningVariable> order_;  // settings()'s order: the variables given first, then the rest
  QComboBox* objective_ = nullptr;
  QComboBox* precision_ = nullptr;
  QDoubleSpinBox* weight_ = nullptr;
  QCheckBox* pmOn_ = nullptr;
  QDoubleSpinBox* pm_ = nullptr;
  QCheckBox* peakOn_ = nullptr;
  QDoubleSpinBox* peak_ = nullptr;
  QComboBox* peakKind_ = nullptr;
  QCheckBox* noDivergence_ = nullptr;
  QCheckBox* baseLinear_ = nullptr;
  QCheckBox* hBeta_ = nullptr;
  QLabel* otherConstraints_ = nullptr;
  std::vector<TuningConstraint> other_;  // constraints the form has no control for
  QSpinBox* seed_ = nullptr;
  QSpinBox* budget_ = nullptr;
  bool filling_ = false;
};

}  // namespace resetlab::ui
