// A deterministic mutation run of every parser (tests/fuzz/fuzz_targets.hpp), bounded in count
// so that it fits in CI: the repository's own files and a simulated log are the seeds, and each
// input is a seed with a few mutations drawn from a fixed-seed generator (byte flips, YAML and
// CSV tokens, extreme numbers, deleted ranges, duplicated and swapped lines, truncation). Every
// input must be accepted or refused with navtune's typed errors. NAVTUNE_FUZZ_ITERATIONS
// overrides the number of inputs per target (for a longer run by hand).
#include "fuzz/fuzz_targets.hpp"
#include "navtune/log/measurement_log.hpp"
#include "navtune/sim/simulator.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace navtune::fuzz {
namespace {

namespace fs = std::filesystem;

constexpr std::array<const char*, 40> kTokens = {"\n",
                                                 ": ",
                                                 "- ",
                                                 "[",
                                                 "]",
                                                 "{",
                                                 "}",
                                                 ",",
                                                 "&a ",
                                                 "*a",
                                                 "? ",
                                                 "~",
                                                 "1e308",
                                                 "-1",
                                                 "nan",
                                                 ".inf",
                                                 "18446744073709551616",
                                                 "0x10",
                                                 "\"",
                                                 "'",
                                                 "#",
                                                 "\t",
                                                 "  ",
                                                 "1e-300",
                                                 "4294967296",
                                                 "---\n",
                                                 "...\n",
                                                 "!!binary ",
                                                 "<<: ",
                                                 "%YAML 1.2\n",
                                                 "\r\n",
                                                 "1e999",
                                                 "-0",
                                                 "2147483648",
                                                 "true",
                                                 "null",
                                                 "\xEF\xBB\xBF",
                                                 "|\n",
                                                 ">-\n",
                                                 "\\"};

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}
  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : rng_() % n; }

  std::string mutate(std::string s) {
    const int steps = 1 + static_cast<int>(below(4));
    for (int i = 0; i < steps; ++i) step(s);
    return s;
  }

 private:
  void step(std::string& s) {
    const std::size_t at = static_cast<std::size_t>(below(s.size() + 1));
    switch (below(8)) {
      case 0:
        if (!s.empty()) s[std::min(at, s.size() - 1)] = static_cast<char>(below(256));
        break;
      case 1:
        s.insert(at, kTokens[below(kTokens.size())]);
        break;
      case 2:
        s.erase(at, static_cast<std::size_t>(below(32)));
        break;
      case 3:
      case 4: {  // duplicate or swap lines
        const auto lines = split_lines(s);
        if (lines.size() < 2) break;
        std::vector<std::string> out = lines;
        const std::size_t a = below(out.size()), b = below(out.size());
        if (below(2))
          out.insert(out.begin() + static_cast<std::ptrdiff_t>(a), out[a]);
        else
          std::swap(out[a], out[b]);
        s.clear();
        for (const auto& l : out) s += l;
        break;
      }
      case 5:
        s.resize(at);
        break;
      case 6: {  // replace a digit run by an extreme number
        const std::size_t d = s.find_first_of("0123456789", at);
        if (d == std::string::npos) break;
        const std::size_t e = s.find_first_not_of("0123456789.e-+", d);
        static constexpr std::array<const char*, 8> extremes = {
            "1e308", "1e-308", "18446744073709551615", "-9223372036854775809", "1e15", "0", "4.9e-324", "99999999999"};
        s.replace(d, (e == std::string::npos ? s.size() : e) - d, extremes[below(extremes.size())]);
        break;
      }
      default:
        s.insert(at, std::string(static_cast<std::size_t>(1 + below(80)), "[{ -:,\n"[below(7)]));
    }
  }

  static std::vector<std::string> split_lines(const std::string& s) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < s.size()) {
      const std::size_t end = s.find('\n', start);
      const std::size_t stop = end == std::string::npos ? s.size() : end + 1;
      lines.push_back(s.substr(start, stop - start));
      start = stop;
    }
    return lines;
  }

  std::mt19937_64 rng_;  // fully specified by the standard: the same inputs everywhere
};

std::vector<std::string> yaml_seeds() {
  std::vector<std::string> seeds;
  for (const char* dir : {"configs", "tuning/studies"})
    for (const auto& e : fs::recursive_directory_iterator(testing::source_path(dir)))
      if (e.path().extension() == ".yaml") seeds.push_back(testing::read_file(e.path()));
  seeds.push_back(testing::read_file(testing::source_path("tuning/tuned/paper-imu-dvl/tuned.yaml")));
  std::sort(seeds.begin(), seeds.end());  // directory order is not portable
  return seeds;
}

// The paper scenario's log, cut to its first lines so that inputs stay small.
struct LogSeeds {
  std::string manifest;
  std::vector<std::string> tables;
};

LogSeeds log_seeds() {
  testing::TempDir dir("fuzzseed");
  const log::MeasurementLog log = sim::simulate(
      [] {
        sim::ScenarioSpec spec;
        spec.mission.waypoints = {{0, 0}, {10, 0}, {10, 5}};
        spec.imu.emplace();
        spec.dvl.emplace();
        spec.usbls.emplace_back();
        return spec;
      }(),
      1);
  log::write_log(log, dir / "log");
  LogSeeds seeds;
  seeds.manifest = testing::read_file(dir / "log" / "manifest.yaml");
  for (const char* f : {"imu.csv", "usbl.csv", "truth_events.csv", "dvl.csv"}) {
    std::string text = testing::read_file(dir / "log" / f);
    std::size_t cut = 0;
    for (int line = 0; line < 20 && cut != std::string::npos; ++line) cut = text.find('\n', cut + 1);
    seeds.tables.push_back(cut == std::string::npos ? text : text.substr(0, cut + 1));
  }
  seeds.tables.push_back(
      "# navtune 0.1.0 evaluations; inputs abc\ncandidate,period,value,has_gradient,x:Q.x,g:Q.x\n"
      "0,0,0.5,1,0.1,0.2\n1,5,inf,0,0.3,\n");
  seeds.tables.push_back("# inputs abc\nid,status\nimu-a,\"stopped, at the limit\"\n");
  seeds.tables.push_back(
      "part,updates,rejected,nis_sum,dof_sum\npose1,214,1,180.5,642\nimu0.orientation,4286,0,12.25,12858\n");
  return seeds;
}

std::size_t iterations(std::size_t fallback) {
  const char* env = std::getenv("NAVTUNE_FUZZ_ITERATIONS");
  return env ? static_cast<std::size_t>(std::strtoull(env, nullptr, 10)) : fallback;
}

void run(Target target, const std::vector<std::string>& seeds, std::size_t count, std::uint64_t seed) {
  testing::TempDir scratch(std::string("fuzz-") + target_name(target));
  prepare_workspace(scratch.path(), testing::source_path(""));
  Mutator m(seed);
  for (const auto& s : seeds) run_one(target, s, scratch.path());  // the seeds themselves
  for (std::size_t i = 0; i < count; ++i) run_one(target, m.mutate(seeds[m.below(seeds.size())]), scratch.path());
  SUCCEED() << count << " mutated inputs";
}

// The committed recordings as seeds (robot_localization's test2 bag, its rosbag2 conversions).
std::vector<std::string> recording_seeds(std::initializer_list<const char*> files) {
  std::vector<std::string> seeds;
  for (const char* f : files) seeds.push_back(testing::read_file(testing::source_path(f)));
  return seeds;
}

// Counts chosen for about 10 s each on the project's 2-core machine (Release build, shared): about 30 s
// of CPU for the three, run in parallel by ctest -j2.
TEST(FuzzMutation, YamlConfigs) { run(Target::YamlConfig, yaml_seeds(), iterations(2000), 1); }
TEST(FuzzMutation, Manifest) { run(Target::Manifest, {log_seeds().manifest}, iterations(6000), 2); }
TEST(FuzzMutation, CsvLogs) { run(Target::CsvLog, log_seeds().tables, iterations(6000), 3); }
TEST(FuzzMutation, Ros1Bags) {
  run(Target::Ros1Bag, recording_seeds({"tests/data/recordings/test2.bag"}), iterations(2000), 4);
}
TEST(FuzzMutation, McapFiles) {
  run(Target::Mcap,
      recording_seeds({"tests/data/recordings/ros2_test2_zstd.mcap", "tests/data/recordings/ros2_test2_lz4.mcap",
                       "tests/data/recordings/ros2_test2_none.mcap"}),
      iterations(5000), 5);
}
TEST(FuzzMutation, Db3Files) {
  run(Target::Db3, recording_seeds({"tests/data/recordings/ros2_test2/ros2_test2_0.db3"}), iterations(4000), 6);
}
TEST(FuzzMutation, Rosbag2Metadata) {
  run(Target::Rosbag2Metadata, recording_seeds({"tests/data/recordings/ros2_test2/metadata.yaml"}), iterations(2000),
      7);
}

}  // namespace
}  // namespace navtune::fuzz
