#pragma once
// Sub-commands of the navtune executable. CLI11 stays inside src/cli.
#include <CLI/CLI.hpp>

#include "navtune/check/preflight.hpp"
#include "navtune/log/measurement_log.hpp"
#include "navtune/tuning/tuner.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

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
void register_import(CLI::App& app);
void register_check(CLI::App& app);

/// A pre-flight finding on one line: "imu (imu0) accelerometer: evidence; fix: ...".
std::string finding_line(const check::Finding& finding);

/// Writes a study's report.md and, when a candidate was chosen, its filter.yaml, ekf.yaml
/// (robot_localization export) and tuned.yaml into `out` (each file atomically). The export names
/// the tuned.yaml of `shown` (default: `out`), the directory the files will end up in.
void write_study_outputs(const tuning::StudySpec& spec, const tuning::StudyResult& result,
                         const std::filesystem::path& out, const std::string& study_source,
                         const std::filesystem::path& shown = {});

/// Runs the callback of the sub-command that was parsed, translating navtune's typed errors
/// into messages on stderr and exit codes.
int run_selected(CLI::App& app);

/// Registry used by register_* to attach the action of a sub-command.
/// `ranks_share_it`: under mpirun every rank runs the action (select, tune); otherwise rank 0
/// alone does and the other ranks exit at once.
void set_action(CLI::App* sub, std::function<int()> action, bool ranks_share_it = false);

/// Every option and positional of every subcommand that takes a value refuses an empty one (exit
/// 2, naming the option): `--seed ""` is not "the default seed". Called once all are registered.
void refuse_empty_values(CLI::App& app);
/// A value that must be a finite number (`--at nan` is refused, naming the option).
CLI::Validator finite_number();

// --- Usage checks (InvalidArgument: exit 2 with the option, the path and the reason) ---

/// An integer option given as text, parsed with full consumption and overflow checks: "-1",
/// "18446744073709551616", "3x" and values outside [min, max] are usage errors.
std::uint64_t integer_option(const std::string& option, const std::string& text, std::uint64_t min, std::uint64_t max);
/// A thread count option: 0 (all cores) to limits::kMaxThreads.
unsigned threads_option(const std::string& option, const std::string& text);

/// An output directory: must not be an existing non-directory. With `must_be_empty`, an
/// existing directory must also be empty.
void check_output_directory(const std::string& option, const std::filesystem::path& dir, bool must_be_empty = false);
/// The file a command leaves in an output directory it writes (holding the command's name): the
/// sign that the directory is navtune's, so that a later run of the same command may write there.
inline constexpr const char* kOutputMarker = ".navtune-output";

/// Claims an output directory for `command` before anything is written into it: a new or empty
/// directory is made and marked; an existing one only when this command marked it, or with
/// `force` (a user's files are never overwritten unasked). The directory must not be, nor hold,
/// one of `inputs` (compared after resolving links). A run that fails before writing anything
/// leaves no directory behind: the destructor removes what the claim made while the directory
/// holds nothing else. Throws InvalidArgument (exit 2) naming the option.
class OutputDirectory {
 public:
  OutputDirectory(const std::string& option, const std::filesystem::path& dir, const std::string& command, bool force,
                  const std::vector<std::filesystem::path>& inputs = {});
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

 private:
  std::filesystem::path dir_;
  bool made_ = false, marked_ = false;
};

/// An output file: must not be an existing directory, nor one of `protected_files` (inputs it
/// would overwrite).
void check_output_file(const std::string& option, const std::filesystem::path& file,
                       const std::vector<std::filesystem::path>& protected_files = {});
/// An existing output file is replaced only when navtune wrote it, i.e. its text starts with one
/// of `signatures` (what this command writes first), or with `force`: a user's file of the same
/// name is never overwritten unasked. Throws InvalidArgument (exit 2) naming the option.
void check_replaceable_file(const std::string& option, const std::filesystem::path& file,
                            const std::vector<std::string>& signatures, bool force);
/// A log's time span (its sensors' first to last stamp; 0 without samples), for the estimate's size.
double time_span(const log::MeasurementLog& log);

/// An input directory that must exist.
void check_input_directory(const std::string& what, const std::filesystem::path& dir);

}  // namespace navtune::cli
