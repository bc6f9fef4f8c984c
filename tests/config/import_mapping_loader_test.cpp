#include "navtune/config/import_mapping_loader.hpp"
#include "navtune/core/error.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

namespace navtune::config {
namespace {

using testing::TempDir;

recording::ImportMapping load_text(const TempDir& dir, const std::string& yaml) {
  testing::write_file(dir / "m.yaml", yaml);
  return load_import_mapping(dir / "m.yaml");
}

ConfigError error_of(const TempDir& dir, const std::string& yaml) {
  try {
    load_text(dir, yaml);
  } catch (const ConfigError& e) {
    return e;
  }
  throw std::runtime_error("no ConfigError for: " + yaml);
}

TEST(ImportMappingLoader, ShippedSoniaMappingHasItsStatedSettings) {
  const auto m = load_import_mapping(testing::source_path("configs/recordings/sonia-auv7.yaml"));
  ASSERT_EQ(m.sensors.size(), 3u);
  EXPECT_EQ(m.sensors[0].topic, "/provider_imu/imu");
  EXPECT_EQ(m.sensors[1].name, "dvl");
  EXPECT_EQ(m.sensors[1].variances, (std::vector<double>{1e-4, 1e-4, 1e-4, 1e6, 1e6, 1e6}));
  const auto& depth = m.sensors[2];
  EXPECT_EQ(depth.expected_type, "sensor_msgs/FluidPressure");
  EXPECT_EQ(depth.water_density, 997.0);
  EXPECT_EQ(depth.surface_pressure, 0.0);
  EXPECT_EQ(depth.pascals_per_unit, 1e5);  // bar
  EXPECT_EQ(depth.gravity, 9.80665);
  EXPECT_FALSE(m.transforms_topic.has_value());  // /tf_static if the recording has it
}

TEST(ImportMappingLoader, ShippedMappingsLoad) {
  const auto test1 = load_import_mapping(testing::source_path("configs/recordings/test1.yaml"));
  ASSERT_EQ(test1.sensors.size(), 3u);
  EXPECT_EQ(test1.sensors[2].topic, "/fix");
  EXPECT_FALSE(test1.sensors[2].datum.has_value());  // first_fix
  EXPECT_EQ(load_import_mapping(testing::source_path("configs/recordings/test2.yaml")).sensors.size(), 2u);
}

TEST(ImportMappingLoader, DatumTransformsAndUnits) {
  TempDir dir("mapping");
  const auto m = load_text(dir, R"(sensors:
  - topic: /fix
    name: gps
    datum: {latitude: 45.5, longitude: -73.6, altitude: 30}
  - {topic: /p, name: depth, water_density: 1025, surface_pressure: 1013.25, pressure_unit: hPa}
transforms: none
)");
  ASSERT_TRUE(m.sensors[0].datum.has_value());
  EXPECT_EQ(m.sensors[0].datum->latitude, 45.5);
  EXPECT_EQ(m.sensors[0].datum->longitude, -73.6);
  EXPECT_EQ(m.sensors[1].pascals_per_unit, 100.0);
  ASSERT_TRUE(m.transforms_topic.has_value());
  EXPECT_EQ(*m.transforms_topic, "");  // none
  EXPECT_EQ(m.sensors[1].written.count("water_density"), 1u);
  EXPECT_EQ(m.sensors[1].location.line, 5);
}

TEST(ImportMappingLoader, ErrorsNameFileLineAndKey) {
  TempDir dir("mapping");
  const ConfigError typo = error_of(dir, "sensors:\n  - topic: /imu\n    name: imu\n    varainces: [1]\n");
  EXPECT_EQ(typo.file(), (dir / "m.yaml").string());
  EXPECT_EQ(typo.line(), 4);
  EXPECT_NE(std::string(typo.what()).find("varainces"), std::string::npos) << typo.what();

  const ConfigError duplicate = error_of(dir, "sensors:\n  - {topic: /a, name: imu}\n  - {topic: /b, name: imu}\n");
  EXPECT_EQ(duplicate.key(), "sensors[1].name");
  EXPECT_EQ(duplicate.line(), 3);

  const ConfigError same_topic = error_of(dir, "sensors:\n  - {topic: /a, name: a}\n  - {topic: /a, name: b}\n");
  EXPECT_EQ(same_topic.key(), "sensors[1].topic");

  const ConfigError unit = error_of(dir, "sensors:\n  - {topic: /p, name: d, pressure_unit: atm}\n");
  EXPECT_EQ(unit.key(), "sensors[0].pressure_unit");
  EXPECT_NE(std::string(unit.what()).find("bar"), std::string::npos) << unit.what();

  const ConfigError latitude =
      error_of(dir, "sensors:\n  - topic: /f\n    name: g\n    datum: {latitude: 95, longitude: 0, altitude: 0}\n");
  EXPECT_EQ(latitude.key(), "sensors[0].datum.latitude");
  EXPECT_EQ(latitude.line(), 4);

  EXPECT_EQ(error_of(dir, "sensors:\n  - {topic: /a}\n").key(), "sensors[0].name");
  EXPECT_EQ(error_of(dir, "sensors:\n  - {topic: /a, name: ../x}\n").key(), "sensors[0].name");
  EXPECT_EQ(error_of(dir, "sensors:\n  - {topic: /a, name: truth}\n").key(), "sensors[0].name");
  EXPECT_EQ(error_of(dir, "sensors:\n  - {topic: /a, name: a, variances: [1, 2]}\n").key(), "sensors[0].variances");
  EXPECT_EQ(error_of(dir, "sensors: []\n").key(), "sensors");
  EXPECT_EQ(error_of(dir, "sensors:\n  - {topic: /a, name: a}\ntransforms: /a\n").key(), "transforms");
  EXPECT_EQ(load_text(dir, "sensors:\n  - {topic: /a, name: a}\n").scenario, "");
}

TEST(ImportMappingLoader, MissingFileIsAConfigError) {
  EXPECT_THROW(load_import_mapping("no/such/mapping.yaml"), ConfigError);
}

}  // namespace
}  // namespace navtune::config
