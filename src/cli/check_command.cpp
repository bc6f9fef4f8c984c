// navtune check LOG|RECORDING --filter FILE [--mapping FILE] [--replay-seconds S] [--still-seconds S]
#include "commands.hpp"

#include "navtune/check/preflight.hpp"
#include "navtune/config/filter_loader.hpp"
#include "navtune/config/import_mapping_loader.hpp"
#include "navtune/core/error.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/log/measurement_log.hpp"
#include "navtune/recording/import.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

namespace navtune::cli {
namespace {

namespace fs = std::filesystem;

struct CheckOptions {
  std::string input, filter, mapping;
  double replay_seconds = 60.0, still_seconds = 1.0;
};

int run_check(const CheckOptions& o) {
  if (!(o.replay_seconds > 0.0 && o.replay_seconds <= 1e6))
    throw InvalidArgument("--replay-seconds: expected a number of seconds in (0, 1e+06], found " +
                          shortest(o.replay_seconds));
  if (!(o.still_seconds > 0.0 && o.still_seconds <= 3600.0))
    throw InvalidArgument("--still-seconds: expected a number of seconds in (0, 3600], found " +
                          shortest(o.still_seconds));
  std::error_code ec;
  if (!fs::exists(o.input, ec)) throw InvalidArgument("'" + o.input + "': no such file or directory");
  // A log directory is read as it is; anything else is a recording, imported in memory.
  const bool is_log = fs::is_directory(o.input, ec) && fs::exists(fs::path(o.input) / log::kManifestFile, ec);
  if (is_log && !o.mapping.empty())
    throw InvalidArgument("--mapping '" + o.mapping + "': '" + o.input +
                          "' is a measurement log, read as it is; a mapping is for a recording");
  if (!is_log && o.mapping.empty())
    throw InvalidArgument("--mapping: required for the recording '" + o.input +
                          "' (a directory with a manifest.yaml is read as a log)");
  const filter::FilterConfig config = config::load_filter(o.filter);
  const log::MeasurementLog log =
      is_log ? log::read_log(o.input)
             : recording::import_recording(o.input, config::load_import_mapping(o.mapping)).log;
  config::check_filter_fits(o.filter, config, log.sensors, time_span(log), "the log " + o.input,
                            log.manifest.transforms);
  check::Options options;
  options.replay_seconds = o.replay_seconds;
  options.still_seconds = o.still_seconds;
  const check::Report report = check::check_log(config, log, options);
  std::size_t counts[3] = {0, 0, 0};
  std::cout << "pre-flight checks of " << o.input << " for " << o.filter << ":\n";
  for (const check::Finding& f : report.findings) {
    ++counts[static_cast<int>(f.severity)];
    std::cout << "  " << check::to_string(f.severity) << "  " << finding_line(f) << "\n";
  }
  std::cout << counts[2] << " failed, " << counts[1] << " warnings, " << counts[0] << " passed\n";
  return report.failed() ? kExitBadInput : kExitOk;
}

}  // namespace

std::string finding_line(const check::Finding& f) {
  std::string line = f.input.empty() ? std::string("filter") : f.input;
  if (!f.parameter.empty()) line += " (" + f.parameter + ")";
  line += " " + f.check + ": " + f.evidence;
  if (!f.fix.empty()) line += "; fix: " + f.fix;
  return line;
}

void register_check(CLI::App& app) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* sub = app.add_subcommand(
      "check",
      "Pre-flight checks of a log or recording against a filter (gravity, units, covariances, stamps, "
      "innovations); exit 2 when one fails");
  sub->add_option("input", o->input, "Measurement-log directory, or a recording (.bag, rosbag2, .mcap) with --mapping")
      ->required();
  sub->add_option("--filter", o->filter, "Filter YAML (configs/filters/*.yaml)")->required();
  sub->add_option("--mapping", o->mapping, "Import mapping for a recording (configs/recordings/*.yaml)");
  // Checked as text first: the same rule as every number option (nan, inf and overflow refused).
  sub->add_option("--replay-seconds", o->replay_seconds,
                  "Seconds from the start replayed untuned for the innovation means (default 60)")
      ->check(finite_number());
  sub->add_option("--still-seconds", o->still_seconds, "Length of the still window of an IMU (default 1 s)")
      ->check(finite_number());
  set_action(sub, [o]() { return run_check(*o); });
}

}  // namespace navtune::cli
