#pragma once
// Shared helpers for the log module tests: a self-removing temporary directory, file helpers,
// a DataError checker and a sample log that exercises every sensor kind.
#include "navtune/core/error.hpp"
#include "navtune/core/state.hpp"
#include "navtune/log/measurement_log.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

namespace navtune::log::testing {

namespace fs = std::filesystem;

/// A fresh directory under the system temp dir, named after the running test, removed at the
/// end of the test.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "navtune_log_";
    if (info) name += std::string(info->test_suite_name()) + "_" + info->name() + "_";
    name += std::to_string(::getpid()) + "_" + std::to_string(counter.fetch_add(1));
    path_ = fs::temp_directory_path() / name;
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

inline void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Names (relative to `dir`) of every regular file below it, sorted.
inline std::vector<std::string> list_files(const fs::path& dir) {
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(fs::relative(entry.path(), dir).string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// Entries directly in `dir` whose name contains ".partial".
inline std::vector<std::string> partial_leftovers(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".partial") != std::string::npos) found.push_back(name);
  }
  return found;
}

inline std::uint64_t bits(double value) { return std::bit_cast<std::uint64_t>(value); }

inline void expect_bit_identical(const std::vector<double>& expected, const std::vector<double>& actual,
                                 const std::string& what) {
  ASSERT_EQ(expected.size(), actual.size()) << what;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(bits(expected[i]), bits(actual[i]))
        << what << "[" << i << "]: expected " << expected[i] << ", got " << actual[i];
  }
}

inline void expect_tables_bit_identical(const Table& expected, const Table& actual, const std::string& what) {
  EXPECT_EQ(expected.columns, actual.columns) << what;
  expect_bit_identical(expected.t, actual.t, what + ".t");
  expect_bit_identical(expected.data, actual.data, what + ".data");
}

/// Runs `action`, expects a DataError whose file ends with `file_name` and whose line is
/// `line`, and whose message names both and contains every fragment. Returns the message.
inline std::string expect_data_error(const std::function<void()>& action, const std::string& file_name, int line,
                                     const std::vector<std::string>& fragments = {}) {
  try {
    action();
  } catch (const DataError& error) {
    const std::string message = error.what();
    EXPECT_TRUE(error.file().ends_with(file_name)) << "file " << error.file() << " in: " << message;
    EXPECT_EQ(error.line(), line) << message;
    EXPECT_NE(message.find(file_name), std::string::npos) << message;
    if (line > 0) {
      EXPECT_NE(message.find(file_name + ":" + std::to_string(line) + ":"), std::string::npos) << message;
    }
    for (const auto& fragment : fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos) << "missing '" << fragment << "' in: " << message;
    }
    return message;
  } catch (const std::exception& error) {
    ADD_FAILURE() << "expected DataError, got: " << error.what();
    return {};
  }
  ADD_FAILURE() << "expected DataError, nothing was thrown";
  return {};
}

inline SensorSeries make_series(const std::string& name, SensorKind kind, double rate, const std::string& frame,
                                std::size_t rows, double phase) {
  SensorSeries series;
  series.info.name = name;
  series.info.kind = kind;
  series.info.rate_hz = rate;
  series.info.frame = frame;
  const std::size_t cols = columns_for(kind).size();
  series.info.noise_std.assign(cols, 0.0);
  series.info.reported_std.assign(cols, 0.0);
  for (std::size_t c = 0; c < cols; ++c) {
    series.info.noise_std[c] = 1e-4 * static_cast<double>(c + 1);
    series.info.reported_std[c] = 0.1 / static_cast<double>(c + 3);
  }
  series.table.columns = columns_for(kind);
  series.table.reserve(rows);
  std::vector<double> values(cols);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      values[c] = phase + static_cast<double>(r) / 3.0 - static_cast<double>(c) * 0.7;
    }
    series.table.append(static_cast<double>(r) / rate, values.data());
  }
  return series;
}

/// A log with every sensor kind, truth, events, mission facts and awkward numbers.
inline MeasurementLog make_sample_log() {
  MeasurementLog log;
  log.manifest.scenario = "paper";
  log.manifest.seed = 18446744073709551615ull;  // the largest seed must survive
  log.manifest.navtune_version = "0.1.0";
  log.manifest.duration = 312.5;
  log.manifest.mission = {{"surfacings", "3"}, {"overhead_s", "80"}, {"note", "a: b # c \"q\""}};

  SensorSeries imu = make_series("imu", SensorKind::Imu, 50, "base_link", 40, 0.0);
  imu.info.parameters = {{"gyroscope_noise_density", 0.0003394}, {"accelerometer_random_walk", 1e-300}};
  // Awkward values: shortest forms needing 17 digits, subnormals, extremes, negative zero.
  const std::vector<double> awkward = {0.1,
                                       1e-300,
                                       -0.0,
                                       123456.789,
                                       0.30000000000000004,
                                       1.0 / 3.0,
                                       5e-324,
                                       2.2250738585072014e-308,
                                       1.7976931348623157e308,
                                       -9007199254740993.0};
  imu.table.append(1000.0, awkward.data());  // a row of 9 of them, t after the others
  SensorSeries dvl = make_series("dvl", SensorKind::Dvl, 5, "base_link", 10, 1.5);
  dvl.info.file = "dvl_bottom_track.csv";
  dvl.table.append(1000.0, awkward.data() + 7);  // the last three awkward values
  SensorSeries depth = make_series("depth", SensorKind::Depth, 10, "world", 12, -3.0);
  SensorSeries usbl = make_series("usbl", SensorKind::Usbl, 1, "world", 5, 100.25);
  usbl.info.reported_std = {};  // a device that reports nothing
  SensorSeries fix = make_series("gps_fix", SensorKind::SurfaceFix, 0.5, "world", 3, 7.0);
  fix.info.rate_hz = 0.0;  // unknown rate: omitted from the manifest
  log.sensors = {imu, dvl, depth, usbl, fix};

  Table truth;
  truth.columns.assign(kStateNames.begin(), kStateNames.end());
  std::vector<double> state(kStateSize);
  for (int r = 0; r < 20; ++r) {
    for (int c = 0; c < kStateSize; ++c) state[c] = 0.1 * r + 0.01 * c - 1.0 / (c + 1.0);
    truth.append(0.05 * r, state.data());
  }
  state.assign(kStateSize, -0.0);
  state[0] = 123456.789;
  state[1] = 1e-300;
  truth.append(0.05 * 20, state.data());
  log.truth = truth;

  log.events = {{"usbl_stuck", "usbl", 10.0, 25.5},
                {"surfacing", "vehicle", 100.1, 100.1},
                {"dvl_lock_lost", "dvl", 0.30000000000000004, 1e21}};
  for (const auto& sensor : log.sensors) log.manifest.sensors.push_back(sensor.info);
  return log;
}

}  // namespace navtune::log::testing
