#pragma once
// The README of a study tuned on recordings: what was trained on and held out, the optimiser's
// result, and per held-out part the configured and the tuned filter's consistency (mean NIS per
// measurement part against its expected value, the number of measured entries), innovation
// likelihood and, with a reference, the horizontal error against it.
#include "navtune/tuning/recording_study.hpp"

#include <string>

namespace navtune::report {

std::string recording_tuning_report(const tuning::StudySpec& spec, const tuning::RecordingStudyResult& result,
                                    const std::string& study_path);

}  // namespace navtune::report
