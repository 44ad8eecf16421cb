// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file recent_files.hpp
/// The "Open Recent" menu, kept in QSettings (key "recentFiles", newest first, at most kMax).
#include <QObject>
#include <QStringList>

class QMenu;

namespace resetlab::ui {

class RecentFiles : public QObject {
  Q_OBJECT

public:
  static constexpr int kMax = 8;

  explicit RecentFiles(QMenu* menu, QObject* parent = nullptr);

  QStringList files() const;
  /// Puts `path` first (removing an older entry of it).
  void add(const QString& path);
  void remove(const QString& path);

Q_SIGNALS:
  void openRequested(const QString& path);

private:
  void store(const QStringList& files);
  void rebuildMenu();

  QMenu* menu_;
};

}  // namespace resetlab::ui
