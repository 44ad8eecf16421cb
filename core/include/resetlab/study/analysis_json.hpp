// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file analysis_json.hpp
/// The `resetlab.analysis/1` document that `resetlab analyze --json` prints (DESIGN §6.2).
/// Frequencies in Hz, angles in degrees, gains in dB, errors in nm; a value that does not exist
/// (no gain margin, a controller that could not be computed) is null, never NaN.
#include <string>

#include "resetlab/study/study.hpp"

namespace resetlab {

inline constexpr const char* kAnalysisSchema = "resetlab.analysis/1";

/// The analysis as pretty-printed JSON text.
std::string analysisJson(const StudyResult& study);

/// What a computed controller's "stability" object says of its certificates, as JSON text:
/// {"certificates": [the certificate table's rows], "circle_criterion_detail": …, "h_beta_lmi": …}
/// ("{}" for a controller that could not be computed).
std::string certificatesJson(const ControllerResult& c);

}  // namespace resetlab
