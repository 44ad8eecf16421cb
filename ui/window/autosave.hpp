// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file autosave.hpp
/// Autosave and crash recovery. While the design has unsaved changes it is written (atomically,
/// as a `resetlab.design/1` file) to QStandardPaths::AppDataLocation every kPeriodMs and
/// kAfterEditMs after an edit. A clean exit removes the file and records the time; at start, an
/// autosave newer than the last clean exit means the previous run ended abnormally and can be
/// restored.
#include <QDateTime>
#include <QObject>
#include <QString>
#include <QTimer>

namespace resetlab::ui {

class Document;

class Autosave : public QObject {
  Q_OBJECT

public:
  static constexpr int kPeriodMs = 30000;
  static constexpr int kAfterEditMs = 3000;

  explicit Autosave(Document* document, QObject* parent = nullptr);

  /// The autosave file.
  static QString path();
  /// An autosave left by a run that did not exit cleanly: its path, or empty.
  static QString pendingRecovery();
  /// The file the autosaved design belonged to (empty if untitled) and when it was written.
  static QString recoverySource();
  static QDateTime recoveryTime();
  /// Removes the autosave file (recovery declined or done).
  static void discard();

  /// Writes the autosave now if the design has unsaved changes (removes it otherwise).
  /// Returns false and sets `error` if it cannot be written.
  bool saveNow(QString* error = nullptr);
  /// Turns autosaving on or off (on by default).
  void setEnabled(bool enabled);
  /// Call on a clean exit: removes the autosave and records the time.
  void markCleanExit();

private:
  Document* document_;
  QTimer periodic_;
  QTimer afterEdit_;
  bool enabled_ = true;
};

}  // namespace resetlab::ui
