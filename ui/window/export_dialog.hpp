// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file export_dialog.hpp
/// File → Export controller…: the options of `resetlab export` (controller, format, float32,
/// folder) in a small dialog, and the export itself through the same core function
/// (writeControllerExport), so the window and the command line write the same files.
#include <QDialog>
#include <QString>

#include "resetlab/export/controller_export.hpp"
#include "resetlab/design/design_io.hpp"

class QCheckBox;
class QComboBox;
class QLineEdit;

namespace resetlab::ui {

/// The dialog's choices.
struct ExportChoices {
  std::string controller;  ///< the controller's name in the design
  std::string cName;       ///< NAME of resetlab_NAME_step
  ExportFormat format = ExportFormat::C;
  ExportPrecision precision = ExportPrecision::Double;
  QString folder;
};

class ExportDialog : public QDialog {
  Q_OBJECT
 public:
  /// Offers the controllers of `design`; the folder starts at `folder`.
  ExportDialog(const Design& design, const QString& folder, QWidget* parent = nullptr);

  ExportChoices choices() const;
  /// Sets the choices as a user would (for tests and for remembering the last export).
  void setChoices(const ExportChoices& choices);

 private:
  void controllerChanged();
  void chooseFolder();

  QComboBox* controller_;
  QLineEdit* cName_;
  QComboBox* format_;
  QCheckBox* float32_;
  QLineEdit* folder_;
};

/// Writes the export `choices` asks for of the design `source`. Returns the files written, or
/// throws InputError / DesignError with the message to show.
QStringList exportController(const DesignSource& source, const ExportChoices& choices);

/// Runs the dialog over the window's design and exports: a message box says what was written or
/// why nothing was. `filePath` is the design's file (empty: unsaved), for the design's digest
/// and the starting folder.
void exportControllerWithDialog(QWidget* parent, const Design& design, const QString& filePath);

}  // namespace resetlab::ui
