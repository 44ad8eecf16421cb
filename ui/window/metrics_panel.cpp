// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/metrics_panel.hpp"

#include <QHeaderView>
#include <QLabel>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QStringList>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>
#include <functional>

#include "figures/figure_helpers.hpp"
#include "resetlab/stability/certificates.hpp"
#include "window/document.hpp"
#include "window/metrics_model.hpp"
#include "window/session.hpp"

namespace resetlab::ui {

namespace {
// The widest the table grows, as a share of the screen's width: 1800 px give 720, room for the
// paper's three controllers.
constexpr double kScreenShare = 0.4;

// The tuner constraint as the link names it: its symbol where it has one ("h_beta": H_β).
QString constraintSymbol(const std::string& constraint) {
  return constraint == "h_beta" ? QStringLiteral("H_β") : QString::fromStdString(constraint);
}
}  // namespace

MetricsPanel::MetricsPanel(Session* session, QWidget* parent)
    : QWidget(parent),
      session_(session),
      model_(new MetricsModel(this)),
      view_(new QTableView(this)),
      problems_(new QLabel),
      certify_(new QLabel) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->setSpacing(2);
  auto* title = new QLabel(tr("Metrics"), this);
  QFont bold = title->font();
  bold.setBold(true);
  title->setFont(bold);
  layout->addWidget(title);
  view_->setModel(model_);
  view_->verticalHeader()->setVisible(false);
  view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 6);
  view_->setSelectionMode(QAbstractItemView::NoSelection);
  view_->setAlternatingRowColors(true);
  // Column widths only ever grow, so new values do not resize the figures next to the table.
  view_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  connect(model_, &QAbstractItemModel::modelReset, this, [this] { fitColumns(0, model_->columnCount() - 1); });
  connect(model_, &QAbstractItemModel::dataChanged, this,
          [this](const QModelIndex& from, const QModelIndex& to) { fitColumns(from.column(), to.column()); });
  layout->addWidget(view_);
  // The notes scroll rather than grow, so their length never moves the figures.
  problems_->setWordWrap(true);
  problems_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  problems_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  problems_->setStyleSheet(QStringLiteral("color: #b03020;"));
  certify_->setObjectName(QStringLiteral("certificateLinks"));
  certify_->setWordWrap(true);
  certify_->setTextFormat(Qt::RichText);
  certify_->setTextInteractionFlags(Qt::LinksAccessibleByMouse | Qt::LinksAccessibleByKeyboard);
  certify_->setVisible(false);
  connect(certify_, &QLabel::linkActivated, this, [this](const QString& link) {
    const auto found = tuneConstraints_.find(link.toStdString());
    if (found != tuneConstraints_.end())
      Q_EMIT tuneUnderCertificate(link, QString::fromStdString(found->second));
  });
  auto* notesText = new QWidget;
  auto* notesLayout = new QVBoxLayout(notesText);
  notesLayout->setContentsMargins(0, 0, 0, 0);
  notesLayout->setSpacing(2);
  notesLayout->addWidget(problems_);
  notesLayout->addWidget(certify_);
  notesLayout->addStretch(1);
  auto* notes = new QScrollArea(this);
  notes->setWidget(notesText);
  notes->setWidgetResizable(true);
  notes->setFrameShape(QFrame::NoFrame);
  notes->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  notes->setMinimumHeight(0);
  layout->addWidget(notes, 1);

  connect(session_, &Session::resultShown, this, &MetricsPanel::onResultShown);
  connect(session_, &Session::shownChanged, this, &MetricsPanel::onShownChanged);
  connect(session_, &Session::identifiedPointAdded, this, &MetricsPanel::onIdentifiedPoint);
  connect(session_, &Session::streamingFinished, this, [this] {
    for (const auto& [name, points] : session_->figureData().identified)
      if (mostResetsShown_.count(name)) model_->setResetCounts(name, points.hz, points.resetsPerPeriod);
  });
  if (session_->currentResult()) onResultShown();
}

QString MetricsPanel::problemsText() const { return problems_->text(); }

void MetricsPanel::onResultShown() {
  const LiveResult& result = *session_->currentResult();
  const bool newStep = result.editSerial != shownSerial_;
  shownSerial_ = result.editSerial;
  mostResetsShown_.clear();
  model_->setShown(session_->figureData().shown);
  if (result.error) {
    model_->clear();
  } else {
    using Baseline = MetricsModel::Baseline;
    // A design just opened (New, Open, an example) has nothing to compare with: its first values
    // are not a change from those of the design before it.
    const bool opened = result.editSerial == session_->document()->openedSerial();
    model_->setStudy(*result.study, opened ? Baseline::None : newStep ? Baseline::ShownSoFar : Baseline::Keep);
    for (const ControllerResult& c : result.study->controllers)
      if (c.ok() && hasElement(c.controller)) mostResetsShown_[c.spec.name] = 0;
  }
  showProblems();
}

void MetricsPanel::onShownChanged() {
  if (!session_->currentResult()) return;
  model_->setShown(session_->figureData().shown);
  showProblems();
}

void MetricsPanel::onIdentifiedPoint(const QString& controller) {
  // The row follows the sweep when its number changes (a table repaint per point would slow the
  // plots streaming beside it); the sweep's end writes the bands into its tooltip.
  const std::string name = controller.toStdString();
  const auto shown = mostResetsShown_.find(name);
  if (shown == mostResetsShown_.end()) return;
  const IdentifiedPoints& points = session_->figureData().identified.at(name);
  const int most = points.resetsPerPeriod.empty()
                       ? 0
                       : *std::max_element(points.resetsPerPeriod.begin(), points.resetsPerPeriod.end());
  if (most > shown->second) {
    shown->second = most;
    model_->setResetCounts(name, points.hz, points.resetsPerPeriod);
  }
}

void MetricsPanel::showProblems() {
  const LiveResult& result = *session_->currentResult();
  const std::vector<std::string>& shown = session_->shownControllers();
  const auto isShown = [&](const ControllerResult& c) {
    return std::find(shown.begin(), shown.end(), c.spec.name) != shown.end();
  };
  QStringList problems;
  if (result.error) {
    problems << QString::fromStdString(*result.error);
  } else {
    const StudyResult& study = *result.study;
    if (study.stageError) problems << QString::fromStdString(*study.stageError);
    for (const ControllerResult& c : study.controllers) {
      if (!isShown(c)) continue;  // what the plots and the metrics do not show, the notes do not either
      if (c.error)
        problems << tr("%1 cannot be computed: %2").arg(controllerLabel(c), QString::fromStdString(*c.error));
      if (c.timeDomainError) problems << QString::fromStdString(*c.timeDomainError);
      if (c.ok() && c.stability.baseLinearChecked && !c.stability.baseLinearStable && c.controller.resetElement)
        problems << tr("%1: the base linear loop (γ = 1) is unstable, so H_β cannot certify it; the sampled "
                       "simulations are the evidence of stability.")
                        .arg(controllerLabel(c));
      // Where no certificate holds, why, for each that applies and that the tuner cannot aim at
      // (those have their "Tune under" link below).
      if (c.ok()) {
        const std::vector<CertificateRecord> records = certificateRecords(c.controller, c.stability);
        if (!anyCertificateHolds(records))
          for (const CertificateRecord& r : records)
            if (r.applies && r.tuneConstraint.empty())
              problems << tr("%1: %2.").arg(controllerLabel(c), QString::fromStdString(r.reason));
      }
    }
  }
  problems_->setText(problems.join(QLatin1Char('\n')));
  showCertificateLinks(isShown);
}

void MetricsPanel::showCertificateLinks(const std::function<bool(const ControllerResult&)>& isShown) {
  tuneConstraints_.clear();
  QStringList links;
  if (const LiveResult& result = *session_->currentResult(); !result.error) {
    for (const ControllerResult& c : result.study->controllers) {
      if (!c.ok() || !isShown(c)) continue;
      const std::string constraint = uncertifiedTuneConstraint(certificateRecords(c.controller, c.stability));
      if (constraint.empty()) continue;
      tuneConstraints_[c.spec.name] = constraint;
      links << tr("%1: no stability certificate holds. <a href=\"%2\">Tune under %3</a> (objective tracking), "
                  "to see what the certificate costs in tracking and precision.")
                   .arg(controllerLabel(c).toHtmlEscaped(), QString::fromStdString(c.spec.name).toHtmlEscaped(),
                        constraintSymbol(constraint).toHtmlEscaped());
    }
  }
  certify_->setText(links.join(QStringLiteral("<br>")));
  certify_->setVisible(!links.isEmpty());
}

void MetricsPanel::fitColumns(int first, int last) {
  QHeaderView* header = view_->horizontalHeader();
  const QFontMetrics fm = view_->fontMetrics();
  const int deltaWidth =
      std::max(fm.horizontalAdvance(QStringLiteral("▼0.055")), fm.horizontalAdvance(QStringLiteral("▼1.3e-5"))) + 12;
  for (int c = first; c <= last; ++c) {
    const bool delta = c > 0 && c % 2 == 0;
    const int wanted =
        delta ? deltaWidth
              : std::max(static_cast<QAbstractItemView*>(view_)->sizeHintForColumn(c), header->sectionSizeHint(c)) + 8;
    if (static_cast<std::size_t>(c) >= columnWidths_.size()) columnWidths_.resize(static_cast<std::size_t>(c) + 1, 0);
    int& width = columnWidths_[static_cast<std::size_t>(c)];
    width = std::max(width, wanted);
    header->resizeSection(c, width);
  }
  // As wide as its columns, up to a share of the screen: a design with many controllers scrolls
  // the table instead of pushing the window past the screen's edge.
  const int frame = 2 * view_->frameWidth();
  const int content = header->length() + frame;
  const int cap = static_cast<int>(kScreenShare * view_->screen()->availableGeometry().width());
  const int width = std::min(content, cap);
  if (width > view_->minimumWidth()) view_->setMinimumWidth(width);
  const bool scrolls = content > view_->minimumWidth();
  view_->setHorizontalScrollBarPolicy(scrolls ? Qt::ScrollBarAlwaysOn : Qt::ScrollBarAlwaysOff);
  const int scrollBar = scrolls ? view_->horizontalScrollBar()->sizeHint().height() : 0;
  const int headerHeight = std::max(header->height(), header->sizeHint().height());
  view_->setFixedHeight(headerHeight + view_->verticalHeader()->length() + frame + scrollBar);
}

}  // namespace resetlab::ui
