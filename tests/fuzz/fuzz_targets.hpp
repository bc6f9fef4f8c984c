#pragma once
// One entry point per parser family, shared by the libFuzzer targets (libfuzzer/, scripts/fuzz.sh)
// and the deterministic mutation run in CTest (tests/fuzz/mutation_test.cpp):
//   YamlConfig  every configuration loader (scenario, filter, study, experiment, tuned file,
//               catalog, selection, import mapping) on the input as a YAML file
//   Manifest    the measurement-log manifest parser
//   CsvLog      the strict CSV reader in each of its modes, a sensor table, the events file
//   Ros1Bag     a ROS 1 bag opened and read to its end (every message decoded)
//   Mcap        an MCAP file opened and read to its end (CDR payloads decoded)
//   Db3         a rosbag2 sqlite3 storage file opened and read to its end
//   Rosbag2Metadata  a rosbag2 directory's metadata.yaml, beside the committed .db3
// An input may be accepted or refused with one of navtune's typed errors; anything else (another
// exception, a crash, a sanitizer report) is a finding: run_one aborts so that the fuzzer or the
// test reports it with the input.
#include "log/csv.hpp"
#include "log/manifest.hpp"
#include "navtune/config/catalog_loader.hpp"
#include "navtune/config/experiment_loader.hpp"
#include "navtune/config/filter_loader.hpp"
#include "navtune/config/import_mapping_loader.hpp"
#include "navtune/config/scenario_loader.hpp"
#include "navtune/config/selection_loader.hpp"
#include "navtune/config/study_loader.hpp"
#include "navtune/config/tuned_loader.hpp"
#include "navtune/core/error.hpp"
#include "navtune/eval/run_filter.hpp"
#include "navtune/log/csv_reader.hpp"
#include "navtune/recording/reader.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <string_view>

namespace navtune::fuzz {

enum class Target { YamlConfig, Manifest, CsvLog, Ros1Bag, Mcap, Db3, Rosbag2Metadata };

inline const char* target_name(Target t) {
  switch (t) {
    case Target::YamlConfig:
      return "yaml_config";
    case Target::Manifest:
      return "manifest";
    case Target::CsvLog:
      return "csv_log";
    case Target::Ros1Bag:
      return "ros1_bag";
    case Target::Mcap:
      return "mcap";
    case Target::Db3:
      return "db3";
    case Target::Rosbag2Metadata:
      return "rosbag2_metadata";
  }
  return "?";
}

// Runs `parse`; navtune's typed errors are expected answers, anything else aborts.
inline void expect_clean(const char* what, std::string_view input, const std::function<void()>& parse) {
  try {
    parse();
  } catch (const navtune::Error&) {
    // A clear refusal: what the parsers are for.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz finding in %s: unexpected %s: %s\ninput (%zu bytes):\n%.*s\n", what, typeid(e).name(),
                 e.what(), input.size(), static_cast<int>(std::min<std::size_t>(input.size(), 4000)), input.data());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz finding in %s: a non-standard exception\n", what);
    std::abort();
  }
}

inline void write(const std::filesystem::path& p, std::string_view data) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
}

/// Lays out `scratch` so that the relative paths of the repository's files resolve from the
/// YAML input's place (scratch/a/b/input.yaml): "../scenarios/..." of experiments and
/// selections (scratch/a is a copy of configs/, with the committed tuned files in a/tuned/),
/// and "../../configs/..." of studies (scratch/configs).
inline void prepare_workspace(const std::filesystem::path& scratch, const std::filesystem::path& source) {
  namespace fs = std::filesystem;
  const auto opts = fs::copy_options::recursive | fs::copy_options::overwrite_existing;
  fs::create_directories(scratch / "a" / "b");
  fs::copy(source / "configs", scratch / "a", opts);
  fs::copy(source / "configs", scratch / "configs", opts);
  for (const auto& entry : fs::directory_iterator(source / "tuning" / "tuned")) {
    if (!entry.is_directory()) continue;
    const fs::path dir = scratch / "a" / "tuned" / entry.path().filename();
    fs::create_directories(dir);
    for (const char* name : {"tuned.yaml", "filter.yaml"})
      if (fs::exists(entry.path() / name)) fs::copy_file(entry.path() / name, dir / name, opts);
  }
  // A rosbag2 directory whose metadata.yaml the Rosbag2Metadata target replaces.
  fs::create_directories(scratch / "bag2");
  fs::copy_file(source / "tests/data/recordings/ros2_test2/ros2_test2_0.db3", scratch / "bag2" / "ros2_test2_0.db3",
                opts);
}

// Opens a recording and reads every message (decoding each of a known type).
inline void read_recording(const std::filesystem::path& path) {
  recording::Reader reader(path);
  recording::Message m;
  while (reader.next(m)) {}
}

/// One input through every parser of `target`; `scratch` was laid out by prepare_workspace.
inline void run_one(Target target, std::string_view data, const std::filesystem::path& scratch) {
  switch (target) {
    case Target::YamlConfig: {
      const auto file = scratch / "a" / "b" / "input.yaml";
      write(file, data);
      expect_clean("load_scenario", data, [&] { config::load_scenario(file); });
      expect_clean("load_filter", data, [&] { config::load_filter(file); });
      expect_clean("load_tuned", data, [&] { config::load_tuned(file); });
      expect_clean("load_catalog", data, [&] { config::load_catalog(file); });
      expect_clean("load_experiment", data, [&] { config::load_experiment(file); });
      expect_clean("load_study", data, [&] { config::load_study(file); });
      expect_clean("load_selection", data, [&] { config::load_selection(file); });
      expect_clean("load_import_mapping", data, [&] { config::load_import_mapping(file); });
      break;
    }
    case Target::Manifest: {
      write(scratch / "imu.csv", "t,roll,pitch,yaw,wx,wy,wz,ax,ay,az\n");
      write(scratch / "usbl.csv", "t,x,y,z\n");
      expect_clean("parse_manifest", data,
                   [&] { log::detail::parse_manifest(std::string(data), "manifest.yaml", scratch); });
      break;
    }
    case Target::CsvLog: {
      const auto file = scratch / "input.csv";
      write(file, data);
      for (int mode = 0; mode < 4; ++mode) {
        log::CsvOptions options;
        options.preamble_lines = mode & 1;
        options.complete_lines_only = mode & 1;
        options.quoted_fields = mode & 2;
        options.fixed_field_count = mode != 3;
        expect_clean("parse_csv_text", data, [&] {
          const log::CsvFile csv = log::parse_csv_text(data, "input.csv", options);
          for (const auto& r : csv.records)
            for (std::size_t c = 0; c < r.fields.size(); ++c) {
              (void)csv.number_or(r, c, 0.0);
            }
        });
      }
      expect_clean("read_table_csv", data,
                   [&] { log::detail::read_table_csv(file, log::columns_for(log::SensorKind::Usbl)); });
      expect_clean("read_table_csv", data,
                   [&] { log::detail::read_table_csv(file, log::columns_for(log::SensorKind::Imu)); });
      expect_clean("read_events_csv", data, [&] { log::detail::read_events_csv(file); });
      expect_clean("read_part_statistics", data, [&] {
        std::vector<filter::MeasurementPart> parts;
        std::vector<filter::PartStatistics> statistics;
        eval::read_part_statistics(file, parts, statistics);
      });
      break;
    }
    case Target::Ros1Bag:
    case Target::Mcap:
    case Target::Db3: {
      const char* ext = target == Target::Ros1Bag ? "input.bag" : target == Target::Mcap ? "input.mcap" : "input.db3";
      const auto file = scratch / ext;
      write(file, data);
      expect_clean(target_name(target), data, [&] { read_recording(file); });
      break;
    }
    case Target::Rosbag2Metadata: {
      write(scratch / "bag2" / "metadata.yaml", data);
      expect_clean("rosbag2 metadata", data, [&] { read_recording(scratch / "bag2"); });
      break;
    }
  }
}

}  // namespace navtune::fuzz
