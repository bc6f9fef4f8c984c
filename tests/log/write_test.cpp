// write_log is atomic: it either leaves a complete log at `dir` or leaves `dir` as it was, and
// never leaves temporary siblings behind.
#include "log/log_test_support.hpp"

#include <cmath>
#include <limits>

namespace navtune::log::testing {
namespace {

std::string io_error_message(const std::function<void()>& action) {
  try {
    action();
  } catch (const IoError& error) {
    return error.what();
  } catch (const std::exception& error) {
    ADD_FAILURE() << "expected IoError, got: " << error.what();
    return {};
  }
  ADD_FAILURE() << "expected IoError, nothing was thrown";
  return {};
}

TEST(WriteLogTest, RefusesANonEmptyDirectoryWithoutOverwriteAndLeavesItUntouched) {
  TempDir temp;
  const fs::path target = temp / "log";
  fs::create_directories(target);
  write_text(target / "keep.txt", "precious\n");

  const std::string message = io_error_message([&] { write_log(make_sample_log(), target); });
  EXPECT_NE(message.find(target.string()), std::string::npos) << message;
  EXPECT_NE(message.find("not empty"), std::string::npos) << message;
  EXPECT_EQ(list_files(target), std::vector<std::string>{"keep.txt"});
  EXPECT_EQ(read_text(target / "keep.txt"), "precious\n");
  EXPECT_TRUE(partial_leftovers(temp.path()).empty());
}

TEST(WriteLogTest, RefusesAnExistingLogWithoutOverwrite) {
  TempDir temp;
  const fs::path target = temp / "log";
  write_log(make_sample_log(), target);
  const std::string before = read_text(target / "imu.csv");

  MeasurementLog other = make_sample_log();
  other.sensors.resize(1);
  other.manifest.sensors.resize(1);
  other.sensors[0].table.t.assign(other.sensors[0].table.rows(), 0.0);
  EXPECT_THROW(write_log(other, target), IoError);
  EXPECT_EQ(read_text(target / "imu.csv"), before);
  EXPECT_EQ(list_files(target).size(), 8u);
  EXPECT_TRUE(partial_leftovers(temp.path()).empty());
}

TEST(WriteLogTest, OverwriteReplacesTheWholeLog) {
  TempDir temp;
  const fs::path target = temp / "log";
  write_log(make_sample_log(), target);

  MeasurementLog smaller;
  smaller.manifest.scenario = "second";
  smaller.sensors.push_back(make_series("depth", SensorKind::Depth, 10, "world", 4, 0.0));
  write_log(smaller, target, /*overwrite=*/true);

  // Files of the old log that the new one does not have must be gone, not merged.
  EXPECT_EQ(list_files(target), (std::vector<std::string>{"depth.csv", "manifest.yaml"}));
  EXPECT_EQ(read_log(target).manifest.scenario, "second");
  EXPECT_TRUE(partial_leftovers(temp.path()).empty());
}

TEST(WriteLogTest, AnEmptyExistingDirectoryIsFilled) {
  TempDir temp;
  const fs::path target = temp / "log";
  fs::create_directories(target);
  write_log(make_sample_log(), target);
  EXPECT_EQ(read_log(target).sensors.size(), 5u);
  EXPECT_TRUE(partial_leftovers(temp.path()).empty());
}

TEST(WriteLogTest, OverwriteRefusesADirectoryThatIsNotALog) {
  TempDir temp;
  const fs::path target = temp / "home";
  fs::create_directories(target);
  write_text(target / "thesis.tex", "years of work\n");
  const std::string message = io_error_message([&] { write_log(make_sample_log(), target, /*overwrite=*/true); });
  EXPECT_NE(message.find("manifest.yaml"), std::string::npos) << message;
  EXPECT_EQ(read_text(target / "thesis.tex"), "years of work\n");
  EXPECT_TRUE(partial_leftovers(temp.path()).empty());
}

TEST(WriteLogTest, RefusesAPathThatIsARegularFile) {
  TempDir temp;
  write_text(temp / "file", "x");
  EXPECT_THROW(write_log(make_sample_log(), temp / "file", true), IoError);
  EXPECT_EQ(read_text(temp / "file"), "x");
}

TEST(WriteLogTest, AFailureHalfwayLeavesNoDirectoryAndNoTemporarySibling) {
  TempDir temp;
  const fs::path target = temp / "log";
  MeasurementLog log = make_sample_log();
  // The file name is valid in form but too long for the file system: the first sensors are
  // written, then creating this one fails.
  log.sensors.back().info.file = std::string(300, 'f') + ".csv";
  log.manifest.sensors.back().file = log.sensors.back().info.file;

  const std::string message = io_error_message([&] { write_log(log, target); });
  EXPECT_NE(message.find(target.string()), std::string::npos) << message;
  EXPECT_NE(message.find("too long"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(partial_leftovers(temp.path()).empty());
}

TEST(WriteLogTest, AFailedOverwriteKeepsTheOldLog) {
  TempDir temp;
  const fs::path target = temp / "log";
  write_log(make_sample_log(), target);
  const std::string before = read_text(target / "manifest.yaml");

  MeasurementLog log = make_sample_log();
  log.sensors.back().info.file = std::string(300, 'f') + ".csv";
  log.manifest.sensors.back().file = log.sensors.back().info.file;
  EXPECT_THROW(write_log(log, target, /*overwrite=*/true), IoError);
  EXPECT_EQ(read_text(target / "manifest.yaml"), before);
  EXPECT_EQ(read_log(target).sensors.size(), 5u);
  EXPECT_TRUE(partial_leftovers(temp.path()).empty());
}

TEST(WriteLogTest, CreatesMissingParentsAndAcceptsATrailingSlash) {
  TempDir temp;
  const fs::path target = temp / "runs/2024/log/";
  write_log(make_sample_log(), target);
  EXPECT_TRUE(fs::exists(temp / "runs/2024/log/manifest.yaml"));
  EXPECT_TRUE(partial_leftovers(temp / "runs/2024").empty());
}

TEST(WriteLogTest, RejectsDataTheReaderWouldRejectBeforeTouchingTheDisk) {
  TempDir temp;
  const fs::path target = temp / "log";
  const auto expect_invalid = [&](MeasurementLog log, const std::string& fragment) {
    try {
      write_log(log, target);
      ADD_FAILURE() << "expected InvalidArgument mentioning " << fragment;
    } catch (const InvalidArgument& error) {
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
    }
    EXPECT_FALSE(fs::exists(target)) << fragment;
    EXPECT_TRUE(partial_leftovers(temp.path()).empty()) << fragment;
  };

  MeasurementLog nan_value = make_sample_log();
  nan_value.sensors[1].table.data[4] = std::numeric_limits<double>::quiet_NaN();
  expect_invalid(nan_value, "'vy'");

  MeasurementLog infinite_truth = make_sample_log();
  infinite_truth.truth->data[0] = std::numeric_limits<double>::infinity();
  expect_invalid(infinite_truth, "truth");

  MeasurementLog backwards = make_sample_log();
  backwards.sensors[2].table.t[3] = -1.0;
  expect_invalid(backwards, "goes backwards");

  MeasurementLog duplicate = make_sample_log();
  duplicate.sensors[1].info.name = "imu";
  duplicate.manifest.sensors.clear();
  expect_invalid(duplicate, "duplicate sensor name 'imu'");

  MeasurementLog wrong_columns = make_sample_log();
  wrong_columns.sensors[0].table.columns[0] = "phi";
  expect_invalid(wrong_columns, "columns");

  MeasurementLog wrong_noise = make_sample_log();
  wrong_noise.sensors[0].info.noise_std.pop_back();
  wrong_noise.manifest.sensors.clear();
  expect_invalid(wrong_noise, "noise_std");

  MeasurementLog escaping = make_sample_log();
  escaping.sensors[0].info.file = "../imu.csv";
  escaping.manifest.sensors.clear();
  expect_invalid(escaping, "../imu.csv");

  MeasurementLog comma_event = make_sample_log();
  comma_event.events[0].kind = "stuck,really";
  expect_invalid(comma_event, "stuck,really");

  MeasurementLog stale_manifest = make_sample_log();
  stale_manifest.sensors[0].info.rate_hz = 100;
  expect_invalid(stale_manifest, "differs");
}

TEST(WriteLogTest, TensOfThousandsOfRowsWriteAndReadBack) {
  TempDir temp;
  MeasurementLog log;
  log.sensors.push_back(make_series("imu", SensorKind::Imu, 50, "base_link", 30000, 0.25));
  write_log(log, temp / "log");
  const MeasurementLog read = read_log(temp / "log");
  ASSERT_EQ(read.sensors.size(), 1u);
  expect_tables_bit_identical(log.sensors[0].table, read.sensors[0].table, "imu");
}

}  // namespace
}  // namespace navtune::log::testing
