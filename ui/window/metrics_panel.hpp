// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file metrics_panel.hpp
/// The metrics beside the figures: the table of the session's result on screen (MetricsModel:
/// a value and a Δ column per shown controller, Δ since the last edit step), its "resets per
/// period" row following the identification sweep as it streams in, and the notes under it: why
/// the design or a shown controller cannot be computed, and the shown reset controllers whose
/// base linear loop is unstable; and, for a shown controller none of whose applicable stability
/// certificates holds, a "Tune under …" link that asks for the tuner run under the certificate's
/// constraint (tuneUnderCertificate). The table's columns only ever widen, so new values never move
/// the figures beside it.
#include <QString>
#include <QWidget>
#include <functional>
#include <map>
#include <string>
#include <vector>

class QLabel;
class QTableView;

namespace resetlab {
struct ControllerResult;
}

namespace resetlab::ui {

class MetricsModel;
class Session;

class MetricsPanel : public QWidget {
  Q_OBJECT

public:
  explicit MetricsPanel(Session* session, QWidget* parent = nullptr);

  MetricsModel* model() const { return model_; }
  /// The notes under the table.
  QString problemsText() const;
  /// The "Tune under …" links, one per shown uncertified controller (href: the controller's name).
  QLabel* certificateLinks() const { return certify_; }

Q_SIGNALS:
  /// The user clicked "Tune under …" for `controller`: tune it under the tuner's `constraint`.
  void tuneUnderCertificate(const QString& controller, const QString& constraint);

private:
  void onResultShown();
  void onShownChanged();
  void onIdentifiedPoint(const QString& controller);
  void showProblems();
  /// The "Tune under …" links of the shown controllers that no certificate certifies.
  void showCertificateLinks(const std::function<bool(const ControllerResult&)>& isShown);
  /// Widens the columns first..last to their contents (never narrows them) and fits the table's
  /// height to its rows.
  void fitColumns(int first, int last);

  Session* session_;
  MetricsModel* model_;
  QTableView* view_;
  QLabel* problems_;
  QLabel* certify_;
  std::map<std::string, std::string> tuneConstraints_;  // by shown uncertified controller
  std::vector<int> columnWidths_;
  quint64 shownSerial_ = ~quint64{0};           // the edit step the Δ baseline belongs to
  std::map<std::string, int> mostResetsShown_;  // by reset controller: the count its row shows
};

}  // namespace resetlab::ui
