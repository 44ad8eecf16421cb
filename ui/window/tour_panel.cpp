// SPDX-License-Identifier: GPL-3.0-or-later
#include "window/tour_panel.hpp"

#include <QButtonGroup>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QTextBrowser>
#include <QUndoStack>
#include <QVBoxLayout>

#include "figures/tour_figures.hpp"
#include "report/tour_text.hpp"
#include "window/document.hpp"
#include "window/session.hpp"

namespace resetlab::ui {

TourPanel::TourPanel(Session* session, QWidget* parent)
    : QWidget(parent),
      session_(session),
      progress_(new QLabel(this)),
      title_(new QLabel(this)),
      text_(new QTextBrowser(this)),
      plotLayout_(new QVBoxLayout),
      prompt_(new QLabel(this)),
      choiceLayout_(new QVBoxLayout),
      choices_(new QButtonGroup(this)),
      showMe_(new QPushButton(tr("Show me"), this)),
      check_(new QPushButton(tr("Check"), this)),
      feedback_(new QLabel(this)),
      back_(new QPushButton(tr("◀ Back"), this)),
      next_(new QPushButton(tr("Next ▶"), this)) {
  setObjectName(QStringLiteral("tourPanel"));
  auto* layout = new QVBoxLayout(this);
  progress_->setObjectName(QStringLiteral("tourProgress"));
  layout->addWidget(progress_);
  QFont bold = title_->font();
  bold.setBold(true);
  bold.setPointSizeF(bold.pointSizeF() * 1.15);
  title_->setFont(bold);
  title_->setWordWrap(true);
  layout->addWidget(title_);
  text_->setOpenExternalLinks(false);
  text_->setMinimumHeight(180);
  layout->addWidget(text_, 2);
  layout->addLayout(plotLayout_, 2);
  prompt_->setWordWrap(true);
  QFont italic = prompt_->font();
  italic.setBold(true);
  prompt_->setFont(italic);
  layout->addWidget(prompt_);
  layout->addLayout(choiceLayout_);
  auto* actions = new QHBoxLayout;
  showMe_->setToolTip(tr("Make the edit the question asks for (one undo step)"));
  check_->setToolTip(tr("Check the chosen answer on the live design"));
  actions->addWidget(showMe_);
  actions->addWidget(check_);
  actions->addStretch(1);
  layout->addLayout(actions);
  feedback_->setWordWrap(true);
  feedback_->setObjectName(QStringLiteral("tourFeedback"));
  feedback_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(feedback_);
  auto* navigation = new QHBoxLayout;
  auto* endTour = new QPushButton(tr("End tour"), this);
  endTour->setToolTip(tr("Undo the tour's edits and return to your design"));
  navigation->addWidget(back_);
  navigation->addWidget(next_);
  navigation->addStretch(1);
  navigation->addWidget(endTour);
  layout->addLayout(navigation);

  connect(back_, &QPushButton::clicked, this, &TourPanel::back);
  connect(next_, &QPushButton::clicked, this, &TourPanel::next);
  connect(endTour, &QPushButton::clicked, this, &TourPanel::end);
  connect(showMe_, &QPushButton::clicked, this, &TourPanel::showMe);
  connect(check_, &QPushButton::clicked, this, &TourPanel::check);
  connect(choices_, &QButtonGroup::idClicked, this, [this](int id) { chosen_ = static_cast<std::size_t>(id); });
  connect(session_, &Session::resultShown, this, [this] {
    if (running_) redrawFigures();
  });
}

TourPanel::~TourPanel() { question_.discard(); }

bool TourPanel::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::Close && running_) end();
  return QWidget::eventFilter(watched, event);
}

void TourPanel::start(Tour tour) {
  if (tour.steps.empty()) return;
  if (running_) end();
  tour_ = std::move(tour);
  undoIndex_ = session_->document()->undoStack()->index();
  userShown_ = session_->shownControllers();
  userIdentification_ = session_->identificationEnabled();
  running_ = true;
  showStep(0);
}

void TourPanel::end() {
  if (!running_) return;
  question_.discard();
  running_ = false;
  session_->setTourHighlights({});
  session_->document()->undoStack()->setIndex(undoIndex_);
  session_->setShownControllers(userShown_);
  if (session_->identificationEnabled() != userIdentification_) session_->setIdentificationEnabled(userIdentification_);
  for (QCustomPlot* p : plots_) p->deleteLater();
  plots_.clear();
  Q_EMIT ended();
}

void TourPanel::showStep(std::size_t index) {
  if (!running_ || index >= tour_.steps.size()) return;
  question_.discard();  // the earlier step's question study
  index_ = index;
  const TourStep& step = tour_.steps[index];
  session_->document()->replace(step.design, tr("Tour step %1: %2").arg(index + 1).arg(QString::fromStdString(step.title)));
  // The sweep feeds the S plot's resets per period: on while the tour runs.
  if (!session_->identificationEnabled()) session_->setIdentificationEnabled(true);
  std::vector<std::string> shown = step.shown;
  if (shown.empty())
    for (const ControllerSpec& c : step.design.controllers) shown.push_back(c.name);
  session_->setShownControllers(shown);
  session_->setTourHighlights(step.highlights, step.figures);

  progress_->setText(tr("Step %1 of %2 · %3").arg(index + 1).arg(tour_.steps.size()).arg(QString::fromStdString(tour_.title)));
  title_->setText(QString::fromStdString(step.title));
  text_->setHtml(tourStepHtml(step));
  for (QCustomPlot* p : plots_) p->deleteLater();
  plots_.clear();
  for (const std::string& stem : step.figures) {
    if (isPlotGridFigure(stem)) continue;
    auto* plot = new QCustomPlot(this);
    plot->setObjectName(QString::fromStdString(stem));
    plot->setMinimumHeight(200);
    plotLayout_->addWidget(plot);
    plots_.push_back(plot);
  }
  for (QAbstractButton* b : choices_->buttons()) {
    choices_->removeButton(b);
    b->deleteLater();
  }
  chosen_.reset();
  answer_.reset();
  start_.reset();
  checkWhenStarted_ = false;
  feedback_->clear();
  const bool hasQuestion = step.question.has_value();
  prompt_->setVisible(hasQuestion);
  check_->setVisible(hasQuestion);
  showMe_->setVisible(hasQuestion && step.question->tried);
  if (hasQuestion) {
    prompt_->setText(tr("Try it: %1").arg(QString::fromStdString(step.question->prompt)));
    for (std::size_t i = 0; i < step.question->choices.size(); ++i) {
      auto* b = new QRadioButton(QString::fromStdString(step.question->choices[i].text), this);
      choiceLayout_->addWidget(b);
      choices_->addButton(b, static_cast<int>(i));
    }
    runQuestionStudy(step.design, true);
  }
  back_->setEnabled(index > 0);
  next_->setText(index + 1 < tour_.steps.size() ? tr("Next ▶") : tr("Finish"));
  redrawFigures();
  Q_EMIT stepShown(index);
}

void TourPanel::next() {
  if (index_ + 1 < tour_.steps.size()) showStep(index_ + 1);
  else end();
}

void TourPanel::back() {
  if (index_ > 0) showStep(index_ - 1);
}

void TourPanel::showMe() {
  if (!running_) return;
  const TourStep& step = tour_.steps[index_];
  if (!step.question || !step.question->tried) return;
  session_->document()->replace(*step.question->tried,
                               tr("Tour: %1").arg(QString::fromStdString(step.question->triedDescription)));
  feedback_->setText(tr("Done: %1. Now choose an answer and check it.").arg(QString::fromStdString(step.question->triedDescription)));
}

void TourPanel::choose(std::size_t choice) {
  if (QAbstractButton* b = choices_->button(static_cast<int>(choice))) b->setChecked(true);
  chosen_ = choice;
  check();
}

void TourPanel::check() {
  if (!running_ || !tour_.steps[index_].question) return;
  if (!chosen_) {
    feedback_->setText(tr("Choose an answer first."));
    return;
  }
  answer_.reset();
  if (!start_) {  // the step's own study is still being computed: check when it arrives
    checkWhenStarted_ = true;
    feedback_->setText(tr("Checking on the live model…"));
    return;
  }
  feedback_->setText(tr("Checking on the live model…"));
  runQuestionStudy(session_->document()->design(), false);
}

namespace {

// A question study as the job delivers it: the study, or why there is none.
struct QuestionStudy {
  std::shared_ptr<const StudyResult> study;
  QString error;
};

}  // namespace

void TourPanel::runQuestionStudy(const Design& design, bool isStart) {
  StudyRequest request = tourQuestionRequest(*tour_.steps[index_].question);
  // Superseding the lane's earlier job: a question study of an earlier step, or an earlier check,
  // never arrives.
  question_ = session_->jobs()->start(
      JobLane::TourQuestion, this,
      [design, request](JobContext& job) mutable {
        auto out = std::make_shared<QuestionStudy>();
        request.cancel = job.cancelFlag();
        try {
          out->study = runStudy(design, request);
        } catch (const std::exception& e) {
          out->error = QString::fromStdString(e.what());
        }
        return std::shared_ptr<const QuestionStudy>(std::move(out));
      },
      [this, isStart](const std::shared_ptr<const QuestionStudy>& r) {
        if (r) onQuestionStudy(r->study, r->error, isStart);
      });
}

void TourPanel::onQuestionStudy(const std::shared_ptr<const StudyResult>& study, const QString& error, bool isStart) {
  if (!running_) return;
  if (!study || study->cancelled) {
    feedback_->setText(tr("The live model cannot be computed: %1").arg(error));
    return;
  }
  if (isStart) {
    start_ = study;
    if (checkWhenStarted_) {
      checkWhenStarted_ = false;
      check();
    }
    return;
  }
  const TourQuestion& question = *tour_.steps[index_].question;
  answer_ = checkAnswer(question, *chosen_, *study, *start_);
  const QString text = QString::fromStdString(answer_->explanation);
  feedback_->setText(answer_->correct ? QStringLiteral("✔ ") + text : QStringLiteral("✘ ") + text);
  Q_EMIT checked();
}

void TourPanel::redrawFigures() {
  if (!running_) return;
  FigureData figures = session_->figureData();
  figures.compact = true;
  figures.highlights = tour_.steps[index_].highlights;
  for (QCustomPlot* p : plots_) {
    buildTourFigure(p->objectName().toStdString(), *p, figures);
    p->replot();
  }
}

}  // namespace resetlab::ui
