#pragma once
// What a scenario would make the simulator allocate, checked before anything is (see
// core/limits.hpp): the mission's duration (its path at its speed, the dive, every surfacing),
// the track its turns need, and the rows of its log (the truth rate and every sensor's rate
// times the duration).
#include "navtune/log/measurement_log.hpp"
#include "navtune/sim/scenario_spec.hpp"

#include <optional>
#include <string>

namespace navtune::sim {

struct ScenarioProblem {
  std::string key;  // the scenario key to blame: "mission.speed", "sensors.imu.rate", ...
  std::string problem;
};

/// The first size problem of `spec`, or nothing when it fits. Cheap: it builds the trajectory
/// only once its number of phases and turn knots are known to be bounded.
std::optional<ScenarioProblem> check_scenario_size(const ScenarioSpec& spec);

/// Rows the simulated log of `spec` holds (truth, including every sensor instant, and every
/// sensor table), for a mission of `duration` seconds.
double log_rows(const ScenarioSpec& spec, double duration);

/// The sensors the simulated log of `spec` will have, without rows: names, kinds, columns and
/// declared noise (noise_std and reported_std of the right length), for checking a filter
/// against a scenario before simulating it.
std::vector<log::SensorSeries> sensor_layout(const ScenarioSpec& spec);

}  // namespace navtune::sim
