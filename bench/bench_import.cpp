// Reading and decoding recordings: items_per_second = messages read and decoded per second.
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
#include "navtune/recording/reader.hpp"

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

}  // namespace

BENCHMARK_MAIN();
