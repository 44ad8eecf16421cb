// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file tour_text.hpp
/// The rich text of a tour step (resetlab/tour.hpp), one text for the window's tour panel and the
/// handout: the explanation, the one equation with where it comes from, and the take-away. The
/// step's paragraphs may hold <b>, <i>, <sub> and <sup>; everything else is escaped.
#include <QString>

#include "resetlab/tour/tour.hpp"

namespace resetlab::ui {

/// The explanation, the equation and the take-away of `step`.
QString tourStepHtml(const TourStep& step);
/// A paragraph of the tour file as rich text: escaped, but for the inline tags it may hold.
QString tourRichText(const std::string& text);

}  // namespace resetlab::ui
