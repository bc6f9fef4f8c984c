// What a recording adds to a log: message kinds, each sample's covariance, receive times and
// static transforms. Written logs read back bit for bit; malformed ones are refused with the
// file, the line and the key at fault.
#include "log/log_test_support.hpp"

namespace navtune::log::testing {
namespace {

TEST(RecordingKindsTest, EveryKindNameRoundTrips) {
  for (SensorKind kind : {SensorKind::Imu, SensorKind::Dvl, SensorKind::Depth, SensorKind::Usbl, SensorKind::SurfaceFix,
                          SensorKind::Odometry, SensorKind::Pose, SensorKind::Twist, SensorKind::Position}) {
    const auto parsed = sensor_kind_from_string(to_string(kind));
    ASSERT_TRUE(parsed.has_value()) << to_string(kind);
    EXPECT_EQ(*parsed, kind);
    EXPECT_NE(sensor_kind_names().find(std::string(to_string(kind))), std::string::npos);
  }
}

TEST(RecordingKindsTest, CovarianceColumnsAreEachBlocksUpperTriangle) {
  using Columns = std::vector<std::string>;
  EXPECT_EQ(covariance_columns_for(SensorKind::Depth), (Columns{"cov_z_z"}));
  EXPECT_EQ(covariance_columns_for(SensorKind::SurfaceFix), (Columns{"cov_x_x", "cov_x_y", "cov_y_y"}));
  // An IMU: three 3x3 blocks, never a cross term between orientation and rates.
  const Columns& imu = covariance_columns_for(SensorKind::Imu);
  ASSERT_EQ(imu.size(), 18u);
  EXPECT_EQ(imu[0], "cov_roll_roll");
  EXPECT_EQ(imu[1], "cov_roll_pitch");
  EXPECT_EQ(imu[5], "cov_yaw_yaw");
  EXPECT_EQ(imu[6], "cov_wx_wx");
  EXPECT_EQ(imu[17], "cov_az_az");
  // Odometry: pose 6x6 then twist 6x6, 21 entries each.
  const Columns& odom = covariance_columns_for(SensorKind::Odometry);
  ASSERT_EQ(odom.size(), 42u);
  EXPECT_EQ(odom[5], "cov_x_yaw");
  EXPECT_EQ(odom[20], "cov_yaw_yaw");
  EXPECT_EQ(odom[21], "cov_vx_vx");
  EXPECT_EQ(odom[41], "cov_wz_wz");
  for (SensorKind kind : {SensorKind::Pose, SensorKind::Twist}) EXPECT_EQ(covariance_columns_for(kind).size(), 21u);
}

TEST(RecordingKindsTest, TableColumnsAppendCovarianceThenReceiveTime) {
  SensorInfo info;
  info.kind = SensorKind::Depth;
  EXPECT_EQ(table_columns(info), (std::vector<std::string>{"z"}));
  info.per_sample_covariance = true;
  EXPECT_EQ(table_columns(info), (std::vector<std::string>{"z", "cov_z_z"}));
  info.receive_times = true;
  EXPECT_EQ(table_columns(info), (std::vector<std::string>{"z", "cov_z_z", "t_receive"}));
}

MeasurementLog recorded_log() {
  MeasurementLog log;
  log.manifest.scenario = "a recording";
  SensorSeries odom;
  odom.info.name = "wheels";
  odom.info.kind = SensorKind::Odometry;
  odom.info.frame = "odom";
  odom.info.child_frame = "base_link";
  odom.info.per_sample_covariance = true;
  odom.info.receive_times = true;
  odom.table.columns = table_columns(odom.info);
  std::vector<double> row(odom.table.cols());
  for (int r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < row.size(); ++c) row[c] = 0.25 * r + 1e-3 * static_cast<double>(c) - 0.01;
    row.back() = 0.1 * r + 0.02;  // t_receive after the stamp
    odom.table.append(0.1 * r, row.data());
  }
  log.sensors.push_back(odom);
  FrameTransform mount;
  mount.parent = "base_link";
  mount.child = "imu_link";
  mount.translation = {0.0, -0.3, 0.52};
  mount.rotation = {0.5, -0.5, -0.5, 0.5};
  log.manifest.transforms.push_back(mount);
  return log;
}

TEST(RecordingFieldsTest, WrittenLogReadsBackBitIdentical) {
  TempDir temp;
  const MeasurementLog original = recorded_log();
  write_log(original, temp / "log");
  const MeasurementLog read = read_log(temp / "log");
  ASSERT_EQ(read.sensors.size(), 1u);
  const SensorInfo& info = read.sensors[0].info;
  EXPECT_EQ(info.kind, SensorKind::Odometry);
  EXPECT_EQ(info.frame, "odom");
  EXPECT_EQ(info.child_frame, "base_link");
  EXPECT_TRUE(info.per_sample_covariance);
  EXPECT_TRUE(info.receive_times);
  expect_tables_bit_identical(original.sensors[0].table, read.sensors[0].table, "wheels");
  ASSERT_EQ(read.manifest.transforms.size(), 1u);
  const FrameTransform& t = read.manifest.transforms[0];
  EXPECT_EQ(t.parent, "base_link");
  EXPECT_EQ(t.child, "imu_link");
  EXPECT_EQ(t.translation, original.manifest.transforms[0].translation);
  EXPECT_EQ(t.rotation, original.manifest.transforms[0].rotation);
}

TEST(RecordingFieldsTest, WriterRefusesReceiveTimesGoingBackwardsAndBadTransforms) {
  TempDir temp;
  MeasurementLog log = recorded_log();
  SensorSeries& s = log.sensors[0];
  s.table.data[s.table.cols() * 2 - 1] = 1.0;  // row 1 received after row 2
  EXPECT_THROW(write_log(log, temp / "a"), InvalidArgument);
  log = recorded_log();
  log.manifest.transforms[0].rotation = {0.0, 0.0, 0.0, 2.0};
  EXPECT_THROW(write_log(log, temp / "b"), InvalidArgument);
  log = recorded_log();
  log.manifest.transforms[0].child = "base_link";
  EXPECT_THROW(write_log(log, temp / "c"), InvalidArgument);
  log = recorded_log();
  FrameTransform back = log.manifest.transforms[0];  // the mount's inverse: a loop of two frames
  std::swap(back.parent, back.child);
  log.manifest.transforms.push_back(back);
  EXPECT_THROW(write_log(log, temp / "d"), InvalidArgument);
  EXPECT_FALSE(fs::exists(temp / "a") || fs::exists(temp / "b") || fs::exists(temp / "c") || fs::exists(temp / "d"));
}

class RecordedLogReadTest : public ::testing::Test {
 protected:
  void write(const std::string& manifest, const std::string& csv) {
    write_text(temp_ / "manifest.yaml", manifest);
    write_text(temp_ / "depth.csv", csv);
  }
  std::string error(int line, const std::vector<std::string>& fragments, const std::string& file = "manifest.yaml") {
    return expect_data_error([&] { read_log(temp_.path()); }, file, line, fragments);
  }
  TempDir temp_;
};

const std::string kDepthManifest =
    "format: navtune-log/1\n"       // 1
    "sensors:\n"                    // 2
    "  - name: depth\n"             // 3
    "    kind: depth\n"             // 4
    "    covariance: per_sample\n"  // 5
    "    receive_time: true\n";     // 6

TEST_F(RecordedLogReadTest, HandWrittenRecordingReads) {
  write(kDepthManifest +
            "transforms:\n  - {parent: base_link, child: dvl, translation: [0, 0, -0.2], "
            "rotation: [0, 0, 0, 1]}\n",
        "t,z,cov_z_z,t_receive\n1,-2,0.01,1.05\n1.125,-2.1,0.01,1.2\n");
  const MeasurementLog log = read_log(temp_.path());
  ASSERT_EQ(log.sensors.size(), 1u);
  EXPECT_EQ(log.sensors[0].table.at(1, 2), 1.2);
  ASSERT_EQ(log.manifest.transforms.size(), 1u);
  EXPECT_EQ(log.manifest.transforms[0].translation[2], -0.2);
}

TEST_F(RecordedLogReadTest, ReceiveTimeGoingBackwardsIsReportedAtItsLine) {
  write(kDepthManifest, "t,z,cov_z_z,t_receive\n1,-2,0.01,1.3\n1.125,-2.1,0.01,1.2\n");
  error(3, {"t_receive goes backwards"}, "depth.csv");
}

TEST_F(RecordedLogReadTest, MissingCovarianceColumnIsReported) {
  write(kDepthManifest, "t,z,t_receive\n1,-2,1.05\n");
  expect_data_error([&] { read_log(temp_.path()); }, "depth.csv", 1, {"cov_z_z"});
}

TEST_F(RecordedLogReadTest, UnknownCovarianceModeIsReported) {
  std::string manifest = kDepthManifest;
  manifest.replace(manifest.find("per_sample"), 10, "diagonal");
  write(manifest, "t,z,cov_z_z,t_receive\n1,-2,0.01,1.05\n");
  error(5, {"'covariance'", "per_sample"});
}

TEST_F(RecordedLogReadTest, NonBooleanReceiveTimeIsReported) {
  std::string manifest = kDepthManifest;
  manifest.replace(manifest.find("true"), 4, "yes");
  write(manifest, "t,z,cov_z_z,t_receive\n1,-2,0.01,1.05\n");
  error(6, {"'receive_time'", "true or false"});
}

TEST_F(RecordedLogReadTest, TransformWithoutAUnitQuaternionIsReported) {
  write(kDepthManifest +
            "transforms:\n"                      // 7
            "  - parent: base_link\n"            // 8
            "    child: dvl\n"                   // 9
            "    translation: [0, 0, 0]\n"       // 10
            "    rotation: [0, 0, 0.5, 0.5]\n",  // 11
        "t,z,cov_z_z,t_receive\n1,-2,0.01,1.05\n");
  error(11, {"transform 1", "unit quaternion"});
}

TEST_F(RecordedLogReadTest, TransformMissingItsChildIsReported) {
  write(kDepthManifest + "transforms:\n  - {parent: base_link, translation: [0, 0, 0], rotation: [0, 0, 0, 1]}\n",
        "t,z,cov_z_z,t_receive\n1,-2,0.01,1.05\n");
  error(8, {"transform 1", "'child'"});
}

// The node's schedule runs over the receive times as well as the stamps, so a log's span counts
// both: receive times 4.1e9 s after the stamps are refused at the file that ends the span.
TEST_F(RecordedLogReadTest, ReceiveTimesBeyondTheSpanLimitAreReportedAtTheirFile) {
  write(kDepthManifest, "t,z,cov_z_z,t_receive\n1,-2,0.01,1.05\n1.125,-2.1,0.01,4100000000\n");
  error(3, {"its last row's t_receive = 4.1e+09", "a log spans at most"}, "depth.csv");
}

// tf2 holds a tree: a log's transforms with a loop, or a frame with two parents, are refused at the
// transform that breaks it (a log run would otherwise drop the closing transform unseen).
TEST_F(RecordedLogReadTest, TransformsThatAreNotATreeAreReportedAtTheBreakingOne) {
  const std::string csv = "t,z,cov_z_z,t_receive\n1,-2,0.01,1.05\n";
  const std::string head =
      kDepthManifest +
      "transforms:\n"                                                                           // 7
      "  - {parent: odom, child: base_link, translation: [0, 0, 0], rotation: [0, 0, 0, 1]}\n"  // 8
      "  - {parent: base_link, child: dvl, translation: [0, 0, 0], rotation: [0, 0, 0, 1]}\n";  // 9
  write(head + "  - {parent: dvl, child: odom, translation: [0, 0, 0], rotation: [0, 0, 0, 1]}\n", csv);
  error(10, {"transform 3", "dvl <- odom closes a loop of frames"});
  write(head + "  - {parent: map, child: dvl, translation: [0, 0, 0], rotation: [0, 0, 0, 1]}\n", csv);
  error(10, {"transform 3", "frame 'dvl' already has the parent 'base_link'"});
  write(head + "  - {parent: map, child: odom, translation: [0, 0, 0], rotation: [0, 0, 0, 1]}\n", csv);
  EXPECT_EQ(read_log(temp_.path()).manifest.transforms.size(), 3u);  // a new root above: still a tree
}

}  // namespace
}  // namespace navtune::log::testing
