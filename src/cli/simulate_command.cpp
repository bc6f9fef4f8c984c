// navtune simulate <scenario.yaml> --seed N --out DIR
#include "commands.hpp"

#include "navtune/config/scenario_loader.hpp"
#include "navtune/core/error.hpp"
#include "navtune/log/csv_reader.hpp"
#include "navtune/log/measurement_log.hpp"
#include "navtune/sim/simulator.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace navtune::cli {
namespace {

struct SimulateOptions {
  std::string scenario;
  std::string seed;    // text: parsed with overflow checks (integer_option)
  std::string preset;  // "": the scenario's own
  std::string out;
  bool overwrite = false;
  bool quiet = false;
};

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

void print_summary(const log::MeasurementLog& log, const std::string& dir) {
  const auto& m = log.manifest;
  const auto fact = [&](const char* key) {
    const auto it = m.mission.find(key);
    return it == m.mission.end() ? std::string("?") : it->second;
  };
  // Mission facts are numbers written by the simulator; a missing or odd one prints as NaN-free "?".
  const auto number = [&](const char* key, double scale = 1.0) {
    double v = 0.0;
    return log::parse_number(fact(key), v) ? format("%.1f", scale * v) : std::string("?");
  };
  std::cout << "scenario '" << m.scenario << "' (preset " << fact("preset") << "), seed " << *m.seed << "\n";
  std::cout << "mission: " << number("path_length_m") << " m path, " << fact("turns") << " turns, "
            << format("%.1f", m.duration) << " s (nominal " << number("nominal_duration_s") << " s; resurfacing "
            << fact("resurfacing_mode") << ", " << fact("surfacings") << " surfacings, overhead "
            << number("overhead_s") << " s = " << number("overhead_fraction", 100.0) << " %)\n";
  std::printf("  %-12s %-12s %8s %8s  %s\n", "sensor", "kind", "rate Hz", "samples", "noise std per sample (columns)");
  for (const auto& s : log.sensors) {
    std::string noise;
    for (std::size_t i = 0; i < s.info.noise_std.size(); ++i) {
      if (i > 0 && s.info.noise_std[i] == s.info.noise_std[i - 1]) continue;
      noise += (noise.empty() ? "" : ", ") + s.table.columns[i] + " " + format("%.3g", s.info.noise_std[i]);
    }
    std::printf("  %-12s %-12s %8.3g %8zu  %s\n", s.info.name.c_str(), std::string(log::to_string(s.info.kind)).c_str(),
                s.info.rate_hz, s.table.rows(), noise.c_str());
  }
  std::map<std::string, std::pair<int, double>> events;  // count, total duration
  for (const auto& e : log.events) {
    auto& [count, total] = events[e.kind + " (" + e.sensor + ")"];
    ++count;
    total += e.t_end - e.t_start;
  }
  for (const auto& [kind, stats] : events)
    std::printf("  event %-28s %5d  total %.1f s\n", kind.c_str(), stats.first, stats.second);
  std::cout << "truth: " << (log.truth ? log.truth->rows() : 0) << " rows\n";
  std::cout << "wrote " << dir << "\n";
}

}  // namespace

void register_simulate(CLI::App& app) {
  auto opts = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand("simulate", "Simulate a scenario into a measurement-log directory");
  sub->add_option("scenario", opts->scenario, "Scenario YAML (configs/scenarios/*.yaml)")->required();
  sub->add_option("--seed", opts->seed, "Random seed (default: the scenario's seed)");
  sub->add_option("--preset", opts->preset,
                  "The paper's sensor preset instead of the scenario's: as-intended or as-run (the tuning studies')");
  sub->add_option("--out", opts->out, "Output directory (must not exist, or be empty)")->required();
  sub->add_flag("--overwrite", opts->overwrite, "Replace an existing output directory");
  sub->add_flag("-q,--quiet", opts->quiet, "Print nothing on success");
  set_action(sub, [opts]() {
    const std::optional<std::uint64_t> seed =
        opts->seed.empty()
            ? std::nullopt
            : std::optional(integer_option("--seed", opts->seed, 0, std::numeric_limits<std::uint64_t>::max()));
    check_output_directory("--out", opts->out, !opts->overwrite);
    if (opts->overwrite && std::filesystem::is_directory(opts->out) && !std::filesystem::is_empty(opts->out) &&
        !std::filesystem::exists(std::filesystem::path(opts->out) / "manifest.yaml"))
      throw InvalidArgument("--out '" + opts->out +
                            "': --overwrite replaces a measurement log only, and this non-empty directory has no "
                            "manifest.yaml");
    sim::ScenarioSpec spec = config::load_scenario(opts->scenario);
    if (!opts->preset.empty()) {
      if (opts->preset != "as-intended" && opts->preset != "as-run")
        throw InvalidArgument("--preset '" + opts->preset + "': expected as-intended or as-run");
      sim::apply_preset(spec, opts->preset);
    }
    const log::MeasurementLog log = sim::simulate(spec, seed.value_or(spec.seed));
    log::write_log(log, opts->out, opts->overwrite);
    if (!opts->quiet) print_summary(log, opts->out);
    return kExitOk;
  });
}

}  // namespace navtune::cli
