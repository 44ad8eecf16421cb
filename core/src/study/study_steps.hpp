// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The steps of the study pipeline, in the order runStudy (run_study.cpp) calls them. Each adds its
// part to the study being built and takes from `request.previous` what its inputs leave
// unchanged. Internal to the core: callers ask runStudy.
#include "resetlab/study/study.hpp"

namespace resetlab::steps {

/// Whether `name` gets the request's responses, runs and identification (StudyRequest::only).
bool isRequested(const StudyRequest& request, const std::string& name);

/// The stage: P(jω) for the frequency analysis, and the model the time domain simulates (the fit
/// of a measured FRF).
void prepareStage(StudyResult& study, const StudyRequest& request);
/// Tunes every controller and analyses it in the frequency domain (metrics, stability).
void tuneControllers(StudyResult& study, const StudyRequest& request);
/// The figures' frequency responses (controller_responses.hpp).
void addResponses(StudyResult& study, const StudyRequest& request);
/// The closed-loop harmonics of every reset controller (closed_loop_harmonics.hpp).
void addHarmonics(StudyResult& study, const StudyRequest& request);
/// The tracking and noise runs and their summaries (time_domain.hpp).
void addTimeDomain(StudyResult& study, const StudyRequest& request);
/// The identification sweep of S and T (identification.hpp), streamed point by point.
void addIdentification(StudyResult& study, const StudyRequest& request);
/// The design landscape of one Reset PID (design_landscape.hpp), through the request's cache.
void addLandscape(StudyResult& study, const StudyRequest& request);

/// The time-domain inputs of the design (or `previous`'s when they were built for it), or why
/// they cannot be built; once per study.
void addTimeDomainInputs(StudyResult& study, const StudyRequest& request);

}  // namespace resetlab::steps
