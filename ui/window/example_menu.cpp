// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/example_menu.hpp"

#include <QAction>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenu>
#include <QStandardPaths>
#include <algorithm>
#include <exception>
#include <filesystem>
#include <string>

#include "builtin_resources.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/base/text_file.hpp"
#include "resetlab/design/design_io.hpp"

namespace resetlab::ui {

namespace {

const QString kIndex = QStringLiteral("examples/examples.json");
constexpr const char* kIndexSchema = "resetlab.examples/1";

[[noreturn]] void fail(const QString& key, const QString& expected) {
  throw InputError("the built-in examples.json: " + key.toStdString() + " must be " + expected.toStdString());
}

QString requiredText(const QJsonObject& o, const QString& key, const QString& where) {
  const QJsonValue v = o.value(key);
  if (!v.isString() || v.toString().trimmed().isEmpty()) fail(where + QLatin1Char('.') + key, QStringLiteral("a non-empty string"));
  return v.toString();
}

Example readExample(const QJsonValue& value, const QString& where) {
  if (!value.isObject()) fail(where, QStringLiteral("an object {file, title, description[, data]}"));
  const QJsonObject o = value.toObject();
  for (const QString& key : o.keys())
    if (key != QLatin1String("file") && key != QLatin1String("title") && key != QLatin1String("description") &&
        key != QLatin1String("data"))
      fail(where + QLatin1Char('.') + key, QStringLiteral("absent (the keys are file, title, description, data)"));
  Example e;
  e.file = requiredText(o, QStringLiteral("file"), where);
  if (!e.file.endsWith(QLatin1String(".json")) || e.file.contains(QLatin1Char('/')))
    fail(where + QStringLiteral(".file"), QStringLiteral("a design file name ending in .json, got '%1'").arg(e.file));
  e.title = requiredText(o, QStringLiteral("title"), where);
  e.description = requiredText(o, QStringLiteral("description"), where);
  const QJsonValue data = o.value(QStringLiteral("data"));
  if (!data.isUndefined()) {
    if (!data.isArray()) fail(where + QStringLiteral(".data"), QStringLiteral("a list of file names"));
    for (const QJsonValue& d : data.toArray()) {
      if (!d.isString() || d.toString().isEmpty() || d.toString().contains(QLatin1Char('/')))
        fail(where + QStringLiteral(".data"), QStringLiteral("a list of file names (without folders)"));
      e.data << d.toString();
    }
  }
  return e;
}

// Writes a data file of an example where it is missing or differs from the built-in one.
void provide(const QString& name, const QDir& folder) {
  const QByteArray text = builtinResource(QStringLiteral("examples/") + name);
  const std::filesystem::path path = folder.filePath(name).toStdString();
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    try {
      if (readTextFile(path, "an example's data file") == text.toStdString()) return;
    } catch (const InputError&) {
      // unreadable: written anew below
    }
  }
  writeFileAtomically(path, text.toStdString());
}

}  // namespace

std::vector<Example> builtinExamples() {
  QJsonParseError error{};
  const QJsonDocument doc = QJsonDocument::fromJson(builtinResource(kIndex), &error);
  if (error.error != QJsonParseError::NoError)
    throw InputError("the built-in examples.json is not valid JSON: " + error.errorString().toStdString() + " at offset " +
                     std::to_string(error.offset));
  const QJsonObject root = doc.object();
  if (root.value(QStringLiteral("schema")).toString() != QLatin1String(kIndexSchema))
    fail(QStringLiteral("schema"), QStringLiteral("\"%1\"").arg(QLatin1String(kIndexSchema)));
  const QJsonValue list = root.value(QStringLiteral("examples"));
  if (!list.isArray() || list.toArray().isEmpty()) fail(QStringLiteral("examples"), QStringLiteral("a list of at least one example"));
  std::vector<Example> examples;
  const QJsonArray array = list.toArray();
  for (qsizetype i = 0; i < array.size(); ++i) examples.push_back(readExample(array.at(i), QStringLiteral("examples[%1]").arg(i)));
  return examples;
}

QString exampleDataFolder() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation)).filePath(QStringLiteral("examples"));
}

Design loadBuiltinExample(const QString& file) {
  const std::vector<Example> examples = builtinExamples();
  const auto it = std::find_if(examples.begin(), examples.end(), [&](const Example& e) { return e.file == file; });
  if (it == examples.end()) throw InputError("there is no built-in example " + file.toStdString());
  const QByteArray text = builtinResource(QStringLiteral("examples/") + file);
  std::filesystem::path baseDir;
  if (!it->data.isEmpty()) {
    const QDir folder(exampleDataFolder());
    if (!folder.mkpath(QStringLiteral(".")))
      throw InputError("cannot create the folder " + folder.path().toStdString() + " for the data of the example " +
                       file.toStdString());
    for (const QString& name : it->data) provide(name, folder);
    baseDir = folder.path().toStdString();
  }
  return parseDesign(text.toStdString(), "built-in example " + file.toStdString(), baseDir);
}

void addExampleActions(QMenu& menu, const std::function<void(const QString& file)>& open) {
  std::vector<Example> examples;
  try {
    examples = builtinExamples();
  } catch (const std::exception& e) {
    QAction* broken = menu.addAction(QObject::tr("No examples: %1").arg(QString::fromStdString(e.what())));
    broken->setEnabled(false);
    return;
  }
  for (const Example& e : examples) {
    QAction* action = menu.addAction(e.title);
    action->setStatusTip(e.description);
    action->setToolTip(e.description);
    action->setData(e.file);
    QObject::connect(action, &QAction::triggered, &menu, [open, file = e.file] { open(file); });
  }
  menu.setToolTipsVisible(true);
}

}  // namespace resetlab::ui
