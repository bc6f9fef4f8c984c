// Writing then reading a log must give back exactly what was written, byte for byte and bit
// for bit.
#include "log/log_test_support.hpp"

#include <cmath>
#include <random>

namespace navtune::log::testing {
namespace {

TEST(SensorKindTest, NamesRoundTripAndUnknownNamesAreRejected) {
  for (SensorKind kind :
       {SensorKind::Imu, SensorKind::Dvl, SensorKind::Depth, SensorKind::Usbl, SensorKind::SurfaceFix}) {
    const auto parsed = sensor_kind_from_string(to_string(kind));
    ASSERT_TRUE(parsed.has_value()) << to_string(kind);
    EXPECT_EQ(*parsed, kind);
  }
  EXPECT_EQ(to_string(SensorKind::SurfaceFix), "surface_fix");
  EXPECT_FALSE(sensor_kind_from_string("IMU").has_value());
  EXPECT_FALSE(sensor_kind_from_string("gps").has_value());
  EXPECT_FALSE(sensor_kind_from_string("").has_value());
}

TEST(SensorKindTest, ColumnsMatchTheDocumentedLayout) {
  using Columns = std::vector<std::string>;
  EXPECT_EQ(columns_for(SensorKind::Imu), (Columns{"roll", "pitch", "yaw", "wx", "wy", "wz", "ax", "ay", "az"}));
  EXPECT_EQ(columns_for(SensorKind::Dvl), (Columns{"vx", "vy", "vz"}));
  EXPECT_EQ(columns_for(SensorKind::Depth), (Columns{"z"}));
  EXPECT_EQ(columns_for(SensorKind::Usbl), (Columns{"x", "y", "z"}));
  EXPECT_EQ(columns_for(SensorKind::SurfaceFix), (Columns{"x", "y"}));
}

TEST(MeasurementLogTest, FindLooksUpSensorsByName) {
  const MeasurementLog log = make_sample_log();
  ASSERT_NE(log.find("usbl"), nullptr);
  EXPECT_EQ(log.find("usbl")->info.kind, SensorKind::Usbl);
  EXPECT_EQ(log.find("usbl"), &log.sensors[3]);
  EXPECT_EQ(log.find("nope"), nullptr);
}

TEST(RoundTripTest, AllKindsTruthAndEventsComeBackBitIdentical) {
  TempDir temp;
  const MeasurementLog original = make_sample_log();
  write_log(original, temp / "log");
  const MeasurementLog read = read_log(temp / "log");

  const Manifest& m = read.manifest;
  EXPECT_EQ(m.format, "navtune-log/1");
  EXPECT_EQ(m.scenario, "paper");
  ASSERT_TRUE(m.seed.has_value());
  EXPECT_EQ(*m.seed, 18446744073709551615ull);
  EXPECT_EQ(m.navtune_version, "0.1.0");
  EXPECT_EQ(bits(m.duration), bits(312.5));
  EXPECT_EQ(m.mission, original.manifest.mission);

  ASSERT_EQ(read.sensors.size(), original.sensors.size());
  ASSERT_EQ(m.sensors.size(), original.sensors.size());
  for (std::size_t i = 0; i < original.sensors.size(); ++i) {
    const SensorInfo& want = original.sensors[i].info;
    const SensorInfo& got = read.sensors[i].info;
    const std::string what = want.name;
    EXPECT_EQ(got.name, want.name);
    EXPECT_EQ(got.kind, want.kind) << what;
    EXPECT_EQ(got.file, want.file.empty() ? want.name + ".csv" : want.file) << what;
    EXPECT_EQ(bits(got.rate_hz), bits(want.rate_hz)) << what;
    EXPECT_EQ(got.frame, want.frame) << what;
    expect_bit_identical(want.noise_std, got.noise_std, what + ".noise_std");
    expect_bit_identical(want.reported_std, got.reported_std, what + ".reported_std");
    ASSERT_EQ(got.parameters.size(), want.parameters.size()) << what;
    for (const auto& [key, value] : want.parameters) {
      ASSERT_EQ(got.parameters.count(key), 1u) << what << " " << key;
      EXPECT_EQ(bits(got.parameters.at(key)), bits(value)) << what << " " << key;
    }
    expect_tables_bit_identical(original.sensors[i].table, read.sensors[i].table, what);
    EXPECT_EQ(m.sensors[i].name, want.name);  // manifest copy filled in the same order
  }
  // The awkward row really is in the file and really came back (-0.0 keeps its sign).
  const Table& imu = read.find("imu")->table;
  EXPECT_TRUE(std::signbit(imu.at(imu.rows() - 1, 2)));
  EXPECT_EQ(imu.at(imu.rows() - 1, 6), 5e-324);

  ASSERT_TRUE(read.truth.has_value());
  expect_tables_bit_identical(*original.truth, *read.truth, "truth");

  ASSERT_EQ(read.events.size(), original.events.size());
  for (std::size_t i = 0; i < original.events.size(); ++i) {
    EXPECT_EQ(read.events[i].kind, original.events[i].kind);
    EXPECT_EQ(read.events[i].sensor, original.events[i].sensor);
    EXPECT_EQ(bits(read.events[i].t_start), bits(original.events[i].t_start));
    EXPECT_EQ(bits(read.events[i].t_end), bits(original.events[i].t_end));
  }
}

TEST(RoundTripTest, RandomBitPatternsSurviveIncludingSubnormals) {
  std::mt19937_64 random(12345);
  SensorSeries imu;
  imu.info.name = "imu";
  imu.info.kind = SensorKind::Imu;
  imu.table.columns = columns_for(SensorKind::Imu);
  std::vector<double> values(imu.table.cols());
  for (int r = 0; r < 3000; ++r) {
    for (double& value : values) {
      do {
        value = std::bit_cast<double>(random());
      } while (!std::isfinite(value));
    }
    imu.table.append(r * 0.02, values.data());
  }
  MeasurementLog log;
  log.sensors.push_back(imu);

  TempDir temp;
  write_log(log, temp / "log");
  const MeasurementLog read = read_log(temp / "log");
  ASSERT_EQ(read.sensors.size(), 1u);
  expect_tables_bit_identical(imu.table, read.sensors[0].table, "imu");
  EXPECT_FALSE(read.truth.has_value());
  EXPECT_TRUE(read.events.empty());
  EXPECT_FALSE(fs::exists(temp / "log" / "truth.csv"));
  EXPECT_FALSE(fs::exists(temp / "log" / "truth_events.csv"));
}

TEST(RoundTripTest, WritingTheSameLogTwiceGivesByteIdenticalFiles) {
  TempDir temp;
  const MeasurementLog log = make_sample_log();
  write_log(log, temp / "first");
  write_log(log, temp / "second");
  // Writing what was read back must also reproduce the files exactly.
  write_log(read_log(temp / "first"), temp / "third");

  const auto files = list_files(temp / "first");
  EXPECT_EQ(files, (std::vector<std::string>{"depth.csv", "dvl_bottom_track.csv", "gps_fix.csv", "imu.csv",
                                             "manifest.yaml", "truth.csv", "truth_events.csv", "usbl.csv"}));
  EXPECT_EQ(list_files(temp / "second"), files);
  EXPECT_EQ(list_files(temp / "third"), files);
  for (const auto& file : files) {
    const std::string first = read_text(temp / "first" / file);
    EXPECT_FALSE(first.empty()) << file;
    EXPECT_EQ(first, read_text(temp / "second" / file)) << file;
    EXPECT_EQ(first, read_text(temp / "third" / file)) << file;
  }
}

TEST(RoundTripTest, FilesUseTheDocumentedHeadersAndShortestNumbers) {
  TempDir temp;
  write_log(make_sample_log(), temp / "log");
  const std::string imu = read_text(temp / "log" / "imu.csv");
  EXPECT_EQ(imu.substr(0, imu.find('\n')), "t,roll,pitch,yaw,wx,wy,wz,ax,ay,az");
  EXPECT_NE(imu.find("\n1000,0.1,1e-300,-0,123456.789,0.30000000000000004,0.3333333333333333,"
                     "5e-324,2.2250738585072014e-308,1.7976931348623157e+308\n"),
            std::string::npos)
      << imu;
  EXPECT_EQ(imu.find('\r'), std::string::npos);
  EXPECT_EQ(imu.back(), '\n');

  const std::string truth = read_text(temp / "log" / "truth.csv");
  EXPECT_EQ(truth.substr(0, truth.find('\n')), "t,x,y,z,roll,pitch,yaw,vx,vy,vz,vroll,vpitch,vyaw,ax,ay,az");
  const std::string events = read_text(temp / "log" / "truth_events.csv");
  EXPECT_EQ(events,
            "kind,sensor,t_start,t_end\nusbl_stuck,usbl,10,25.5\nsurfacing,vehicle,100.1,100.1\n"
            "dvl_lock_lost,dvl,0.30000000000000004,1e+21\n");
}

TEST(RoundTripTest, ManifestHasAStableReadableLayout) {
  TempDir temp;
  write_log(make_sample_log(), temp / "log");
  const std::string manifest = read_text(temp / "log" / "manifest.yaml");
  const std::string expected_start =
      "format: navtune-log/1\n"
      "scenario: paper\n"
      "seed: 18446744073709551615\n"
      "navtune_version: 0.1.0\n"
      "duration: 312.5\n"
      "truth: truth.csv\n"
      "events: truth_events.csv\n"
      "mission:\n"
      "  note: \"a: b # c \\\"q\\\"\"\n"
      "  overhead_s: \"80\"\n"
      "  surfacings: \"3\"\n"
      "sensors:\n"
      "  - name: imu\n"
      "    kind: imu\n"
      "    file: imu.csv\n"
      "    rate: 50\n"
      "    frame: base_link\n"
      "    columns: [roll, pitch, yaw, wx, wy, wz, ax, ay, az]\n"
      "    noise_std: [1e-04, 2e-04, ";
  EXPECT_EQ(manifest.substr(0, expected_start.size()), expected_start) << manifest;
  EXPECT_NE(manifest.find("    parameters:\n      accelerometer_random_walk: 1e-300\n"
                          "      gyroscope_noise_density: 0.0003394\n"),
            std::string::npos)
      << manifest;
  // Unknown rate is omitted rather than written as an invalid 0.
  const std::string fix = manifest.substr(manifest.find("  - name: gps_fix"));
  EXPECT_EQ(fix.find("rate:"), std::string::npos) << fix;
}

TEST(RoundTripTest, StringsNeedingQuotesSurvive) {
  MeasurementLog log;
  log.manifest.scenario = "pool: test #2 \"quoted\"\tand\\slash\nnext line";
  log.manifest.navtune_version = "yes";
  log.manifest.mission = {{"odd key: with colon", "- dash"}, {"empty", ""}, {"n", "null"}};
  SensorSeries depth;
  depth.info.name = "true";
  depth.info.kind = SensorKind::Depth;
  depth.info.frame = "123";
  depth.info.parameters = {{"1.5", 2.0}};
  depth.table.columns = columns_for(SensorKind::Depth);
  log.sensors.push_back(depth);

  TempDir temp;
  write_log(log, temp / "log");
  const MeasurementLog read = read_log(temp / "log");
  EXPECT_EQ(read.manifest.scenario, log.manifest.scenario);
  EXPECT_EQ(read.manifest.navtune_version, "yes");
  EXPECT_EQ(read.manifest.mission, log.manifest.mission);
  ASSERT_EQ(read.sensors.size(), 1u);
  EXPECT_EQ(read.sensors[0].info.name, "true");
  EXPECT_EQ(read.sensors[0].info.file, "true.csv");
  EXPECT_EQ(read.sensors[0].info.frame, "123");
  EXPECT_EQ(read.sensors[0].info.parameters, depth.info.parameters);
  EXPECT_EQ(read.sensors[0].table.rows(), 0u);
  const std::string manifest = read_text(temp / "log" / "manifest.yaml");
  EXPECT_NE(manifest.find("navtune_version: \"yes\"\n"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("frame: \"123\"\n"), std::string::npos) << manifest;
}

TEST(RoundTripTest, EmptyVersionIsWrittenAsThisNavtuneVersion) {
  MeasurementLog log;
  TempDir temp;
  write_log(log, temp / "log");
  const MeasurementLog read = read_log(temp / "log");
  EXPECT_FALSE(read.manifest.navtune_version.empty());
  EXPECT_FALSE(read.manifest.seed.has_value());
  EXPECT_TRUE(read.sensors.empty());
  EXPECT_NE(read_text(temp / "log" / "manifest.yaml").find("sensors: []\n"), std::string::npos);
}

}  // namespace
}  // namespace navtune::log::testing
