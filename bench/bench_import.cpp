// Reading and decoding recordings: items_per_second = messages read and decoded per second.
//   Import/<fixture> and OneHourImport/<compression>: import_recording with the committed (or a
//   one-hour) mapping, reading, decoding and converting every mapped message into log rows
//   (items_per_second = messages of the recording per second; nothing is written).
//   Fixtures: each kind of the recording tests' fixtures, opened and read through (the open,
//   which for MCAP reads the whole file, is part of each iteration).
//   OneHourRos1Bag/<compression>: a one-hour underwater-vehicle bag written with rosbag_storage
//   once at start-up (IMU 100 Hz, DVL twist 8 Hz, pressure 8 Hz: 417,600 messages), the target
//   being well under 10 s for it.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <string>

#include "../tests/recording/ros1_writer.hpp"
#include "navtune/config/import_mapping_loader.hpp"
#include "navtune/recording/import.hpp"
#include "navtune/recording/reader.hpp"

#include <fstream>

namespace {

using namespace navtune::recording;

std::filesystem::path fixture(const std::string& name) {
  return std::filesystem::path(NAVTUNE_SOURCE_DIR) / "tests/data/recordings" / name;
}

std::uint64_t read_through(const std::filesystem::path& path) {
  Reader reader(path);
  Message m;
  std::uint64_t n = 0;
  while (reader.next(m)) {
    benchmark::DoNotOptimize(m.data);
    ++n;
  }
  return n;
}

void BM_Fixture(benchmark::State& state, const std::string& name) {
  std::uint64_t n = 0;
  for (auto _ : state) n += read_through(fixture(name));
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
}

BENCHMARK_CAPTURE(BM_Fixture, ros1_test2_bz2, std::string("test2.bag"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fixture, ros1_x15_uncompressed, std::string("x15_2017-11-18-22-17-01.bag"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fixture, rosbag2_db3, std::string("ros2_test2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fixture, mcap_zstd, std::string("ros2_test2_zstd.mcap"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fixture, mcap_lz4, std::string("ros2_test2_lz4.mcap"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fixture, mcap_unchunked, std::string("ros2_test2_none.mcap"))->Unit(benchmark::kMillisecond);

std::uint64_t messages_in(const std::filesystem::path& path) {
  std::uint64_t n = 0;
  const Reader reader(path);  // a named reader: topics() refers into it
  for (const auto& t : reader.topics()) n += t.message_count;
  return n;
}

std::uint64_t import_rows(const std::filesystem::path& path, const ImportMapping& mapping) {
  const ImportResult result = import_recording(path, mapping);
  std::uint64_t rows = 0;
  for (const auto& s : result.report.sensors) rows += s.rows;
  benchmark::DoNotOptimize(rows);
  return rows;
}

void BM_Import(benchmark::State& state, const std::string& name, const std::string& mapping_name) {
  const ImportMapping mapping = navtune::config::load_import_mapping(std::filesystem::path(NAVTUNE_SOURCE_DIR) /
                                                                     "configs/recordings" / mapping_name);
  const std::uint64_t messages = messages_in(fixture(name));
  std::uint64_t rows = 0;
  for (auto _ : state) rows = import_rows(fixture(name), mapping);
  state.SetItemsProcessed(static_cast<std::int64_t>(messages * state.iterations()));
  state.counters["rows"] = static_cast<double>(rows);
}

BENCHMARK_CAPTURE(BM_Import, test1_bz2, std::string("test1.bag"), std::string("test1.yaml"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Import, sonia_y10_uncompressed, std::string("y10_2017-11-18-22-52-01.bag"),
                  std::string("sonia-auv7.yaml"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Import, mcap_zstd, std::string("ros2_test2_zstd.mcap"), std::string("test2.yaml"))
    ->Unit(benchmark::kMillisecond);

// IMU 100 Hz, DVL twist and pressure 8 Hz for an hour, with plausible values.
std::vector<navtune::recording::testing::BagMessage> one_hour() {
  using navtune::recording::testing::BagMessage;
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, 0.01);
  const std::int64_t t0 = 1'700'000'000'000'000'000;
  auto header = [&](std::int64_t t, const char* frame) {
    Header h;
    h.stamp_ns = t;
    h.stamp_sec = static_cast<double>(t / 1'000'000'000) + 1e-9 * static_cast<double>(t % 1'000'000'000);
    h.frame_id = frame;
    return h;
  };
  std::vector<BagMessage> out;
  out.reserve(417'600);
  for (std::int64_t k = 0; k < 360'000; ++k) {  // 10 ms
    const std::int64_t t = t0 + k * 10'000'000;
    Imu imu;
    imu.header = header(t, "imu");
    imu.orientation = {noise(rng), noise(rng), noise(rng), 1.0};
    imu.angular_velocity = {noise(rng), noise(rng), noise(rng)};
    imu.linear_acceleration = {noise(rng), noise(rng), 9.81 + noise(rng)};
    imu.orientation_covariance[0] = imu.orientation_covariance[4] = imu.orientation_covariance[8] = 1e-4;
    out.push_back({"/imu/data", t, imu});
  }
  for (std::int64_t k = 0; k < 28'800; ++k) {  // 125 ms
    const std::int64_t t = t0 + k * 125'000'000 + 1'000'000;
    TwistStamped dvl;
    dvl.header = header(t, "dvl");
    dvl.twist.linear = {0.5 + noise(rng), noise(rng), noise(rng)};
    out.push_back({"/dvl/twist", t, dvl});
    FluidPressure p;
    p.header = header(t + 1000, "pressure");
    p.fluid_pressure = 151325.0 + 100.0 * noise(rng);
    p.variance = 9.0;
    out.push_back({"/dvl/pressure", t + 1000, p});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const BagMessage& a, const BagMessage& b) { return a.time_ns < b.time_ns; });
  return out;
}

void BM_OneHourRos1Bag(benchmark::State& state) {
  using navtune::recording::testing::BagCompression;
  const auto compression = static_cast<BagCompression>(state.range(0));
  const auto path =
      std::filesystem::temp_directory_path() / ("navtune-bench-one-hour-" + std::to_string(state.range(0)) + ".bag");
  navtune::recording::testing::write_bag(path, compression, one_hour(), 768 * 1024);
  std::uint64_t n = 0;
  for (auto _ : state) n += read_through(path);
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
  state.counters["messages"] = static_cast<double>(n) / static_cast<double>(state.iterations());
  std::filesystem::remove(path);
}

BENCHMARK(BM_OneHourRos1Bag)
    ->Arg(static_cast<int>(navtune::recording::testing::BagCompression::None))
    ->Arg(static_cast<int>(navtune::recording::testing::BagCompression::Lz4))
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

// The one-hour bag's three topics as imu, dvl (twist) and depth.
ImportMapping one_hour_mapping() {
  const auto path = std::filesystem::temp_directory_path() / "navtune-bench-one-hour-mapping.yaml";
  std::ofstream(path) << "sensors:\n"
                         "  - {topic: /imu/data, name: imu}\n"
                         "  - {topic: /dvl/twist, name: dvl, variances: [1e-4, 1e-4, 1e-4, 1e6, 1e6, 1e6]}\n"
                         "  - {topic: /dvl/pressure, name: depth, water_density: 1025, surface_pressure: 101325}\n";
  ImportMapping mapping = navtune::config::load_import_mapping(path);
  std::filesystem::remove(path);
  return mapping;
}

void BM_OneHourImport(benchmark::State& state) {
  using navtune::recording::testing::BagCompression;
  const auto compression = static_cast<BagCompression>(state.range(0));
  const auto path =
      std::filesystem::temp_directory_path() / ("navtune-bench-import-" + std::to_string(state.range(0)) + ".bag");
  navtune::recording::testing::write_bag(path, compression, one_hour(), 768 * 1024);
  const ImportMapping mapping = one_hour_mapping();
  std::uint64_t rows = 0;
  for (auto _ : state) rows = import_rows(path, mapping);
  state.SetItemsProcessed(static_cast<std::int64_t>(messages_in(path) * state.iterations()));
  state.counters["rows"] = static_cast<double>(rows);
  std::filesystem::remove(path);
}

BENCHMARK(BM_OneHourImport)
    ->Arg(static_cast<int>(navtune::recording::testing::BagCompression::None))
    ->Arg(static_cast<int>(navtune::recording::testing::BagCompression::Lz4))
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
