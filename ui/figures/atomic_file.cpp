// SPDX-License-Identifier: GPL-3.0-or-later
#include "figures/atomic_file.hpp"

#include <QObject>
#include <QSaveFile>

namespace resetlab::ui {

QString writeFileAtomically(const QString& path, const std::function<bool(QIODevice& file)>& write) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return file.errorString();
  if (!write(file)) {
    const QString why = file.error() != QFileDevice::NoError ? file.errorString() : QObject::tr("the data could not be encoded");
    file.cancelWriting();
    return why;
  }
  if (!file.commit()) return file.errorString();
  return {};
}

}  // namespace resetlab::ui
