// navtune import RECORDING --mapping FILE --out DIR [--overwrite]
// navtune import RECORDING --list
#include "commands.hpp"

#include "navtune/config/import_mapping_loader.hpp"
#include "navtune/core/error.hpp"
#include "navtune/log/measurement_log.hpp"
#include "navtune/recording/import.hpp"
#include "navtune/recording/reader.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

namespace navtune::cli {
namespace {

struct ImportOptions {
  std::string recording;
  std::string mapping;
  std::string out;
  bool list = false;
  bool overwrite = false;
  bool quiet = false;
};

unsigned long long count(std::uint64_t n) { return static_cast<unsigned long long>(n); }

int list_topics(const std::string& path) {
  const recording::Reader reader(path);
  std::cout << path << ": " << recording::format_name(reader.format()) << ", " << reader.topics().size() << " topics\n";
  std::printf("  %-40s %-46s %9s  %s\n", "topic", "type", "messages", "decoded");
  for (const auto& t : reader.topics()) {
    const bool decoded = t.decoded_as != recording::MessageType::Unknown;
    std::printf("  %-40s %-46s %9llu  %s\n", t.name.c_str(), t.type.c_str(), count(t.message_count),
                decoded ? "yes" : "no");
  }
  return kExitOk;
}

void print_summary(const recording::ImportReport& report, const std::string& dir) {
  std::printf("  %-12s %-40s %-44s %9s\n", "sensor", "topic", "type", "rows");
  for (const auto& s : report.sensors) {
    std::printf("  %-12s %-40s %-44s %9llu", s.sensor.c_str(), s.topic.c_str(), s.type.c_str(), count(s.rows));
    if (s.no_fix) std::printf("  (%llu without a fix skipped)", count(s.no_fix));
    if (s.zero_stamps) std::printf("  (%llu stamped 0)", count(s.zero_stamps));
    std::printf("\n");
  }
  if (!report.transforms_topic.empty())
    std::cout << "static transforms: " << report.transforms << " from " << report.transforms_topic << "\n";
  for (const auto& u : report.unmapped)
    std::cout << "unmapped: " << u.topic << " (" << u.type << ", " << u.messages << " messages"
              << (u.decodable ? "" : ", not decoded") << ")\n";
  std::cout << "wrote " << dir << "\n";
}

int import_to_log(const ImportOptions& opts) {
  if (opts.mapping.empty()) throw InvalidArgument("--mapping: required (or --list to list the recording's topics)");
  if (opts.out.empty()) throw InvalidArgument("--out: required (or --list to list the recording's topics)");
  check_output_directory("--out", opts.out, !opts.overwrite);
  if (opts.overwrite && std::filesystem::is_directory(opts.out) && !std::filesystem::is_empty(opts.out) &&
      !std::filesystem::exists(std::filesystem::path(opts.out) / log::kManifestFile))
    throw InvalidArgument("--out '" + opts.out +
                          "': --overwrite replaces a measurement log only, and this non-empty directory has no "
                          "manifest.yaml");
  const recording::ImportMapping mapping = config::load_import_mapping(opts.mapping);
  const recording::ImportResult result = recording::import_recording(opts.recording, mapping);
  log::write_log(result.log, opts.out, opts.overwrite);  // atomically: a sibling directory renamed
  if (!opts.quiet) print_summary(result.report, opts.out);
  return kExitOk;
}

}  // namespace

void register_import(CLI::App& app) {
  auto opts = std::make_shared<ImportOptions>();
  CLI::App* sub =
      app.add_subcommand("import", "Import a ROS 1 bag, rosbag2 recording or MCAP file as a measurement log");
  sub->add_option("recording", opts->recording, "The recording (.bag, rosbag2 directory or .db3, .mcap)")->required();
  sub->add_option("--mapping", opts->mapping, "Topics to log sensors (configs/recordings/*.yaml)");
  sub->add_option("--out", opts->out, "Output log directory (must not exist, or be empty)");
  sub->add_flag("--list", opts->list, "List the recording's topics, types and message counts, and write nothing");
  sub->add_flag("--overwrite", opts->overwrite, "Replace an existing log directory");
  sub->add_flag("-q,--quiet", opts->quiet, "Print nothing on success");
  set_action(sub, [opts]() {
    if (opts->list) {
      if (!opts->mapping.empty() || !opts->out.empty())
        throw InvalidArgument("--list: lists the topics only; give it without --mapping and --out");
      return list_topics(opts->recording);
    }
    return import_to_log(*opts);
  });
}

}  // namespace navtune::cli
