// SPDX-License-Identifier: GPL-3.0-or-later
#include "builtin_resources.hpp"

#include <QFile>
#include <mutex>

#include "resetlab/base/errors.hpp"

// Q_INIT_RESOURCE declares the resource's initialiser: it must be used outside any namespace.
static void registerResetlabResource() { Q_INIT_RESOURCE(resetlab); }

namespace resetlab::ui {

void initBuiltinResources() {
  static std::once_flag once;
  std::call_once(once, registerResetlabResource);
}

QByteArray builtinResource(const QString& name) {
  initBuiltinResources();
  QFile file(QStringLiteral(":/resetlab/") + name);
  if (!file.open(QIODevice::ReadOnly)) throw InputError("the built-in " + name.toStdString() + " is missing from this build");
  return file.readAll();
}

Tour builtinTour() { return parseTour(builtinResource(QStringLiteral("tour.json")).toStdString(), "built-in tour"); }

}  // namespace resetlab::ui
