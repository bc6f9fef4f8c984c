#pragma once
// Sub-commands of the navtune executable. CLI11 stays inside src/cli.
#include <CLI/CLI.hpp>

#include "navtune/tuning/tuner.hpp"

#include <filesystem>
#include <functional>
#include <string>

namespace navtune::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

/// Each register_* adds a sub-command whose callback is stored and run by run_selected().
void register_simulate(CLI::App& app);
void register_filter_commands(CLI::App& app);
void register_experiment_commands(CLI::App& app);
void register_tuning_commands(CLI::App& app);

void register_selection_commands(CLI::App& app);

/// Writes a study's report.md and, when a candidate was chosen, its filter.yaml, ekf.yaml
/// (robot_localization export) and tuned.yaml into `out` (each file atomically).
void write_study_outputs(const tuning::StudySpec& spec, const tuning::StudyResult& result,
                         const std::filesystem::path& out, const std::string& study_source);

/// Runs the callback of the sub-command that was parsed, translating navtune's typed errors
/// into messages on stderr and exit codes.
int run_selected(CLI::App& app);

/// Registry used by register_* to attach the action of a sub-command.
void set_action(CLI::App* sub, std::function<int()> action);

}  // namespace navtune::cli
