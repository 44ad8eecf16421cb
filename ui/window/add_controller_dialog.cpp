// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/add_controller_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>
#include <exception>

#include "figures/structure_names.hpp"
#include "window/controller_edit.hpp"

namespace resetlab::ui {

namespace {

std::string stemOf(ControllerKind kind) {
  return kind == ControllerKind::ResetPid ? std::string("reset") : std::string(toString(kind));
}

}  // namespace

std::pair<std::string, QString> suggestedNameAndLabel(const Design& design, ControllerKind kind) {
  const std::string stem = stemOf(kind);
  const std::string name = unusedName(design, stem);
  QString label = structureName(kind);
  if (name != stem) label += QLatin1Char(' ') + QString::fromStdString(name.substr(stem.size() + 1));
  return {name, label};
}

AddControllerDialog::AddControllerDialog(const Design& design, QWidget* parent)
    : QDialog(parent),
      design_(design),
      structure_(new QComboBox(this)),
      label_(new QLineEdit(this)),
      name_(new QLineEdit(this)),
      problem_(new QLabel(this)) {
  setWindowTitle(tr("Add controller"));
  for (ControllerKind k : choosableStructures()) structure_->addItem(structureName(k), static_cast<int>(k));
  structure_->setCurrentIndex(structure_->findData(static_cast<int>(ControllerKind::Cglp)));
  structure_->setToolTip(tr("The new controller's structure; it is tuned for 150 Hz and 45° of phase margin, which "
                            "the parameter panel then edits."));
  label_->setToolTip(tr("Shown in legends, tables and the report."));
  name_->setToolTip(tr("The controller's name in the design file and on the command line: lower-case letters, "
                       "digits, '_' or '-'."));
  problem_->setStyleSheet(QStringLiteral("color: #b03020;"));
  problem_->setWordWrap(true);
  auto* form = new QFormLayout;
  form->addRow(tr("Structure"), structure_);
  form->addRow(tr("Label"), label_);
  form->addRow(tr("Name"), name_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &AddControllerDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(problem_);
  layout->addWidget(buttons);
  connect(structure_, &QComboBox::currentIndexChanged, this, &AddControllerDialog::suggestName);
  connect(name_, &QLineEdit::textEdited, this, [this] { nameEdited_ = true; });
  suggestName();
}

void AddControllerDialog::suggestName() {
  if (nameEdited_) return;
  const auto [name, label] = suggestedNameAndLabel(design_, static_cast<ControllerKind>(structure_->currentData().toInt()));
  name_->setText(QString::fromStdString(name));
  label_->setText(label);
}

ControllerSpec AddControllerDialog::controller() const {
  return newController(static_cast<ControllerKind>(structure_->currentData().toInt()), name_->text().trimmed().toStdString(),
                       label_->text().trimmed().toStdString());
}

void AddControllerDialog::accept() {
  try {
    (void)withController(design_, controller());
  } catch (const std::exception& e) {
    problem_->setText(QString::fromStdString(e.what()));
    return;
  }
  QDialog::accept();
}

}  // namespace resetlab::ui
