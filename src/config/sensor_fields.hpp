#pragma once
// The sensor sections shared by the scenario loader (sensors.imu, ...) and the catalog loader
// (imu[i].model, ...): every key of the sim::*Spec by its field name, with the scenario's ranges.
// Keys left out keep the value already in the spec. Private to the library.
#include "navtune/sim/scenario_spec.hpp"
#include "yaml_reader.hpp"

#include <string>

namespace navtune::config {

/// Whether `name` (the log's sensor name) may be given: a scenario names its sensors, a catalog
/// option does not (a suite's sensors keep the default names the filter template refers to).
enum class Naming { Allowed, Fixed };

void read_imu(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::ImuSpec& s,
              Naming naming = Naming::Allowed);
void read_dvl(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::DvlSpec& s,
              Naming naming = Naming::Allowed);
void read_depth(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::DepthSpec& s,
                Naming naming = Naming::Allowed);
void read_usbl(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::UsblSpec& s,
               Naming naming = Naming::Allowed);
void read_surface_fix(const YamlReader& r, const YAML::Node& n, const std::string& p, sim::SurfaceFixSpec& s,
                      Naming naming = Naming::Allowed);

}  // namespace navtune::config
