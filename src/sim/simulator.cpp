#include "navtune/sim/simulator.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/core/version.hpp"
#include "navtune/sim/error_models.hpp"
#include "navtune/sim/scenario_limits.hpp"
#include "navtune/sim/sensor_models.hpp"
#include "navtune/sim/trajectory.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <set>

namespace navtune::sim {
namespace {

log::SensorSeries make_series(const std::string& name, log::SensorKind kind, double rate, std::string frame) {
  log::SensorSeries s;
  s.info.name = name;
  s.info.kind = kind;
  s.info.file = name + ".csv";
  s.info.rate_hz = rate;
  s.info.frame = std::move(frame);
  s.table.columns = log::columns_for(kind);
  return s;
}

std::string_view mode_name(ResurfacingMode m) {
  switch (m) {
    case ResurfacingMode::None:
      return "none";
    case ResurfacingMode::Manoeuvre:
      return "manoeuvre";
    case ResurfacingMode::Periodic:
      return "periodic";
  }
  return "none";
}

// Closes runs of consecutive flagged epochs into [first, last] events.
class RunRecorder {
 public:
  RunRecorder(std::string kind, std::string sensor) : kind_(std::move(kind)), sensor_(std::move(sensor)) {}
  void mark(double t, bool flagged, std::vector<log::TruthEvent>& out) {
    if (flagged) {
      if (!open_) start_ = t;
      open_ = true;
      last_ = t;
    } else {
      close(out);
    }
  }
  void close(std::vector<log::TruthEvent>& out) {
    if (open_) out.push_back({kind_, sensor_, start_, last_});
    open_ = false;
  }

 private:
  std::string kind_, sensor_;
  bool open_ = false;
  double start_ = 0.0, last_ = 0.0;
};

// The union of all instants the truth must cover (the truth grid and every sensor instant).
// Each sensor evaluates the trajectory at its own instants: a closed-form evaluation is cheaper
// than keeping every state of the union in memory (megabytes of page faults per run).
std::vector<double> union_of(std::vector<std::vector<double>> lists) {
  std::vector<double> out;
  for (auto& l : lists) {
    const auto middle = static_cast<std::ptrdiff_t>(out.size());
    out.insert(out.end(), l.begin(), l.end());
    std::inplace_merge(out.begin(), out.begin() + middle, out.end());  // both halves are sorted
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
  return out;
}

// The IMU at its rate: attitude, rates and specific force with their noise, biases and declared std.
log::SensorSeries simulate_imu(const ScenarioSpec& spec, const Trajectory& trajectory, std::uint64_t seed,
                               double duration) {
  const ImuSpec& s = *spec.imu;
  ImuModel imu(s, spec.mission.gravity, RngStream(seed, s.name));
  auto series = make_series(s.name, log::SensorKind::Imu, s.rate, "base_link");
  std::optional<AttitudeErrorModel> attitude;
  if (s.has_attitude_errors())
    attitude.emplace(s, spec.mission.latitude, error_stream(seed, s.name, "attitude"),
                     error_stream(seed, s.name, "deviation"));
  const std::vector<double> times = sample_times(s.rate, duration);
  series.table.reserve(times.size());
  for (double t : times) {
    const StateVector truth = trajectory.state_at(t);
    std::array<double, 9> v = imu.sample(truth);
    if (attitude) add_attitude_error(v.data(), attitude->next(truth[kYaw]));
    series.table.append(t, v.data());
  }
  const double a = imu.attitude_std(), g = imu.gyro_white_std(), f = imu.accel_white_std();
  series.info.noise_std = {a, a, a, g, g, g, f, f, f};
  const double o = s.orientation_noise;
  series.info.reported_std = {o,
                              o,
                              o,
                              s.gyroscope_noise_density,
                              s.gyroscope_noise_density,
                              s.gyroscope_noise_density,
                              s.accelerometer_noise_density,
                              s.accelerometer_noise_density,
                              s.accelerometer_noise_density};
  series.info.parameters = {{"noise_amplitude", s.noise_amplitude},
                            {"gyroscope_noise_density", s.gyroscope_noise_density},
                            {"gyroscope_random_walk", s.gyroscope_random_walk},
                            {"gyroscope_bias_correlation_time", s.gyroscope_bias_correlation_time},
                            {"gyroscope_turn_on_bias_sigma", s.gyroscope_turn_on_bias_sigma},
                            {"accelerometer_noise_density", s.accelerometer_noise_density},
                            {"accelerometer_random_walk", s.accelerometer_random_walk},
                            {"accelerometer_bias_correlation_time", s.accelerometer_bias_correlation_time},
                            {"accelerometer_turn_on_bias_sigma", s.accelerometer_turn_on_bias_sigma},
                            {"orientation_noise", s.orientation_noise},
                            {"orientation_noise_uuv_quirk", s.orientation_noise_uuv_quirk ? 1.0 : 0.0},
                            {"gravity", spec.mission.gravity}};
  if (attitude) {
    series.info.parameters["roll_bias"] = s.roll_bias;
    series.info.parameters["pitch_bias"] = s.pitch_bias;
    series.info.parameters["heading_bias"] = s.heading_bias;
    series.info.parameters["heading_bias_sigma"] = s.heading_bias_sigma;
    series.info.parameters["heading_bias_drawn"] = attitude->heading_bias();
    series.info.parameters["heading_error_sigma"] = s.heading_error_sigma;
    series.info.parameters["heading_error_time"] = s.heading_error_time;
    series.info.parameters["gyrocompass_heading_sigma"] = s.gyrocompass_heading_sigma;
    series.info.parameters["latitude_deg"] = spec.mission.latitude;
    if (s.has_heading_deviation()) {
      series.info.parameters["heading_deviation_one_cycle_sigma"] = s.heading_deviation_one_cycle_sigma;
      series.info.parameters["heading_deviation_two_cycle_sigma"] = s.heading_deviation_two_cycle_sigma;
      const auto& c = attitude->deviation().coefficients();
      series.info.parameters["heading_deviation_b_drawn"] = c[0];
      series.info.parameters["heading_deviation_c_drawn"] = c[1];
      series.info.parameters["heading_deviation_d_drawn"] = c[2];
      series.info.parameters["heading_deviation_e_drawn"] = c[3];
    }
    series.info.parameters["heading_error_std"] = AttitudeErrorModel::heading_sigma(s, spec.mission.latitude);
  }
  return series;
}

// The DVL at its rate, silent without bottom lock (the lost-lock intervals go to the events).
log::SensorSeries simulate_dvl(const ScenarioSpec& spec, const Trajectory& trajectory, std::uint64_t seed,
                               double duration, std::vector<log::TruthEvent>& events) {
  const DvlSpec& s = *spec.dvl;
  DvlModel dvl(s, spec.mission.seabed_depth, RngStream(seed, s.name));
  auto series = make_series(s.name, log::SensorKind::Dvl, s.rate, "base_link");
  RunRecorder lock_lost("dvl_lock_lost", s.name), dropped("dvl_dropout", s.name);
  std::optional<DvlErrorModel> errors;
  if (s.has_error_models()) errors.emplace(s, error_stream(seed, s.name, "errors"));
  DvlDropout dropout(s, error_stream(seed, s.name, "dropout"));
  const bool mounted = is_mounted_off_origin(s.lever_arm);
  for (double t : sample_times(s.rate, duration)) {
    StateVector x = trajectory.state_at(t);
    if (mounted) x = at_mount_point(x, s.lever_arm);
    if (errors) x.segment<3>(kVx) = errors->measured(x);
    const auto v = dvl.sample(x);
    lock_lost.mark(t, !v.has_value(), events);
    const bool lost = dropout.enabled() && dropout.next();
    dropped.mark(t, lost && v.has_value(), events);
    if (v && !lost) series.table.append(t, v->data());
  }
  lock_lost.close(events);
  dropped.close(events);
  double e = dvl.velocity_std();
  // The velocity-proportional noise declared at cruise speed (a filter's R takes one figure).
  if (errors) e = std::hypot(e, errors->noise_std(spec.mission.speed));
  series.info.noise_std = {e, e, e};
  series.info.reported_std = {s.noise_sigma, s.noise_sigma, s.noise_sigma};
  series.info.parameters = {{"noise_sigma", s.noise_sigma},
                            {"noise_amplitude", s.noise_amplitude},
                            {"min_altitude", s.min_altitude},
                            {"max_altitude", s.max_altitude}};
  if (errors) {
    series.info.parameters["scale_factor_sigma"] = s.scale_factor_sigma;
    series.info.parameters["scale_factor"] = errors->scale_factor();
    series.info.parameters["misalignment_roll"] = s.misalignment_roll;
    series.info.parameters["misalignment_pitch"] = s.misalignment_pitch;
    series.info.parameters["misalignment_yaw"] = s.misalignment_yaw;
    series.info.parameters["misalignment_yaw_sigma"] = s.misalignment_yaw_sigma;
    series.info.parameters["misalignment_yaw_drawn"] = errors->misalignment_yaw();
    series.info.parameters["noise_velocity_fraction"] = s.noise_velocity_fraction;
    series.info.parameters["noise_floor"] = s.noise_floor;
  }
  if (dropout.enabled()) {
    series.info.parameters["dropout_episodes_per_hour"] = s.dropout_episodes_per_hour;
    series.info.parameters["dropout_mean_duration"] = s.dropout_mean_duration;
  }
  return series;
}

// The pressure depth sensor at its rate, as depth.
log::SensorSeries simulate_depth(const ScenarioSpec& spec, const Trajectory& trajectory, std::uint64_t seed,
                                 double duration) {
  const DepthSpec& s = *spec.depth;
  DepthModel depth(s, RngStream(seed, s.name));
  auto series = make_series(s.name, log::SensorKind::Depth, s.rate, "odom");
  const bool mounted = is_mounted_off_origin(s.lever_arm);
  for (double t : sample_times(s.rate, duration)) {
    const StateVector x = trajectory.state_at(t);
    const double z = depth.sample(mounted ? at_mount_point(x, s.lever_arm) : x);
    series.table.append(t, &z);
  }
  series.info.noise_std = {depth.z_std()};
  series.info.reported_std = {s.noise_sigma / s.kpa_per_meter};
  series.info.parameters = {{"noise_sigma_kpa", s.noise_sigma},
                            {"noise_amplitude", s.noise_amplitude},
                            {"standard_pressure_kpa", s.standard_pressure},
                            {"kpa_per_meter", s.kpa_per_meter}};
  return series;
}

// One USBL at its rate: fixes, stuck fixes, outliers and dropouts (the faults go to the events).
log::SensorSeries simulate_usbl(const UsblSpec& s, const Trajectory& trajectory, std::uint64_t seed, double duration,
                                const std::vector<double>& times, std::vector<log::TruthEvent>& events) {
  UsblModel usbl(s, RngStream(seed, s.name));
  auto series = make_series(s.name, log::SensorKind::Usbl, s.rate, "odom");
  std::optional<UsblRangeError> range;
  if (s.has_range_model()) range.emplace(s, error_stream(seed, s.name, "range"));
  const bool mounted = is_mounted_off_origin(s.lever_arm);
  std::vector<double> ranges;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    StateVector x = trajectory.state_at(t);
    if (mounted) x = at_mount_point(x, s.lever_arm);
    if (range) {
      ranges.push_back(range->slant_range(x.head<3>()));
      x.head<3>() = range->measured(x.head<3>());
    }
    const auto o = usbl.sample(x);
    if (o.stuck_started) {
      // On a fixed cycle the hold ends hold_epochs periods later; on the acoustic cycle, at the
      // held epoch's own instant.
      const double end = s.acoustic_interval
                             ? times[std::min(times.size() - 1, i + static_cast<std::size_t>(usbl.hold_epochs()))]
                             : std::min(duration, t + usbl.hold_epochs() / s.rate);
      events.push_back({"usbl_stuck", s.name, t, end});
    }
    if (o.outlier) events.push_back({"usbl_outlier", s.name, t, t});
    if (o.dropout) events.push_back({"usbl_dropout", s.name, t, t});
    if (o.fix) series.table.append(t, o.fix->data());
  }
  double n = s.noise_sigma;
  if (range && !ranges.empty()) {
    // Declared at the median slant range of the mission (a filter's R takes one figure).
    std::nth_element(ranges.begin(), ranges.begin() + static_cast<std::ptrdiff_t>(ranges.size() / 2), ranges.end());
    const double median = ranges[ranges.size() / 2];
    n = std::sqrt(n * n + s.range_sigma * s.range_sigma + std::pow(s.bearing_sigma * median, 2));
    series.info.parameters["median_slant_range"] = median;
  }
  series.info.noise_std = {n, n, n};
  series.info.reported_std = {n, n, n};
  series.info.parameters = {{"noise_sigma", s.noise_sigma},       {"stuck_probability", s.stuck_probability},
                            {"stuck_duration", s.stuck_duration}, {"outlier_probability", s.outlier_probability},
                            {"outlier_sigma", s.outlier_sigma},   {"dropout_probability", s.dropout_probability}};
  if (range) {
    series.info.parameters["bearing_sigma"] = s.bearing_sigma;
    series.info.parameters["range_sigma"] = s.range_sigma;
    series.info.parameters["sound_speed_error"] = s.sound_speed_error;
    for (int k = 0; k < 3; ++k)
      series.info.parameters[std::string("transceiver_") + "xyz"[k]] = s.transceiver[static_cast<std::size_t>(k)];
  }
  if (s.acoustic_interval) {
    series.info.parameters["sound_speed"] = s.sound_speed;
    series.info.parameters["processing_time"] = s.processing_time;
  }
  return series;
}

// The surface fix at its instants: while shallow, or every period in periodic mode.
log::SensorSeries simulate_surface_fix(const ScenarioSpec& spec, const Trajectory& trajectory, std::uint64_t seed,
                                       const std::vector<double>& fix_times) {
  const SurfaceFixSpec& s = *spec.surface_fix;
  SurfaceFixModel fix(s, RngStream(seed, s.name));
  auto series =
      make_series(s.name, log::SensorKind::SurfaceFix,
                  spec.resurfacing.mode == ResurfacingMode::Periodic ? 1.0 / spec.resurfacing.period : s.rate, "odom");
  const bool mounted = is_mounted_off_origin(s.lever_arm);
  const bool periodic = spec.resurfacing.mode == ResurfacingMode::Periodic;
  GnssAcquisition acquisition(s);
  for (double t : fix_times) {
    const StateVector truth = trajectory.state_at(t);
    const StateVector x = mounted ? at_mount_point(truth, s.lever_arm) : truth;
    const bool shallow = -x[kZ] < s.depth_threshold;
    const GnssAcquisition::Fix state = periodic ? GnssAcquisition::Fix::Fixed : acquisition.at(t, shallow);
    // Drawn every epoch so the stream does not depend on depth.
    const auto xy = fix.sample(x, state == GnssAcquisition::Fix::Float ? s.float_sigma : s.noise_sigma);
    if (periodic || (shallow && state != GnssAcquisition::Fix::None)) series.table.append(t, xy.data());
  }
  series.info.noise_std = {s.noise_sigma, s.noise_sigma};
  series.info.reported_std = {s.noise_sigma, s.noise_sigma};
  series.info.parameters = {{"noise_sigma", s.noise_sigma}, {"depth_threshold", s.depth_threshold}};
  if (s.has_acquisition()) {
    series.info.parameters["time_to_fix"] = s.time_to_fix;
    series.info.parameters["float_sigma"] = s.float_sigma;
    series.info.parameters["time_to_fixed"] = s.time_to_fixed;
  }
  return series;
}

// The surface fix's instants: every period in periodic mode, else at its rate.
std::vector<double> surface_fix_times(const ScenarioSpec& spec, double duration) {
  std::vector<double> fix_times;
  if (!spec.surface_fix) return fix_times;
  if (spec.resurfacing.mode == ResurfacingMode::Periodic) {
    // The drone sees the vehicle every period, wherever it is: t = period, 2 period, ...
    for (std::int64_t j = 1;; ++j) {
      const double t = static_cast<double>(j) * spec.resurfacing.period;
      if (t > duration) break;
      fix_times.push_back(t);
    }
    return fix_times;
  }
  return sample_times(spec.surface_fix->rate, duration);
}

// Truth at the truth rate and at every sensor instant (a sensor that reports nothing at an
// instant, for lack of bottom lock or a dropout, still has a truth row there).
log::Table sample_truth(const ScenarioSpec& spec, const Trajectory& trajectory, double duration,
                        const std::vector<double>& fix_times, const std::vector<std::vector<double>>& usbl_times) {
  std::vector<std::vector<double>> instants = {sample_times(spec.truth_rate, duration)};
  if (spec.imu) instants.push_back(sample_times(spec.imu->rate, duration));
  if (spec.dvl) instants.push_back(sample_times(spec.dvl->rate, duration));
  if (spec.depth) instants.push_back(sample_times(spec.depth->rate, duration));
  for (const auto& u : usbl_times) instants.push_back(u);
  instants.push_back(fix_times);
  const std::vector<double> truth_times = union_of(std::move(instants));
  log::Table truth;
  truth.columns.assign(kStateNames.begin(), kStateNames.end());
  truth.reserve(truth_times.size());
  for (double t : truth_times) {
    const StateVector x = trajectory.state_at(t);
    truth.append(t, x.data());
  }
  return truth;
}

// The vehicle's surfacings and stays at the surface join the sensors' fault events, in time order.
void add_mission_events(const Trajectory& trajectory, std::vector<log::TruthEvent>& events) {
  for (const Interval& i : trajectory.surfacings()) events.push_back({"surfacing", "vehicle", i.start, i.end});
  for (const Interval& i : trajectory.surface_stays()) events.push_back({"at_surface", "vehicle", i.start, i.end});
  std::stable_sort(events.begin(), events.end(), [](const log::TruthEvent& a, const log::TruthEvent& b) {
    if (a.t_start != b.t_start) return a.t_start < b.t_start;
    return a.kind < b.kind;
  });
}

// The manifest: scenario, seed, version, duration, the sensors and the mission's facts.
log::Manifest make_manifest(const ScenarioSpec& spec, const Trajectory& trajectory, std::uint64_t seed,
                            const std::vector<log::SensorSeries>& sensors) {
  log::Manifest m;
  const double duration = trajectory.duration();
  m.scenario = spec.name;
  m.seed = seed;
  m.navtune_version = kVersion;
  m.duration = duration;
  m.sensors.reserve(sensors.size());
  for (const auto& s : sensors) m.sensors.push_back(s.info);
  const double overhead = duration - trajectory.nominal_duration();
  m.mission = {{"preset", spec.preset.empty() ? "none" : spec.preset},
               {"resurfacing_mode", std::string(mode_name(spec.resurfacing.mode))},
               {"resurfacing_period_s",
                spec.resurfacing.mode == ResurfacingMode::None ? "none" : shortest(spec.resurfacing.period)},
               {"surfacings", std::to_string(trajectory.surfacings().size())},
               {"path_length_m", shortest(trajectory.path_length())},
               {"turns", std::to_string(trajectory.turn_count())},
               {"nominal_duration_s", shortest(trajectory.nominal_duration())},
               {"overhead_s", shortest(overhead)},
               {"overhead_fraction", shortest(overhead / trajectory.nominal_duration())},
               {"depth_m", shortest(spec.mission.depth)},
               {"seabed_depth_m", shortest(spec.mission.seabed_depth)},
               {"gravity", shortest(spec.mission.gravity)},
               {"truth_rate_hz", shortest(spec.truth_rate)}};
  if (spec.mission.latitude != 0.0) m.mission["latitude_deg"] = shortest(spec.mission.latitude);
  return m;
}

// Sensors mounted away from the vehicle origin: the static transforms base_link -> <name>_link
// carry the known lever arms (a DVL's misalignment is an unknown error, so their rotation is the
// identity). A DVL's velocity is in its own frame, so its frame is <name>_link; a position sensor
// (depth, USBL, surface fix) reports the mount point's position in the world frame, so its frame
// stays odom and <name>_link is the point measured (its child frame): robot_localization's pose
// inputs take the pose as base_link's and do not correct such a lever arm, and neither does the
// filter here.
std::vector<log::FrameTransform> mount_sensors(const ScenarioSpec& spec, std::vector<log::SensorSeries>& sensors) {
  std::map<std::string, LeverArm> arms;
  if (spec.dvl) arms[spec.dvl->name] = spec.dvl->lever_arm;
  if (spec.depth) arms[spec.depth->name] = spec.depth->lever_arm;
  for (const UsblSpec& u : spec.usbls) arms[u.name] = u.lever_arm;
  if (spec.surface_fix) arms[spec.surface_fix->name] = spec.surface_fix->lever_arm;
  std::vector<log::FrameTransform> transforms;
  for (log::SensorSeries& s : sensors) {
    const auto arm = arms.find(s.info.name);
    if (arm == arms.end() || !is_mounted_off_origin(arm->second)) continue;
    const std::string mount = s.info.name + "_link";
    if (s.info.kind == log::SensorKind::Dvl)
      s.info.frame = mount;
    else
      s.info.child_frame = mount;
    s.info.parameters["lever_arm_x"] = arm->second[0];
    s.info.parameters["lever_arm_y"] = arm->second[1];
    s.info.parameters["lever_arm_z"] = arm->second[2];
    transforms.push_back({"base_link", mount, arm->second, {0.0, 0.0, 0.0, 1.0}});
  }
  return transforms;
}

}  // namespace

std::vector<double> usbl_times(const UsblSpec& s, const Trajectory& trajectory, double duration) {
  if (!s.acoustic_interval) return sample_times(s.rate, duration);
  // Each interrogation waits for the reply (2 R / c) and its processing, and never comes sooner
  // than the nominal rate allows.
  std::vector<double> times;
  const Vec3 transceiver(s.transceiver[0], s.transceiver[1], s.transceiver[2]);
  for (double t = 0.0; t <= duration;) {
    times.push_back(t);
    const StateVector x = at_mount_point(trajectory.state_at(t), s.lever_arm);
    const double range = (x.head<3>() - transceiver).norm();
    t += std::max(1.0 / s.rate, 2.0 * range / s.sound_speed + s.processing_time);
  }
  return times;
}

std::vector<double> sample_times(double rate, double duration) {
  std::vector<double> times;
  if (rate <= 0.0) return times;
  times.reserve(static_cast<std::size_t>(duration * rate) + 2);
  for (std::int64_t k = 0;; ++k) {
    const double t = static_cast<double>(k) / rate;
    if (t > duration) break;
    times.push_back(t);
  }
  return times;
}

log::MeasurementLog simulate(const ScenarioSpec& spec, std::uint64_t seed) {
  // The loaders report this against the file; a spec built in code (a selection's suite, a
  // study's override) still must not allocate without bound.
  if (const auto problem = check_scenario_size(spec))
    throw InvalidArgument("scenario '" + spec.name + "': " + problem->key + ": " + problem->problem);
  const Trajectory trajectory(spec.mission, spec.resurfacing);
  const double duration = trajectory.duration();
  log::MeasurementLog out;
  const std::vector<double> fix_times = surface_fix_times(spec, duration);
  if (spec.imu) out.sensors.push_back(simulate_imu(spec, trajectory, seed, duration));
  if (spec.dvl) out.sensors.push_back(simulate_dvl(spec, trajectory, seed, duration, out.events));
  if (spec.depth) out.sensors.push_back(simulate_depth(spec, trajectory, seed, duration));
  std::vector<std::vector<double>> usbl_instants;
  for (const UsblSpec& s : spec.usbls) {
    usbl_instants.push_back(usbl_times(s, trajectory, duration));
    out.sensors.push_back(simulate_usbl(s, trajectory, seed, duration, usbl_instants.back(), out.events));
  }
  if (spec.surface_fix) out.sensors.push_back(simulate_surface_fix(spec, trajectory, seed, fix_times));
  add_mission_events(trajectory, out.events);
  out.truth = sample_truth(spec, trajectory, duration, fix_times, usbl_instants);
  std::vector<log::FrameTransform> transforms = mount_sensors(spec, out.sensors);
  out.manifest = make_manifest(spec, trajectory, seed, out.sensors);
  out.manifest.transforms = std::move(transforms);
  return out;
}

}  // namespace navtune::sim
