// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file paper_figure.hpp
/// What a regenerated figure of the paper is: its plot builder, its caption and the claims of the
/// paper it checks, each with ResetLab's verdict (paper_figures.hpp makes them).
#include <functional>
#include <vector>

#include <QString>

class QCustomPlot;

namespace resetlab::ui {

/// How ResetLab's result compares with a claim of the paper.
enum class ClaimVerdict {
  Reproduced,     ///< ResetLab computes what the paper states
  Partly,         ///< the direction holds, the size differs (or only part of the claim holds)
  NotReproduced,  ///< ResetLab computes the opposite, or a clearly different value
  NotAvailable,   ///< the paper's data are not available (measured FRF, photographs)
};
/// "reproduced" | "partly reproduced" | "not reproduced" | "not available"
inline QString toString(ClaimVerdict v) {
  switch (v) {
    case ClaimVerdict::Reproduced: return QStringLiteral("reproduced");
    case ClaimVerdict::Partly: return QStringLiteral("partly reproduced");
    case ClaimVerdict::NotReproduced: return QStringLiteral("not reproduced");
    case ClaimVerdict::NotAvailable: return QStringLiteral("not available");
  }
  return {};
}

/// One claim of the paper and what ResetLab computes for it.
struct PaperClaim {
  QString figure;    ///< "Fig. 7a", "Table 1"
  QString claim;     ///< the paper's statement, paraphrased
  QString computed;  ///< what ResetLab computes, with numbers
  ClaimVerdict verdict = ClaimVerdict::Reproduced;
};

/// One regenerated figure.
struct PaperFigure {
  QString id;        ///< "Fig. 2", "Fig. 7a"
  QString fileStem;  ///< "paper_fig02_gfore_phase" (exported file names)
  QString title;     ///< short title
  QString caption;   ///< "Paper: … ResetLab: …" (plain text)
  double aspect = 0.62;  ///< preferred height / width
  std::vector<PaperClaim> claims;
  std::function<void(QCustomPlot&)> build;  ///< fills a plot; captures `data` by reference
};

}  // namespace resetlab::ui
