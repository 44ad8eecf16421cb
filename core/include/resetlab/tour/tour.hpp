// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file tour.hpp
/// The guided tour of reset control: steps that each set a design, name the figures and the
/// regions of them the text talks about, explain with one equation, and ask a "try it" question
/// whose answer is read from the live model. The text is data (resources/tour/tour.json, format
/// `resetlab.tour/1`, documented in resources/tour/README.md), so that a teacher can edit or
/// translate it; the window's tour and the handout (`resetlab report --tour`) read the same file.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "resetlab/design/design.hpp"
#include "resetlab/study/study.hpp"

namespace resetlab {

inline constexpr const char* kTourSchema = "resetlab.tour/1";

/// A number the tour reads from a study, for one controller: a metric of the table
/// (metric_table.hpp), which names it, gives its unit and reads it, or one of the tour's own
/// (α, and the responses at a frequency).
enum class TourQuantity {
  Gamma,                ///< γ of the reset element
  Alpha,                ///< α, the Reset PID's corner ratio
  Kp,                   ///< proportional gain
  CrossoverHz,          ///< first 0 dB crossing of L_DF
  PhaseMarginDeg,       ///< 180° + ∠L_DF(jω_c)
  PeakSensitivityDb,    ///< max |S_DF|
  BandwidthHz,          ///< first |T_DF| < −3 dB
  LowFrequencyGainDb,   ///< |C_DF| at the design's low probe
  HighFrequencyGainDb,  ///< |C_DF| at the design's high probe
  ControllerGainDb,     ///< |C_DF(j2πf)| at `atHz`
  ControllerPhaseDeg,   ///< ∠C_DF(j2πf) at `atHz`
  ResetPhaseDeg,        ///< ∠H₁ of the element R alone (a reset element or a HIGS) at `atHz` (the paper's Fig. 2)
  OpenLoopGainDb,       ///< |L_DF(j2πf)| at `atHz`
  TrackingRmsNm,        ///< RMS tracking error of the sampled loop
  NoiseRmsNm,           ///< RMS error under measurement noise
  NoiseMaxNm,           ///< max error under measurement noise
  ResetsPerPeriodMax,   ///< most resets in one period of the identification sweep
  BaseLinearStable,     ///< 1 if the base linear loop (γ = 1) is Hurwitz, else 0
  CircleCriterion,      ///< 1 if the circle criterion certifies a HIGS's loop, else 0
};

/// The key of a quantity in the tour file ("phase_margin_deg"), and whether it needs a frequency
/// (`at_hz`).
const char* toString(TourQuantity q);
bool needsFrequency(TourQuantity q);
/// The part of the pipeline that computes a quantity (its metric's; the tuning for the tour's own).
StudyPart partOf(TourQuantity q);
/// Throws InputError naming the known keys.
TourQuantity parseTourQuantity(const std::string& key);

/// One quantity of one controller, possibly at a frequency.
struct TourMeasure {
  TourQuantity quantity = TourQuantity::PhaseMarginDeg;
  std::string controller;  ///< a controller name of the step's design
  double atHz = 0.0;       ///< for the quantities that need it

  bool operator==(const TourMeasure&) const = default;
};

/// What a choice or a task claims about the live state.
struct TourCondition {
  enum class Kind {
    Above,      ///< measure > value
    Below,      ///< measure < value
    Less,       ///< measure of `controller` < the same measure of `other`
    Greater,    ///< measure of `controller` > the same measure of `other`
    Increased,  ///< the question's watched measure rose by more than its tolerance since the step began
    Decreased,  ///< … fell by more than its tolerance
    Unchanged,  ///< … moved by at most its tolerance
  };
  Kind kind = Kind::Above;
  TourMeasure measure;  ///< unused for Increased, Decreased, Unchanged (the question's `watch`)
  double value = 0.0;   ///< Above, Below
  std::string other;    ///< Less, Greater

  /// Increased, Decreased or Unchanged: a claim about the question's watched measure.
  bool isChange() const { return kind == Kind::Increased || kind == Kind::Decreased || kind == Kind::Unchanged; }
  bool operator==(const TourCondition&) const = default;
};

struct TourChoice {
  std::string text;
  TourCondition when;  ///< the choice is right when this holds on the live state

  bool operator==(const TourChoice&) const = default;
};

/// The "try it" question of a step.
struct TourQuestion {
  std::string prompt;
  /// What the student is asked to do before answering, checked on the live state (none: nothing).
  std::optional<TourCondition> task;
  std::string taskHint;  ///< said when the task is not done yet, e.g. "Move γ of Reset PID A below −0.3 first."
  /// The edit that does the task, for the handout's computed answer and the window's "Show me":
  /// the step's design with it applied (none: the question is about the step's design as it is).
  std::optional<Design> tried;
  std::string triedDescription;  ///< e.g. "Reset PID A: gamma = -0.5"
  std::optional<TourMeasure> watch;  ///< the measure Increased/Decreased/Unchanged compare
  double tolerance = 0.0;            ///< in the watched measure's unit
  std::vector<TourChoice> choices;   ///< at least two
};

/// A region of a figure the text talks about: a band of its horizontal axis (Hz or s).
struct TourHighlight {
  std::string figure;  ///< a figure's file stem: "open_loop_bode", "paper_fig02_gfore_phase", "reset_signal", …
  double from = 0.0;   ///< Hz or s, as the figure's horizontal axis
  double to = 0.0;
  std::string label;

  bool operator==(const TourHighlight&) const = default;
};

struct TourStep {
  std::string id;     ///< short identifier, unique in the tour
  std::string title;
  std::vector<std::string> paragraphs;  ///< the explanation; may hold <b>, <i>, <sub>, <sup>
  std::string equation;                 ///< the one equation that matters (plain text with Unicode)
  std::string equationNote;             ///< where it comes from, e.g. "the paper, eq. (3)"
  Design design;                        ///< the state the step sets
  std::vector<std::string> shown;       ///< the controllers drawn (empty: all)
  std::vector<std::string> figures;     ///< file stems of the figures the step shows, in order
  std::vector<TourHighlight> highlights;
  std::optional<TourQuestion> question;
  std::string learned;  ///< one sentence: what a student takes away from the step
};

struct Tour {
  std::string title;
  std::string introduction;
  std::vector<TourStep> steps;
};

/// The figure stems a tour may name: the window's plot grid and stage, the paper's figures, and
/// the tour's own "reset_signal" (a sine through the reset element beside its linear twin).
const std::vector<std::string>& tourFigureStems();

/// Parses a tour from its JSON text. `source` names it in messages. Every step's design is read
/// by the design-file reader (design_io.hpp; a design without controllers gets the paper's three);
/// every controller a step names must be in its design. Throws InputError naming the step, the
/// key and what was expected.
Tour parseTour(const std::string& text, const std::string& source = "tour");
/// Reads and parses a tour file. Throws InputError.
Tour loadTour(const std::filesystem::path& path);

/// The value of a measure on a study; NaN when the study does not have it (no identification, a
/// controller that could not be computed, no crossover).
double measureValue(const TourMeasure& m, const StudyResult& study);
/// "Phase margin of Reset PID A = 45.00°": a measure and its value for a student.
std::string describeMeasure(const TourMeasure& m, const StudyResult& study);

/// Whether a condition holds on the live study; `start` is the study when the step began (for
/// Increased, Decreased, Unchanged, with the question's watch and tolerance). False when a value
/// it needs is NaN.
bool holds(const TourCondition& c, const StudyResult& live, const StudyResult* start, const TourQuestion* question);

/// The verdict on a student's answer.
struct TourAnswer {
  bool taskDone = true;        ///< the question's task holds on the live state
  std::optional<std::size_t> right;  ///< the choice that holds (none: none or several do)
  bool correct = false;        ///< the student's choice is the one that holds
  std::string numbers;         ///< the measures behind it, before and now
  std::string explanation;     ///< the verdict in words, then the numbers
};
/// Checks `chosen` (an index into q.choices) against the live study.
TourAnswer checkAnswer(const TourQuestion& q, std::size_t chosen, const StudyResult& live, const StudyResult& start);

/// What a question's checks need of a study: the frequency analysis always; the time-domain runs
/// and the identification when a measure reads them; only the controllers it names.
StudyRequest tourQuestionRequest(const TourQuestion& q);
/// What a step's figures and question need: the figures' responses, the runs the time-domain
/// figures draw, the identification and harmonics the S plot draws, and the question's parts.
StudyRequest tourStudyRequest(const TourStep& step);

}  // namespace resetlab
