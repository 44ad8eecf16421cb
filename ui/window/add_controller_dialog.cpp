// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/add_controller_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>
#include <algorithm>
#include <exception>

#include "resetlab/structures/structure_registry.hpp"
#include "window/controller_edit.hpp"

namespace resetlab::ui {

std::pair<std::string, QString> suggestedNameAndLabel(const Design& design, const std::string& kind) {
  const StructureInfo& info = structureOf(kind).info();
  const std::string stem = info.nameStem.empty() ? info.kind : info.nameStem;
  const std::string name = unusedName(design, stem);
  QString label = QString::fromStdString(info.name);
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
  // Every structure the window builds; the first the design does not have yet is suggested.
  int suggested = -1;
  for (const Structure* s : choosableStructures()) {
    structure_->addItem(QString::fromStdString(s->info().name), QString::fromStdString(s->info().kind));
    const bool present = std::any_of(design.controllers.begin(), design.controllers.end(),
                                     [s](const ControllerSpec& c) { return c.kind == s->info().kind; });
    if (suggested < 0 && !present) suggested = structure_->count() - 1;
  }
  structure_->setCurrentIndex(std::max(suggested, 0));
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
  const auto [name, label] = suggestedNameAndLabel(design_, structure_->currentData().toString().toStdString());
  name_->setText(QString::fromStdString(name));
  label_->setText(label);
}

ControllerSpec AddControllerDialog::controller() const {
  return newController(structure_->currentData().toString().toStdString(), name_->text().trimmed().toStdString(),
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
