#pragma once
// Simulates a scenario into a measurement log: truth, every sensor's samples, and the events
// (faults, surfacings) that only the simulator knows.
#include "navtune/log/measurement_log.hpp"
#include "navtune/sim/scenario_spec.hpp"

#include <cstdint>

namespace navtune::sim {

/// Deterministic in (spec, seed): each sensor draws from its own stream derived from
/// (seed, sensor name), so adding or removing a sensor leaves the others' samples unchanged.
/// Truth is sampled at spec.truth_rate and at every sensor sample instant.
/// Throws InvalidArgument when the mission cannot be flown.
log::MeasurementLog simulate(const ScenarioSpec& spec, std::uint64_t seed);

/// Every time t = k / rate (k = 0, 1, ...) with t <= duration. Computing k / rate (rather than
/// accumulating 1 / rate) makes commensurate rates share bit-identical instants.
std::vector<double> sample_times(double rate, double duration);

class Trajectory;
/// A USBL's fix instants: sample_times(rate, duration) on a fixed cycle; with acoustic_interval,
/// from t = 0 each next fix max(1 / rate, 2 R(t) / sound_speed + processing_time) later, R the
/// slant range from the transceiver to the mount point at t.
std::vector<double> usbl_times(const UsblSpec& spec, const Trajectory& trajectory, double duration);

}  // namespace navtune::sim
