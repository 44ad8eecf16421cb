// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file tour_handout.hpp
/// The tour as a PDF handout (`resetlab report --tour`): one section per step with its text and
/// equation (the same text as the window's tour, tour_text.hpp), its figures drawn from the step's
/// design through the study pipeline with the step's highlights, and its question with the choices;
/// an answer key at the end gives each answer as the live model computes it, with the numbers.
#include <filesystem>
#include <memory>
#include <vector>

#include "report/report_types.hpp"
#include "resetlab/tour/tour.hpp"

namespace resetlab::ui {

/// The studies a handout draws from: for each step its design's, and its question's edit's.
struct TourStudies {
  std::vector<std::shared_ptr<const StudyResult>> step;   ///< one per step
  std::vector<std::shared_ptr<const StudyResult>> tried;  ///< one per step; null without a `try`
};
/// Runs every step's study (tourStudyRequest) and, for a question with a `try`, the study of the
/// edited design.
TourStudies computeTourStudies(const Tour& tour);

/// The handout's blocks. `studies` must outlive them (the figures draw from it).
std::vector<ReportBlock> tourHandoutBlocks(const Tour& tour, const TourStudies& studies);

/// Computes the studies and writes the handout to `out` (a .pdf). Needs a QApplication.
/// Throws InputError if `out` is not a .pdf in an existing folder, or cannot be written.
ReportResult writeTourHandout(const Tour& tour, const std::filesystem::path& out);

}  // namespace resetlab::ui
