// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the Qt tests read from the source tree, and the report's text they search.
#include <QString>
#include <QtGlobal>
#include <vector>

#include "report/report_types.hpp"

namespace resetlab::ui::testing {

/// The source tree: $RESETLAB_SOURCE_DIR, or two folders above this test's source.
inline QString sourceDir() {
  const QByteArray root = qgetenv("RESETLAB_SOURCE_DIR");
  return root.isEmpty() ? QStringLiteral(QT_TESTCASE_SOURCEDIR "/../..") : QString::fromLocal8Bit(root);
}

/// The HTML of every block, one per line.
inline QString allText(const std::vector<ReportBlock>& blocks) {
  QString text;
  for (const ReportBlock& b : blocks) text += b.html + QLatin1Char('\n');
  return text;
}

}  // namespace resetlab::ui::testing
