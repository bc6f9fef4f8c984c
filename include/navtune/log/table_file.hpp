#pragma once
// Single numeric CSV files in the log's dialect ("t,<columns>", shortest round-trip numbers):
// estimates, traces and experiment tables that live beside a log.
#include "navtune/log/measurement_log.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace navtune::log {

/// Columns of estimate.csv after t: the 15 state names, then var_<name> for each.
const std::vector<std::string>& estimate_columns();

/// Writes atomically (a temporary sibling renamed over `path`). Throws IoError.
void write_table_file(const std::filesystem::path& path, const Table& table);

/// Reads a file whose header must be exactly "t,<columns>"; throws DataError naming the file,
/// line and column on any problem.
Table read_table_file(const std::filesystem::path& path, const std::vector<std::string>& columns);

/// Writes any text file atomically. Throws IoError.
void write_text_file_atomically(const std::filesystem::path& path, const std::string& content);

/// The temporary sibling navtune writes `target` through: "<target>.partial-<pid>-<n><suffix>".
std::filesystem::path partial_sibling(const std::filesystem::path& target, const std::string& suffix = "");

/// Removes what dead navtune processes left beside `target`: its "<name>.partial-<pid>..."
/// siblings whose process no longer exists (kill(pid, 0) fails with ESRCH; a live process, even
/// another user's, or a reused pid keeps its files). A "-replaced" copy of an old log is kept
/// when `target` itself is missing, since it is then the only copy. Never throws.
void remove_stale_partials(const std::filesystem::path& target);

}  // namespace navtune::log
