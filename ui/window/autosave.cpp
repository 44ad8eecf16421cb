// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/autosave.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>
#include <exception>

#include "resetlab/design/design_io.hpp"
#include "window/document.hpp"

namespace resetlab::ui {

namespace {
const QString kSourceKey = QStringLiteral("autosave/source");
const QString kCleanExitKey = QStringLiteral("autosave/lastCleanExit");
}  // namespace

Autosave::Autosave(Document* document, QObject* parent) : QObject(parent), document_(document) {
  periodic_.setInterval(kPeriodMs);
  afterEdit_.setInterval(kAfterEditMs);
  afterEdit_.setSingleShot(true);
  connect(&periodic_, &QTimer::timeout, this, [this] { saveNow(); });
  connect(&afterEdit_, &QTimer::timeout, this, [this] { saveNow(); });
  connect(document_, &Document::changed, this, [this] {
    if (enabled_ && !afterEdit_.isActive()) afterEdit_.start();
  });
  periodic_.start();
}

QString Autosave::path() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/autosave.resetlab.json");
}

QString Autosave::pendingRecovery() {
  const QFileInfo info(path());
  if (!info.exists()) return {};
  const QDateTime cleanExit = QSettings().value(kCleanExitKey).toDateTime();
  if (cleanExit.isValid() && info.lastModified() <= cleanExit) return {};
  return info.absoluteFilePath();
}

QString Autosave::recoverySource() { return QSettings().value(kSourceKey).toString(); }

QDateTime Autosave::recoveryTime() { return QFileInfo(path()).lastModified(); }

void Autosave::discard() { QFile::remove(path()); }

bool Autosave::saveNow(QString* error) {
  if (!document_->isModified()) {
    discard();
    return true;
  }
  QDir().mkpath(QFileInfo(path()).absolutePath());
  try {
    saveDesign(document_->design(), path().toStdString());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  QSettings().setValue(kSourceKey, document_->filePath());
  return true;
}

void Autosave::setEnabled(bool enabled) {
  enabled_ = enabled;
  if (enabled) {
    periodic_.start();
  } else {
    periodic_.stop();
    afterEdit_.stop();
  }
}

void Autosave::markCleanExit() {
  periodic_.stop();
  afterEdit_.stop();
  discard();
  QSettings().setValue(kCleanExitKey, QDateTime::currentDateTimeUtc());
}

}  // namespace resetlab::ui
