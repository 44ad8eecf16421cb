// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file add_controller_dialog.hpp
/// "Add controller…": the new controller's structure, label and name. OK is refused with the
/// reason shown (a name that is not an identifier or is taken) until the controller fits the design.
#include <QDialog>
#include <string>
#include <utility>

#include "resetlab/design/design.hpp"

class QComboBox;
class QLabel;
class QLineEdit;

namespace resetlab::ui {

class AddControllerDialog : public QDialog {
  Q_OBJECT

public:
  AddControllerDialog(const Design& design, QWidget* parent = nullptr);

  /// The controller as entered (newController of the chosen kind).
  ControllerSpec controller() const;

  QComboBox* structureBox() const { return structure_; }
  QLineEdit* nameEdit() const { return name_; }
  QLineEdit* labelEdit() const { return label_; }
  QLabel* problem() const { return problem_; }

public Q_SLOTS:
  void accept() override;

private:
  void suggestName();

  Design design_;
  QComboBox* structure_;
  QLineEdit* label_;
  QLineEdit* name_;
  QLabel* problem_;
  bool nameEdited_ = false;
};

/// The name and label the dialog suggests for a new controller of `kind`: "cglp", "PID + CgLp";
/// "cglp_2", "PID + CgLp 2" when taken.
std::pair<std::string, QString> suggestedNameAndLabel(const Design& design, const std::string& kind);

}  // namespace resetlab::ui
