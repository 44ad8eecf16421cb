// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/tour_handout.hpp"

#include <QApplication>

#include "figures/tour_figures.hpp"
#include "report/report_html.hpp"
#include "report/report_pages.hpp"
#include "report/tour_text.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/base/parallel.hpp"

namespace resetlab::ui {

using html::esc;

namespace {

FigureData figureDataOf(const StudyResult& study, const TourStep& step) {
  FigureData d;
  d.study = &study;
  d.identified = identifiedPoints(study);
  d.shown = step.shown;
  d.highlights = step.highlights;
  return d;
}

QString questionHtml(const TourQuestion& q) {
  QString s = QStringLiteral("<p><b>Try it.</b> %1</p>").arg(tourRichText(q.prompt));
  if (q.tried)
    s += QStringLiteral("<p style=\"color:#555\">In the window: %1 (or press Show me).</p>").arg(esc(q.triedDescription));
  s += QStringLiteral("<table cellspacing=\"2\">");
  for (std::size_t i = 0; i < q.choices.size(); ++i)
    s += QStringLiteral("<tr><td>☐ %1)</td><td>%2</td></tr>").arg(QChar(u'a' + static_cast<char16_t>(i))).arg(tourRichText(q.choices[i].text));
  return s + QStringLiteral("</table>");
}

// The answer the live model gives: the choice that holds after the question's edit (or on the
// step's design), with the numbers.
QString answerHtml(std::size_t index, const TourStep& step, const StudyResult& start, const StudyResult* tried) {
  const TourQuestion& q = *step.question;
  const StudyResult& live = tried ? *tried : start;
  // Any choice serves to ask: the verdict names the one that holds.
  const TourAnswer a = checkAnswer(q, 0, live, start);
  QString body;
  if (!a.taskDone) body = QStringLiteral("The question's edit does not do its task: %1").arg(esc(a.explanation));
  else if (!a.right) body = esc(a.explanation);
  else
    body = QStringLiteral("%1) %2. %3")
               .arg(QChar(u'a' + static_cast<char16_t>(*a.right)))
               .arg(tourRichText(q.choices[*a.right].text), esc(a.numbers));
  return QStringLiteral("<p><b>Step %1, %2.</b> %3</p>").arg(index + 1).arg(esc(step.title), body);
}

}  // namespace

TourStudies computeTourStudies(const Tour& tour) {
  TourStudies s;
  s.step.resize(tour.steps.size());
  s.tried.resize(tour.steps.size());
  // The steps one after the other, each study parallel inside (parallelFor shares the cores).
  for (std::size_t i = 0; i < tour.steps.size(); ++i) {
    const TourStep& step = tour.steps[i];
    const StudyRequest request = tourStudyRequest(step);
    s.step[i] = runStudy(step.design, request);
    if (step.question && step.question->tried) s.tried[i] = runStudy(*step.question->tried, tourQuestionRequest(*step.question));
  }
  return s;
}

std::vector<ReportBlock> tourHandoutBlocks(const Tour& tour, const TourStudies& studies) {
  std::vector<ReportBlock> out;
  out.push_back(html::heading(QString::fromStdString(tour.title), 0));
  out.push_back(html::paragraph(QStringLiteral("<p>%1</p><p style=\"color:#555\">Every figure of this handout is computed by "
                                               "ResetLab %2 from the step's design; in the window, Help → Tour of reset "
                                               "control runs the same steps on the live model.</p>")
                                    .arg(tourRichText(tour.introduction), QStringLiteral(RESETLAB_VERSION))));
  for (std::size_t i = 0; i < tour.steps.size(); ++i) {
    const TourStep& step = tour.steps[i];
    const StudyResult& study = *studies.step[i];
    if (i > 0) out.push_back(html::pageBreak());
    ReportBlock h = html::heading(QStringLiteral("Step %1. %2").arg(i + 1).arg(QString::fromStdString(step.title)), 1);
    h.keepWithNext = true;
    out.push_back(std::move(h));
    out.push_back(html::paragraph(tourStepHtml(step)));
    const FigureData data = figureDataOf(study, step);
    for (std::size_t k = 0; k < step.figures.size(); ++k) {
      const std::string stem = step.figures[k];
      ReportBlock b;
      b.kind = ReportBlock::Kind::Figure;
      b.aspect = stem == "tracking" || stem == "noise" || stem == "reset_signal" ? 0.5 : 0.6;
      b.widthFraction = step.figures.size() > 1 ? 0.66 : 0.86;  // a step and its question on one page
      b.build = [data, stem](QCustomPlot& plot) { buildTourFigure(stem, plot, data); };
      b.fileStem = QStringLiteral("tour_%1_%2").arg(QString::fromStdString(step.id), QString::fromStdString(stem));
      QString highlighted;
      for (const TourHighlight& hl : step.highlights)
        if (hl.figure == stem && !hl.label.empty()) highlighted += QStringLiteral(" Shaded: %1.").arg(esc(hl.label));
      b.html = html::caption(QStringLiteral("Figure %1.%2").arg(i + 1).arg(k + 1), tourFigureTitle(stem, data),
                             QStringLiteral("Computed for this step's design (%1).%2")
                                 .arg(esc(study.design.name), highlighted));
      out.push_back(std::move(b));
    }
    if (step.question) out.push_back(html::paragraph(questionHtml(*step.question)));
  }
  out.push_back(html::pageBreak());
  out.push_back(html::heading(QStringLiteral("Answers, as the model computes them"), 1));
  QString answers;
  for (std::size_t i = 0; i < tour.steps.size(); ++i)
    if (tour.steps[i].question) answers += answerHtml(i, tour.steps[i], *studies.step[i], studies.tried[i].get());
  out.push_back(html::paragraph(answers));
  QString learned = QStringLiteral("<ol>");
  for (const TourStep& step : tour.steps) learned += QStringLiteral("<li>%1</li>").arg(tourRichText(step.learned));
  out.push_back(html::heading(QStringLiteral("What the tour teaches"), 2));
  out.push_back(html::paragraph(learned + QStringLiteral("</ol>")));
  return out;
}

ReportResult writeTourHandout(const Tour& tour, const std::filesystem::path& out) {
  if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
    throw std::logic_error("writeTourHandout needs a QApplication (QCustomPlot is a widget)");
  if (out.extension() != ".pdf") throw InputError("the tour handout is a PDF: " + out.string() + " does not end in .pdf");
  std::error_code ec;
  const std::filesystem::path parent = out.has_parent_path() ? out.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(parent, ec))
    throw InputError("cannot write " + out.string() + ": the folder " + parent.string() + " does not exist");
  const TourStudies studies = computeTourStudies(tour);
  const std::vector<ReportBlock> blocks = tourHandoutBlocks(tour, studies);
  ReportResult result;
  for (const ReportBlock& b : blocks)
    if (b.kind == ReportBlock::Kind::Figure) ++result.figures;
  for (const auto& s : studies.step)
    for (const ControllerResult& c : s->controllers)
      if (!c.ok()) {
        result.allControllersComputed = false;
        result.warnings.push_back(s->design.name + ": " + c.spec.name + ": " + *c.error);
      }
  QCustomPlot plot;
  plot.setAntialiasedElements(QCP::aeAll);
  plot.resize(800, 600);
  result.pages = writeBlocksPdf(blocks, QString::fromStdString(tour.title),
                                QStringLiteral("ResetLab %1 · %2").arg(QStringLiteral(RESETLAB_VERSION), QString::fromStdString(tour.title).left(70)),
                                out, plot);
  result.files.push_back(out);
  return result;
}

}  // namespace resetlab::ui
