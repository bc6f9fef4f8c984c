#pragma once
// tuned.yaml as `navtune tune` writes it (config::load_tuned reads it back).
#include "navtune/tuning/recording_study.hpp"
#include "navtune/tuning/tuned_file.hpp"

#include <string>

namespace navtune::config {

std::string tuned_to_yaml(const tuning::TunedRecord& record);

/// tuned.yaml of a study on recordings (format navtune-tuned-recording/1; load_tuned reads its
/// name, study, filter, optimizer, objective and values). `study_path` as the user gave it.
std::string recording_tuned_to_yaml(const tuning::StudySpec& spec, const tuning::RecordingStudyResult& result,
                                    const std::string& study_path, const std::string& filter_file);

/// The `consistency:` block of both formats (load_tuned reads it back into the same values), with
/// `what` in its comment: what the tests were computed on.
std::string consistency_yaml(const eval::Consistency& consistency, const std::string& what);

/// The `held_out:` block of that file: per held-out part, the configured and the tuned filter's
/// scores (the regression tests recompute it from the committed filter and compare the text).
std::string recording_held_out_yaml(const std::vector<tuning::WindowScore>& before,
                                    const std::vector<tuning::WindowScore>& after);

}  // namespace navtune::config
