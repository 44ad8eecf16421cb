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
#include "window/main_window.hpp"
#include "window/parameter_panel.hpp"

namespace resetlab::ui {

TourPanel::TourPanel(MainWindow* window, QWidget* parent)
    : QWidget(parent),
      window_(window),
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
  connect(window_, &MainWindow::resultShown, this, [this] {
    if (running_) redrawFigures();
  });
}

TourPanel::~TourPanel() { joinWorker(); }

bool TourPanel::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::Close && running_) end();
  return QWidget::eventFilter(watched, event);
}

void TourPanel::joinWorker() {
  if (cancel_) cancel_->store(true);
  if (worker_.joinable()) worker_.join();
}

void TourPanel::start(Tour tour) {
  if (tour.steps.empty()) return;
  if (running_) end();
  tour_ = std::move(tour);
  undoIndex_ = window_->document()->undoStack()->index();
  userShown_ = window_->parameterPanel()->shownControllers();
  userIdentification_ = window_->identificationEnabled();
  running_ = true;
  showStep(0);
}

void TourPanel::end() {
  if (!running_) return;
  joinWorker();
  running_ = false;
  window_->setTourHighlights({});
  window_->document()->undoStack()->setIndex(undoIndex_);
  window_->parameterPanel()->setShownControllers(userShown_);
  if (window_->identificationEnabled() != userIdentification_) window_->setIdentificationEnabled(userIdentification_);
  for (QCustomPlot* p : plots_) p->deleteLater();
  plots_.clear();
  Q_EMIT ended();
}

void TourPanel::showStep(std::size_t index) {
  if (!running_ || index >= tour_.steps.size()) return;
  joinWorker();
  index_ = index;
  ++stepSerial_;
  const TourStep& step = tour_.steps[index];
  window_->document()->replace(step.design, tr("Tour step %1: %2").arg(index + 1).arg(QString::fromStdString(step.title)));
  // The sweep feeds the S plot's resets per period: on while the tour runs.
  if (!window_->identificationEnabled()) window_->setIdentificationEnabled(true);
  std::vector<std::string> shown = step.shown;
  if (shown.empty())
    for (const ControllerSpec& c : step.design.controllers) shown.push_back(c.name);
  window_->parameterPanel()->setShownControllers(shown);
  window_->setTourHighlights(step.highlights, step.figures);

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
  window_->document()->replace(*step.question->tried,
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
  runQuestionStudy(window_->document()->design(), false);
}

void TourPanel::runQuestionStudy(const Design& design, bool isStart) {
  joinWorker();
  const TourQuestion& q = *tour_.steps[index_].question;
  cancel_ = std::make_shared<CancelFlag>(false);
  checking_ = true;
  StudyRequest request = tourQuestionRequest(q);
  const quint64 serial = stepSerial_;
  worker_ = std::thread([this, design, request, serial, isStart, cancel = cancel_]() mutable {
    request.cancel = cancel.get();
    std::shared_ptr<const StudyResult> study;
    QString error;
    try {
      study = runStudy(design, request);
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    QMetaObject::invokeMethod(this, [this, study, error, serial, isStart] {
      checking_ = false;
      if (serial != stepSerial_ || !running_) return;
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
    }, Qt::QueuedConnection);
  });
}

void TourPanel::redrawFigures() {
  if (!running_) return;
  FigureData figures = window_->figureData();
  figures.compact = true;
  figures.highlights = tour_.steps[index_].highlights;
  for (QCustomPlot* p : plots_) {
    buildTourFigure(p->objectName().toStdString(), *p, figures);
    p->replot();
  }
}

}  // namespace resetlab::ui
