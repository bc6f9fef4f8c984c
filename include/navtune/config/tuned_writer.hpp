#pragma once
// tuned.yaml as `navtune tune` writes it (config::load_tuned reads it back).
#include "navtune/tuning/tuned_file.hpp"

#include <string>

namespace navtune::config {

std::string tuned_to_yaml(const tuning::TunedRecord& record);

}  // namespace navtune::config
