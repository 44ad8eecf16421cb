// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file atomic_file.hpp
/// Writing a figure, report or image file so that a failure never leaves half of it: QSaveFile
/// writes a temporary file next to the target and renames it over the target only when complete.
#include <QString>
#include <functional>

class QIODevice;

namespace resetlab::ui {

/// Opens a temporary file for `path`, lets `write` fill it, and replaces `path` with it if `write`
/// returned true and the commit succeeded. Returns an empty string on success, else why it failed
/// (the temporary file is then removed and `path` is left as it was). An exception thrown by
/// `write` propagates, with the same guarantee.
QString writeFileAtomically(const QString& path, const std::function<bool(QIODevice& file)>& write);

}  // namespace resetlab::ui
