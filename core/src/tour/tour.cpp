// SPDX-License-Identifier: GPL-3.0-or-later
// Reading a `resetlab.tour/1` file: its steps, their designs (through the design-file reader),
// figures, highlights and questions, every key checked and every error naming the step and key.
#include "resetlab/tour/tour.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "base/json_object_reader.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/structures/structure_registry.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/base/text_file.hpp"

namespace resetlab {

using detail::json;
using detail::ObjectReader;
using detail::typeName;

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw InputError(source + ": " + key + ": " + what);
}

const ControllerSpec& requireController(const Design& d, const std::string& name, const std::string& source,
                                        const std::string& key) {
  const ControllerSpec* c = d.find(name);
  if (!c) {
    std::string names;
    for (const ControllerSpec& s : d.controllers) names += (names.empty() ? "" : ", ") + s.name;
    fail(source, key, "no controller named \"" + name + "\" in the step's design (it has " + names + ")");
  }
  return *c;
}

std::vector<std::string> stringList(ObjectReader& r, const std::string& k) {
  std::vector<std::string> out;
  if (!r.has(k)) return out;
  const json& list = r.raw(k);
  if (!list.is_array()) r.error(r.key(k), "an array of strings", typeName(list));
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!list[i].is_string()) r.error(r.key(k) + "[" + std::to_string(i) + "]", "a string", typeName(list[i]));
    out.push_back(list[i].get<std::string>());
  }
  return out;
}

TourMeasure readMeasure(ObjectReader& r, const Design& d) {
  TourMeasure m;
  try {
    m.quantity = parseTourQuantity(r.requiredString("quantity"));
  } catch (const InputError& e) {
    fail(r.source(), r.key("quantity"), e.what());
  }
  m.controller = r.requiredString("controller");
  const ControllerSpec& c = requireController(d, m.controller, r.source(), r.key("controller"));
  if (needsFrequency(m.quantity)) {
    if (!r.has("at_hz")) r.error(r.key("at_hz"), std::string("a frequency in Hz for ") + toString(m.quantity), "nothing");
    m.atHz = r.number("at_hz", 0.0);
    if (!(m.atHz > 0.0) || !std::isfinite(m.atHz) || m.atHz >= d.samplingHz / 2.0)
      r.error(r.key("at_hz"), "a frequency > 0 and below the Nyquist frequency", formatNumber(m.atHz));
  } else if (r.has("at_hz")) {
    r.error(r.key("at_hz"), std::string("absent: ") + toString(m.quantity) + " does not depend on a frequency", "a number");
  }
  const Structure& structure = structureOf(c);
  const bool reset = structure.info().hasResetElement;
  if ((m.quantity == TourQuantity::Gamma || m.quantity == TourQuantity::ResetPhaseDeg ||
       m.quantity == TourQuantity::ResetsPerPeriodMax) && !reset)
    r.error(r.key("controller"), std::string("a controller with a reset element for ") + toString(m.quantity),
            "the linear \"" + m.controller + "\"");
  if (m.quantity == TourQuantity::Alpha && !structure.parameter("alpha"))
    r.error(r.key("controller"), "a controller whose structure has an α (a Reset PID) for alpha", "\"" + m.controller + "\"");
  return m;
}

TourCondition readCondition(ObjectReader& r, const Design& d) {
  TourCondition c;
  if (r.has("change")) {
    const std::string kind = r.choice("change", "", {"increased", "decreased", "unchanged"});
    c.kind = kind == "increased" ? TourCondition::Kind::Increased
             : kind == "decreased" ? TourCondition::Kind::Decreased
                                   : TourCondition::Kind::Unchanged;
    r.finish();
    return c;
  }
  const int forms = static_cast<int>(r.has("above")) + static_cast<int>(r.has("below")) +
                    static_cast<int>(r.has("less_than")) + static_cast<int>(r.has("greater_than"));
  if (forms != 1)
    r.error(r.key("above"), "exactly one of above, below, less_than, greater_than (or change)",
            std::to_string(forms) + " of them");
  c.measure = readMeasure(r, d);
  if (r.has("above") || r.has("below")) {
    c.kind = r.has("above") ? TourCondition::Kind::Above : TourCondition::Kind::Below;
    const std::string k = r.has("above") ? "above" : "below";
    if (!r.raw(k).is_number()) r.error(r.key(k), "a number", typeName(r.raw(k)));
    c.value = r.number(k, 0.0);
    if (!std::isfinite(c.value)) r.error(r.key(k), "a finite number", formatNumber(c.value));
  } else {
    c.kind = r.has("less_than") ? TourCondition::Kind::Less : TourCondition::Kind::Greater;
    const std::string k = r.has("less_than") ? "less_than" : "greater_than";
    c.other = r.requiredString(k);
    requireController(d, c.other, r.source(), r.key(k));
    if (c.other == c.measure.controller) r.error(r.key(k), "another controller than " + c.other, "the same one");
  }
  r.finish();
  return c;
}

// The step's design with the `try` edit: the design file's keys of one controller set anew, and
// the result read again by the design-file reader (so that its checks hold for it too).
Design applyTry(ObjectReader& r, const Design& d, std::string& description) {
  const std::string name = r.requiredString("controller");
  requireController(d, name, r.source(), r.key("controller"));
  if (!r.has("set")) r.error(r.key("set"), "an object of design-file keys and values", "nothing");
  const json& set = r.raw("set");
  if (!set.is_object() || set.empty()) r.error(r.key("set"), "a non-empty object of design-file keys and values", typeName(set));
  r.finish();
  json design = json::parse(serializeDesign(d));
  for (json& c : design.at("controllers")) {
    if (c.at("name") != name) continue;
    for (auto it = set.begin(); it != set.end(); ++it) {
      c[it.key()] = it.value();
      description += (description.empty() ? "" : ", ") + it.key() + " = " + it.value().dump();
    }
  }
  description = d.find(name)->labelOrName() + ": " + description;
  return parseDesign(design.dump(), r.source() + ": " + r.key("set"));
}

TourQuestion readQuestion(ObjectReader& r, const Design& d) {
  TourQuestion q;
  q.prompt = r.requiredString("prompt");
  if (r.has("task")) {
    ObjectReader t = r.child("task");
    q.task = readCondition(t, d);
    if (q.task->isChange())
      r.error(r.key("task"), "a condition on a measure (above, below, less_than, greater_than)", "a change");
    q.taskHint = r.requiredString("task_hint");
  } else if (r.has("task_hint")) {
    r.error(r.key("task_hint"), "absent without a task", "a hint");
  }
  if (r.has("try")) {
    ObjectReader t = r.child("try");
    q.tried = applyTry(t, d, q.triedDescription);
  }
  if (r.has("watch")) {
    ObjectReader w = r.child("watch");
    q.watch = readMeasure(w, d);
    w.finish();
  }
  q.tolerance = r.number("tolerance", 0.0);
  if (!(q.tolerance >= 0.0) || !std::isfinite(q.tolerance)) r.error(r.key("tolerance"), "a number >= 0", formatNumber(q.tolerance));
  const json& list = r.has("choices") ? r.raw("choices") : json();
  if (!list.is_array() || list.size() < 2) r.error(r.key("choices"), "an array of at least two choices", list.is_array() ? std::to_string(list.size()) : typeName(list));
  for (std::size_t i = 0; i < list.size(); ++i) {
    ObjectReader c(list[i], r.key("choices") + "[" + std::to_string(i) + "]", r.source(), kTourSchema);
    TourChoice choice;
    choice.text = c.requiredString("text");
    if (!c.has("when")) c.error(c.key("when"), "the condition under which this choice is right", "nothing");
    ObjectReader w = c.child("when");
    choice.when = readCondition(w, d);
    if (choice.when.isChange() && !q.watch) c.error(c.key("when"), "a condition on a measure, or a question with a watch", "a change");
    c.finish();
    q.choices.push_back(std::move(choice));
  }
  r.finish();
  return q;
}

TourStep readStep(ObjectReader& r, std::set<std::string>& ids) {
  TourStep s;
  s.id = r.requiredString("id");
  if (s.id.empty() || !ids.insert(s.id).second) r.error(r.key("id"), "a non-empty id unique in the tour", "\"" + s.id + "\"");
  s.title = r.requiredString("title");
  s.paragraphs = stringList(r, "text");
  if (s.paragraphs.empty()) r.error(r.key("text"), "an array of at least one paragraph", "none");
  s.equation = r.requiredString("equation");
  s.equationNote = r.string("equation_note", "");
  s.learned = r.requiredString("learned");
  if (r.has("design")) {
    json design = r.raw("design");
    if (!design.is_object()) r.error(r.key("design"), "a design object (resetlab.design/1 keys)", typeName(design));
    if (!design.contains("schema")) design["schema"] = kDesignSchema;
    if (!design.contains("name")) design["name"] = s.title;
    s.design = parseDesign(design.dump(), r.source() + ": " + r.key("design"));
  } else {
    s.design = paperDesign();
    s.design.name = s.title;
  }
  s.shown = stringList(r, "show");
  for (std::size_t i = 0; i < s.shown.size(); ++i)
    requireController(s.design, s.shown[i], r.source(), r.key("show") + "[" + std::to_string(i) + "]");
  s.figures = stringList(r, "figures");
  const std::vector<std::string>& stems = tourFigureStems();
  for (std::size_t i = 0; i < s.figures.size(); ++i) {
    if (std::find(stems.begin(), stems.end(), s.figures[i]) != stems.end()) continue;
    std::string known;
    for (const std::string& k : stems) known += (known.empty() ? "" : ", ") + k;
    r.error(r.key("figures") + "[" + std::to_string(i) + "]", "one of " + known, "\"" + s.figures[i] + "\"");
  }
  if (s.figures.empty()) r.error(r.key("figures"), "an array of at least one figure", "none");
  if (r.has("highlights")) {
    const json& list = r.raw("highlights");
    if (!list.is_array()) r.error(r.key("highlights"), "an array of highlights", typeName(list));
    for (std::size_t i = 0; i < list.size(); ++i) {
      ObjectReader h(list[i], r.key("highlights") + "[" + std::to_string(i) + "]", r.source(), kTourSchema);
      TourHighlight hl;
      hl.figure = h.requiredString("figure");
      if (std::find(s.figures.begin(), s.figures.end(), hl.figure) == s.figures.end())
        h.error(h.key("figure"), "one of the step's figures", "\"" + hl.figure + "\"");
      if (!h.has("from") || !h.has("to")) h.error(h.key("from"), "from and to (Hz or s, as the figure's axis)", "not both");
      hl.from = h.number("from", 0.0);
      hl.to = h.number("to", 0.0);
      if (!(hl.from < hl.to) || !std::isfinite(hl.from) || !std::isfinite(hl.to))
        h.error(h.key("to"), "a finite number above from (" + formatNumber(hl.from) + ")", formatNumber(hl.to));
      hl.label = h.string("label", "");
      h.finish();
      s.highlights.push_back(std::move(hl));
    }
  }
  if (r.has("question")) {
    ObjectReader q = r.child("question");
    s.question = readQuestion(q, s.design);
  }
  r.finish();
  return s;
}

}  // namespace

const std::vector<std::string>& tourFigureStems() {
  static const std::vector<std::string> stems = {
      "open_loop_bode", "sensitivity", "tracking", "noise", "reset_element_df", "stage", "reset_signal",
      "paper_fig02_gfore_phase", "paper_fig03_gfore_vs_lag", "paper_fig05a_tamed_differentiator",
      "paper_fig06b_reset_lead_vs_lead", "paper_fig07a_reset_a_vs_pid", "paper_fig07b_reset_b_vs_pid"};
  return stems;
}

Tour parseTour(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(source + ": not valid JSON (" + e.what() + ")");
  }
  ObjectReader root(j, "", source, kTourSchema);
  const std::string schema = root.string("schema", "");
  if (schema != kTourSchema)
    root.error("schema", std::string("\"") + kTourSchema + "\"", schema.empty() ? "nothing" : "\"" + schema + "\"");
  Tour t;
  t.title = root.requiredString("title");
  t.introduction = root.string("introduction", "");
  if (!root.has("steps") || !root.raw("steps").is_array() || root.raw("steps").empty())
    root.error("steps", "an array of at least one step", root.has("steps") ? typeName(root.raw("steps")) : "nothing");
  const json& steps = root.raw("steps");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    ObjectReader s(steps[i], "steps[" + std::to_string(i) + "]", source, kTourSchema);
    t.steps.push_back(readStep(s, ids));
  }
  root.finish();
  return t;
}

Tour loadTour(const std::filesystem::path& file) {
  return parseTour(readTextFile(file, "tour file"), file.string());
}

namespace {

std::vector<const TourMeasure*> measuresOf(const TourQuestion& q) {
  std::vector<const TourMeasure*> out;
  if (q.watch) out.push_back(&*q.watch);
  if (q.task) out.push_back(&q.task->measure);
  for (const TourChoice& c : q.choices)
    if (!c.when.measure.controller.empty()) out.push_back(&c.when.measure);
  return out;
}

bool readsPart(const TourQuestion& q, StudyPart part) {
  const std::vector<const TourMeasure*> measures = measuresOf(q);
  return std::any_of(measures.begin(), measures.end(),
                     [part](const TourMeasure* m) { return partOf(m->quantity) == part; });
}

}  // namespace

StudyRequest tourQuestionRequest(const TourQuestion& q) {
  StudyRequest r;
  r.timeDomain = readsPart(q, StudyPart::TimeDomain);
  r.identification = readsPart(q, StudyPart::Identification);
  for (const TourMeasure* m : measuresOf(q)) {
    if (std::find(r.only.begin(), r.only.end(), m->controller) == r.only.end()) r.only.push_back(m->controller);
  }
  for (const TourChoice& c : q.choices)
    if (!c.when.other.empty() && std::find(r.only.begin(), r.only.end(), c.when.other) == r.only.end())
      r.only.push_back(c.when.other);
  return r;
}

StudyRequest tourStudyRequest(const TourStep& step) {
  StudyRequest r = step.question ? tourQuestionRequest(*step.question) : StudyRequest{};
  // The controllers shown (all when none is named), and those the question reads.
  const std::vector<std::string> asked = std::move(r.only);
  r.only = step.shown;
  if (!r.only.empty())
    for (const std::string& name : asked)
      if (std::find(r.only.begin(), r.only.end(), name) == r.only.end()) r.only.push_back(name);
  r.responses = true;
  const auto shows = [&step](std::initializer_list<const char*> stems) {
    return std::any_of(stems.begin(), stems.end(), [&step](const char* stem) {
      return std::find(step.figures.begin(), step.figures.end(), stem) != step.figures.end();
    });
  };
  r.timeDomain = r.timeDomain || shows({"tracking", "noise"});
  r.identification = r.identification || shows({"sensitivity"});
  r.harmonics = shows({"sensitivity"});
  return r;
}

}  // namespace resetlab
