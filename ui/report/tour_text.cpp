// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/tour_text.hpp"

#include "report/report_html.hpp"

namespace resetlab::ui {

QString tourRichText(const std::string& text) {
  QString s = html::esc(text);
  for (const char* tag : {"b", "i", "sub", "sup"}) {
    const QString t = QString::fromLatin1(tag);
    s.replace(QStringLiteral("&lt;%1&gt;").arg(t), QStringLiteral("<%1>").arg(t));
    s.replace(QStringLiteral("&lt;/%1&gt;").arg(t), QStringLiteral("</%1>").arg(t));
  }
  return s;
}

QString tourStepHtml(const TourStep& step) {
  QString out;
  for (const std::string& p : step.paragraphs) out += QStringLiteral("<p>%1</p>").arg(tourRichText(p));
  out += QStringLiteral("<p align=\"center\" style=\"font-size:11pt\"><b>%1</b></p>").arg(html::esc(step.equation));
  if (!step.equationNote.empty())
    out += QStringLiteral("<p align=\"center\" style=\"color:#555\"><i>%1</i></p>").arg(html::esc(step.equationNote));
  out += QStringLiteral("<p style=\"color:#1b5e20\"><b>What to take away:</b> %1</p>").arg(tourRichText(step.learned));
  return out;
}

}  // namespace resetlab::ui
