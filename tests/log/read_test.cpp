// read_log on hand-written directories: real recorded data must read, and every malformation
// must be reported with the file, the line and the column or key at fault.
#include "log/log_test_support.hpp"

#include <sys/stat.h>

namespace navtune::log::testing {
namespace {

// Line numbers of the base manifest, used by the expectations below.
const std::string kBaseManifest =
    "format: navtune-log/1\n"              // 1
    "scenario: pool test\n"                // 2
    "sensors:\n"                           // 3
    "  - name: dvl\n"                      // 4
    "    kind: dvl\n"                      // 5
    "    rate: 5\n"                        // 6
    "    noise_std: [0.01, 0.01, 0.02]\n"  // 7
    "  - name: depth\n"                    // 8
    "    kind: depth\n";                   // 9

const std::string kBaseDvl =
    "t,vx,vy,vz\n"        // 1
    "0,0.1,0,0\n"         // 2
    "0.2,0.1,0.01,0\n"    // 3
    "0.4,0.12,0.01,0\n";  // 4

const std::string kBaseDepth = "t,z\n0,-1\n0.1,-1.5\n";

class ReadLogTest : public ::testing::Test {
 protected:
  void SetUp() override { write_base(); }

  void write_base(const std::string& manifest = kBaseManifest, const std::string& dvl = kBaseDvl) {
    write_text(dir() / "manifest.yaml", manifest);
    write_text(dir() / "dvl.csv", dvl);
    write_text(dir() / "depth.csv", kBaseDepth);
  }

  void replace_in_manifest(const std::string& from, const std::string& to) {
    std::string manifest = kBaseManifest;
    const auto at = manifest.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    manifest.replace(at, from.size(), to);
    write_text(dir() / "manifest.yaml", manifest);
  }

  std::string read_error(const std::string& file, int line, const std::vector<std::string>& fragments = {}) {
    return expect_data_error([&] { read_log(dir()); }, file, line, fragments);
  }

  const fs::path& dir() const { return temp_.path(); }

 private:
  TempDir temp_;
};

TEST_F(ReadLogTest, TheBaseLogReads) {
  const MeasurementLog log = read_log(dir());
  EXPECT_EQ(log.manifest.scenario, "pool test");
  EXPECT_FALSE(log.manifest.seed.has_value());
  ASSERT_EQ(log.sensors.size(), 2u);
  EXPECT_EQ(log.sensors[0].info.name, "dvl");
  EXPECT_EQ(log.sensors[0].info.file, "dvl.csv");
  EXPECT_EQ(log.sensors[0].info.rate_hz, 5.0);
  EXPECT_EQ(log.sensors[0].info.noise_std, (std::vector<double>{0.01, 0.01, 0.02}));
  EXPECT_TRUE(log.sensors[0].info.reported_std.empty());
  EXPECT_EQ(log.sensors[0].table.rows(), 3u);
  EXPECT_EQ(log.sensors[0].table.at(2, 0), 0.12);
  EXPECT_EQ(log.sensors[1].info.rate_hz, 0.0);
  EXPECT_EQ(log.sensors[1].table.at(1, 0), -1.5);
  EXPECT_FALSE(log.truth.has_value());
  EXPECT_TRUE(log.events.empty());
}

TEST_F(ReadLogTest, HandWrittenRealDataWithCrlfSpacesAndNoTrailingNewlineReads) {
  write_text(dir() / "manifest.yaml",
             "format: navtune-log/1\r\n"
             "scenario: harbour survey 2023-06-14\r\n"
             "duration: 1.5\r\n"
             "mission:\r\n"
             "  operator: jane\r\n"
             "sensors:\r\n"
             "  - name: ins\r\n"
             "    kind: imu\r\n"
             "    file: raw/ins_export.csv\r\n"
             "    frame: base_link\r\n"
             "    noise_std: [1e-4, 1e-4, 2e-4, 0.001, 0.001, 0.001, 0.02, 0.02, 0.02]\r\n"
             "    parameters: {gyroscope_noise_density: 3.394e-4}\r\n"
             "  - name: fix\r\n"
             "    kind: surface_fix\r\n"
             "    rate: 1\r\n");
  fs::create_directories(dir() / "raw");
  write_text(dir() / "raw/ins_export.csv",
             "\xEF\xBB\xBF t , roll,pitch ,yaw,wx,wy,wz,ax,ay,az\r\n"
             "0.0, 0.1 ,-0.2, 1.5E-3 ,0,0,0, +0.5 ,0,9.81\r\n"
             "0.5,0.1,-0.2,1.5e-3,0,0,0,0.5,0,9.81\r\n"
             "0.5,\t0.1,-0.2,1.5e-3,0,0,0,0.5,0,9.80665");  // equal stamps, no final newline
  write_text(dir() / "fix.csv", "t,x,y\r\n10,100.5,-20.25\r\n\r\n\r\n");
  std::error_code ignored;
  fs::remove(dir() / "dvl.csv", ignored);
  fs::remove(dir() / "depth.csv", ignored);

  const MeasurementLog log = read_log(dir());
  EXPECT_EQ(log.manifest.scenario, "harbour survey 2023-06-14");
  EXPECT_EQ(log.manifest.mission.at("operator"), "jane");
  EXPECT_FALSE(log.manifest.seed.has_value());
  ASSERT_EQ(log.sensors.size(), 2u);
  const SensorSeries* ins = log.find("ins");
  ASSERT_NE(ins, nullptr);
  EXPECT_EQ(ins->info.file, "raw/ins_export.csv");
  EXPECT_EQ(ins->info.parameters.at("gyroscope_noise_density"), 3.394e-4);
  ASSERT_EQ(ins->table.rows(), 3u);
  EXPECT_EQ(ins->table.t, (std::vector<double>{0.0, 0.5, 0.5}));
  EXPECT_EQ(ins->table.at(0, 0), 0.1);
  EXPECT_EQ(ins->table.at(0, 2), 1.5e-3);
  EXPECT_EQ(ins->table.at(0, 6), 0.5);
  EXPECT_EQ(ins->table.at(2, 8), 9.80665);
  const SensorSeries* fix = log.find("fix");
  ASSERT_NE(fix, nullptr);
  ASSERT_EQ(fix->table.rows(), 1u);
  EXPECT_EQ(fix->table.at(0, 1), -20.25);
  EXPECT_FALSE(log.truth.has_value());
}

// --- CSV header -------------------------------------------------------------------------------

TEST_F(ReadLogTest, MissingColumnIsReported) {
  write_base(kBaseManifest, "t,vx,vy\n0,0.1,0\n");
  read_error("dvl.csv", 1, {"missing column 'vz'"});
}

TEST_F(ReadLogTest, ExtraColumnIsReported) {
  write_base(kBaseManifest, "t,vx,vy,vz,quality\n0,0.1,0,0,1\n");
  read_error("dvl.csv", 1, {"extra column 'quality'"});
}

TEST_F(ReadLogTest, MisnamedColumnIsReported) {
  write_base(kBaseManifest, "t,vx,v_y,vz\n0,0.1,0,0\n");
  read_error("dvl.csv", 1, {"expected 'vy'", "found 'v_y'"});
}

TEST_F(ReadLogTest, EmptyFileIsReported) {
  write_base(kBaseManifest, "");
  read_error("dvl.csv", 1, {"empty file", "t,vx,vy,vz"});
}

// --- CSV rows ---------------------------------------------------------------------------------

TEST_F(ReadLogTest, ShortRowIsReported) {
  write_base(kBaseManifest, "t,vx,vy,vz\n0,0.1,0,0\n0.2,0.1,0.01\n");
  read_error("dvl.csv", 3, {"expected 4 fields", "found 3"});
}

TEST_F(ReadLogTest, LongRowIsReported) {
  write_base(kBaseManifest, "t,vx,vy,vz\n0,0.1,0,0,7\n");
  read_error("dvl.csv", 2, {"expected 4 fields", "found 5"});
}

TEST_F(ReadLogTest, NonNumericFieldIsReported) {
  write_base(kBaseManifest, "t,vx,vy,vz\n0,0.1,0,0\n0.2,0.1,abc,0\n");
  read_error("dvl.csv", 3, {"column 'vy'", "'abc' is not a number"});
}

TEST_F(ReadLogTest, TrailingGarbageInAFieldIsReported) {
  write_base(kBaseManifest, "t,vx,vy,vz\n0,1.0abc,0,0\n");
  read_error("dvl.csv", 2, {"column 'vx'", "'1.0abc'"});
}

TEST_F(ReadLogTest, NanIsReported) {
  write_base(kBaseManifest, "t,vx,vy,vz\n0,0.1,0,0\n0.2,0.1,0,nan\n");
  read_error("dvl.csv", 3, {"column 'vz'", "not finite"});
}

TEST_F(ReadLogTest, InfinityIsReported) {
  write_base(kBaseManifest, "t,vx,vy,vz\n0,-inf,0,0\n");
  read_error("dvl.csv", 2, {"column 'vx'", "not finite"});
}

TEST_F(ReadLogTest, OverflowingNumberIsReported) {
  write_base(kBaseManifest, "t,vx,vy,vz\n0,1e400,0,0\n");
  read_error("dvl.csv", 2, {"column 'vx'", "out of the range"});
}

TEST_F(ReadLogTest, EmptyFieldIsReported) {
  write_base(kBaseManifest, "t,vx,vy,vz\n0,0.1,0,0\n0.2,0.1,0,0\n0.4, ,0,0\n");
  read_error("dvl.csv", 4, {"column 'vx'", "empty field"});
}

TEST_F(ReadLogTest, EmptyTimeIsReported) {
  write_base(kBaseManifest, "t,vx,vy,vz\n,0.1,0,0\n");
  read_error("dvl.csv", 2, {"column 't'", "empty field"});
}

TEST_F(ReadLogTest, TimeGoingBackwardsIsReported) {
  write_base(kBaseManifest, "t,vx,vy,vz\n0,0.1,0,0\n0.4,0.1,0,0\n0.2,0.1,0,0\n");
  read_error("dvl.csv", 4, {"time goes backwards", "0.2", "0.4"});
}

TEST_F(ReadLogTest, BlankLineInTheMiddleIsReported) {
  write_base(kBaseManifest, "t,vx,vy,vz\n0,0.1,0,0\n\n0.4,0.1,0,0\n");
  read_error("dvl.csv", 3, {"blank line"});
}

TEST_F(ReadLogTest, TrailingBlankLinesAreAllowed) {
  write_base(kBaseManifest, "t,vx,vy,vz\n0,0.1,0,0\n\n  \n\n");
  EXPECT_EQ(read_log(dir()).sensors[0].table.rows(), 1u);
}

// --- manifest ---------------------------------------------------------------------------------

TEST_F(ReadLogTest, MissingManifestIsReported) {
  fs::remove(dir() / "manifest.yaml");
  read_error("manifest.yaml", 0, {"missing manifest"});
}

// A FIFO would block the read forever: a manifest or a sensor file that is one is refused by what
// it is, before it is opened (a directory in place of the manifest too).
TEST_F(ReadLogTest, AFifoOrDirectoryInPlaceOfAFileIsReportedAsSuch) {
  fs::remove(dir() / "dvl.csv");
  ASSERT_EQ(mkfifo((dir() / "dvl.csv").c_str(), 0600), 0);
  read_error("manifest.yaml", 4, {"'dvl.csv'", "is a FIFO; expected a regular file"});  // its file: key
  fs::remove(dir() / "manifest.yaml");
  ASSERT_EQ(mkfifo((dir() / "manifest.yaml").c_str(), 0600), 0);
  read_error("manifest.yaml", 0, {"a FIFO; expected a regular file"});
  fs::remove(dir() / "manifest.yaml");
  fs::create_directory(dir() / "manifest.yaml");
  read_error("manifest.yaml", 0, {"a directory; expected a file"});
}

TEST_F(ReadLogTest, MissingDirectoryIsReported) {
  expect_data_error([&] { read_log(dir() / "nowhere"); }, "nowhere", 0, {"does not exist"});
}

TEST_F(ReadLogTest, UnknownSensorKindIsReported) {
  replace_in_manifest("kind: dvl", "kind: gps");
  read_error("manifest.yaml", 5, {"'kind'", "unknown sensor kind 'gps'", "sensor 'dvl'"});
}

TEST_F(ReadLogTest, UnknownSensorKeyIsReported) {
  replace_in_manifest("rate: 5", "rat: 5");
  read_error("manifest.yaml", 6, {"unknown key 'rat'", "sensor 'dvl'"});
}

TEST_F(ReadLogTest, UnknownTopLevelKeyIsReported) {
  replace_in_manifest("scenario: pool test", "scenaro: pool test");
  read_error("manifest.yaml", 2, {"unknown key 'scenaro'"});
}

TEST_F(ReadLogTest, DuplicateKeyIsReported) {
  replace_in_manifest("    rate: 5\n", "    rate: 5\n    rate: 6\n");
  read_error("manifest.yaml", 7, {"duplicate key 'rate'", "line 6"});
}

TEST_F(ReadLogTest, ListedFileMissingIsReported) {
  fs::remove(dir() / "depth.csv");
  read_error("manifest.yaml", 8, {"sensor 'depth'", "'depth.csv' does not exist"});
}

TEST_F(ReadLogTest, ExplicitFileMissingIsReportedAtItsLine) {
  replace_in_manifest("    kind: depth\n", "    kind: depth\n    file: pressure.csv\n");
  read_error("manifest.yaml", 10, {"'file'", "'pressure.csv' does not exist"});
}

TEST_F(ReadLogTest, FileOutsideTheLogIsReported) {
  replace_in_manifest("    kind: depth\n", "    kind: depth\n    file: ../depth.csv\n");
  read_error("manifest.yaml", 10, {"'file'", "../depth.csv"});
}

TEST_F(ReadLogTest, WrongNoiseStdLengthIsReported) {
  replace_in_manifest("[0.01, 0.01, 0.02]", "[0.01, 0.02]");
  read_error("manifest.yaml", 7, {"'noise_std'", "2 values", "3 columns"});
}

TEST_F(ReadLogTest, NonNumericNoiseStdIsReported) {
  replace_in_manifest("[0.01, 0.01, 0.02]", "[0.01, lots, 0.02]");
  read_error("manifest.yaml", 7, {"'noise_std' element 2", "'lots' is not a number"});
}

TEST_F(ReadLogTest, MissingRequiredKeysAreReported) {
  replace_in_manifest("    kind: depth\n", "");
  read_error("manifest.yaml", 8, {"sensor 'depth'", "missing required key 'kind'"});
}

TEST_F(ReadLogTest, MissingFormatIsReported) {
  replace_in_manifest("format: navtune-log/1\n", "");
  read_error("manifest.yaml", 1, {"missing required key 'format'"});
}

TEST_F(ReadLogTest, UnsupportedFormatIsReported) {
  replace_in_manifest("navtune-log/1", "navtune-log/2");
  read_error("manifest.yaml", 1, {"'format'", "navtune-log/2"});
}

TEST_F(ReadLogTest, MissingSensorsIsReported) {
  write_text(dir() / "manifest.yaml", "format: navtune-log/1\nscenario: x\n");
  read_error("manifest.yaml", 1, {"missing required key 'sensors'"});
}

TEST_F(ReadLogTest, DuplicateSensorNameIsReported) {
  replace_in_manifest("  - name: depth\n", "  - name: dvl\n");
  read_error("manifest.yaml", 8, {"duplicate sensor name 'dvl'", "line 4"});
}

TEST_F(ReadLogTest, NonPositiveRateIsReported) {
  replace_in_manifest("rate: 5", "rate: 0");
  read_error("manifest.yaml", 6, {"'rate'", "> 0"});
}

TEST_F(ReadLogTest, WrongTypesAreReported) {
  replace_in_manifest("rate: 5", "rate: fast");
  read_error("manifest.yaml", 6, {"'rate'", "'fast' is not a number"});
  replace_in_manifest("rate: 5", "rate: [5]");
  read_error("manifest.yaml", 6, {"'rate'", "expected a number, found a list"});
  replace_in_manifest("scenario: pool test", "scenario: {a: b}");
  read_error("manifest.yaml", 2, {"'scenario'", "expected a string"});
  replace_in_manifest("scenario: pool test", "seed: -4");
  read_error("manifest.yaml", 2, {"'seed'", "non-negative integer"});
  replace_in_manifest("  - name: dvl\n", "  - name: [dvl]\n");
  read_error("manifest.yaml", 4, {"'name'", "expected a string"});
}

TEST_F(ReadLogTest, ColumnsContradictingTheKindAreReported) {
  replace_in_manifest("    rate: 5\n", "    rate: 5\n    columns: [vx, vy]\n");
  read_error("manifest.yaml", 7, {"'columns'", "[vx, vy, vz]"});
}

TEST_F(ReadLogTest, YamlSyntaxErrorIsReportedWithItsLine) {
  replace_in_manifest("    noise_std: [0.01, 0.01, 0.02]\n", "    noise_std: [0.01, 0.01\n");
  const std::string message = read_error("manifest.yaml", 8, {"invalid YAML"});
  (void)message;
}

// --- truth and events -------------------------------------------------------------------------

TEST_F(ReadLogTest, TruthWithAWrongHeaderIsReported) {
  write_text(dir() / "truth.csv", "t,x,y,z,roll,pitch,yaw,vx,vy,vz,vroll,vpitch,vyaw,ax,ay\n");
  read_error("truth.csv", 1, {"missing column 'az'"});
}

TEST_F(ReadLogTest, TruthAndEventsAreReadWhenPresent) {
  write_text(dir() / "truth.csv",
             "t,x,y,z,roll,pitch,yaw,vx,vy,vz,vroll,vpitch,vyaw,ax,ay,az\n"
             "0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15\n");
  write_text(dir() / "truth_events.csv", "kind,sensor,t_start,t_end\nusbl_dropout, usbl ,3,4\nsurfacing,vehicle,5,5\n");
  const MeasurementLog log = read_log(dir());
  ASSERT_TRUE(log.truth.has_value());
  EXPECT_EQ(log.truth->rows(), 1u);
  EXPECT_EQ(log.truth->at(0, 14), 15.0);
  ASSERT_EQ(log.events.size(), 2u);
  EXPECT_EQ(log.events[0].kind, "usbl_dropout");
  EXPECT_EQ(log.events[0].sensor, "usbl");
  EXPECT_EQ(log.events[1].t_end, 5.0);
}

TEST_F(ReadLogTest, EventEndingBeforeItStartsIsReported) {
  write_text(dir() / "truth_events.csv", "kind,sensor,t_start,t_end\nusbl_stuck,usbl,10,9\n");
  read_error("truth_events.csv", 2, {"'t_end'", "before t_start"});
}

TEST_F(ReadLogTest, EventWithAnEmptyKindIsReported) {
  write_text(dir() / "truth_events.csv", "kind,sensor,t_start,t_end\n,usbl,10,11\n");
  read_error("truth_events.csv", 2, {"column 'kind'", "empty"});
}

TEST_F(ReadLogTest, NamedTruthFileMustExist) {
  replace_in_manifest("scenario: pool test\n", "scenario: pool test\ntruth: ground_truth.csv\n");
  read_error("manifest.yaml", 3, {"'truth'", "'ground_truth.csv' does not exist"});
}

}  // namespace
}  // namespace navtune::log::testing
