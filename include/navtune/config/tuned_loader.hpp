#pragma once
#include "navtune/tuning/tuned_file.hpp"

#include <filesystem>

namespace navtune::config {

/// Reads a tuned.yaml written by `navtune tune`. Throws ConfigError naming file, line and key.
tuning::TunedRecord load_tuned(const std::filesystem::path& file);

}  // namespace navtune::config
