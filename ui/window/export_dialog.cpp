// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/export_dialog.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <exception>

#include "resetlab/base/errors.hpp"

namespace resetlab::ui {

namespace {
const QString kFolderKey = QStringLiteral("export/folder");
}

ExportDialog::ExportDialog(const Design& design, const QString& folder, QWidget* parent)
    : QDialog(parent),
      controller_(new QComboBox(this)),
      cName_(new QLineEdit(this)),
      format_(new QComboBox(this)),
      float32_(new QCheckBox(tr("float arithmetic (single precision)"), this)),
      folder_(new QLineEdit(folder, this)) {
  setWindowTitle(tr("Export controller"));
  for (const ControllerSpec& c : design.controllers)
    controller_->addItem(QStringLiteral("%1 (%2)").arg(QString::fromStdString(c.label), QString::fromStdString(c.name)),
                         QString::fromStdString(c.name));
  format_->addItem(tr("C99: resetlab_NAME.h and .c"), QStringLiteral("c"));
  format_->addItem(tr("JSON: resetlab_NAME.json (matrices and second-order sections)"), QStringLiteral("json"));
  cName_->setToolTip(tr("NAME in resetlab_NAME_step: letters, digits and _, not starting with a digit"));
  auto* browse = new QPushButton(tr("Browse…"), this);
  auto* folderRow = new QHBoxLayout;
  folderRow->addWidget(folder_, 1);
  folderRow->addWidget(browse);
  auto* form = new QFormLayout;
  form->addRow(tr("&Controller:"), controller_);
  form->addRow(tr("C &name:"), cName_);
  form->addRow(tr("&Format:"), format_);
  form->addRow(QString(), float32_);
  form->addRow(tr("F&older:"), folderRow);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(browse, &QPushButton::clicked, this, &ExportDialog::chooseFolder);
  connect(controller_, &QComboBox::currentIndexChanged, this, &ExportDialog::controllerChanged);
  connect(format_, &QComboBox::currentIndexChanged, this,
          [this] { float32_->setEnabled(format_->currentData().toString() == QStringLiteral("c")); });
  controllerChanged();
}

void ExportDialog::controllerChanged() {
  cName_->setText(QString::fromStdString(cIdentifierFor(controller_->currentData().toString().toStdString())));
}

void ExportDialog::chooseFolder() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Export into folder"), folder_->text());
  if (!dir.isEmpty()) folder_->setText(dir);
}

ExportChoices ExportDialog::choices() const {
  ExportChoices c;
  c.controller = controller_->currentData().toString().toStdString();
  c.cName = cName_->text().trimmed().toStdString();
  c.format = format_->currentData().toString() == QStringLiteral("json") ? ExportFormat::Json : ExportFormat::C;
  c.precision = float32_->isChecked() && c.format == ExportFormat::C ? ExportPrecision::Float32 : ExportPrecision::Double;
  c.folder = folder_->text().trimmed();
  return c;
}

void ExportDialog::setChoices(const ExportChoices& c) {
  const int i = controller_->findData(QString::fromStdString(c.controller));
  if (i >= 0) controller_->setCurrentIndex(i);
  if (!c.cName.empty()) cName_->setText(QString::fromStdString(c.cName));
  format_->setCurrentIndex(c.format == ExportFormat::Json ? 1 : 0);
  float32_->setChecked(c.precision == ExportPrecision::Float32);
  folder_->setText(c.folder);
}

QStringList exportController(const DesignSource& source, const ExportChoices& choices) {
  if (choices.folder.isEmpty()) throw InputError("choose a folder to export into");
  const ControllerExport e = controllerExport(source, choices.controller, choices.cName);
  QStringList written;
  for (const auto& path : writeControllerExport(e, choices.format, choices.precision, choices.folder.toStdString()))
    written << QString::fromStdString(path.string());
  return written;
}

void exportControllerWithDialog(QWidget* parent, const Design& design, const QString& filePath) {
  QSettings settings;
  const QString start = settings.value(kFolderKey, filePath.isEmpty() ? QDir::homePath() : QFileInfo(filePath).absolutePath())
                            .toString();
  ExportDialog dialog(design, start, parent);
  if (dialog.exec() != QDialog::Accepted) return;
  const ExportChoices choices = dialog.choices();
  DesignSource source;
  source.design = design;
  source.text = serializeDesign(design);
  source.origin = filePath.isEmpty() ? std::string("unsaved design") : QFileInfo(filePath).fileName().toStdString();
  try {
    const QStringList written = exportController(source, choices);
    settings.setValue(kFolderKey, choices.folder);
    QMessageBox::information(parent, QObject::tr("Controller exported"),
                             QObject::tr("Wrote:\n%1").arg(written.join(QLatin1Char('\n'))));
  } catch (const std::exception& e) {
    QMessageBox::critical(parent, QObject::tr("Controller not exported"),
                          QObject::tr("Nothing was written:\n\n%1").arg(QString::fromStdString(e.what())));
  }
}

}  // namespace resetlab::ui
