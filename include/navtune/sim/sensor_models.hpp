#pragma once
// Sensor models after uuv_simulator (noise_amplitude x N(0, sigma) semantics) and the paper's
// custom USBL and surface-fix sensors. Each model owns its random stream; a sample takes the
// true state at its instant and returns what the device reports.
#include "navtune/core/rng.hpp"
#include "navtune/core/state.hpp"
#include "navtune/sim/scenario_spec.hpp"

#include <array>
#include <optional>

namespace navtune::sim {

/// IMU with absolute orientation (9-DoF with magnetometer). Per axis: white noise with std
/// density / sqrt(dt), a first-order Gauss-Markov bias discretised exactly
/// (phi = exp(-dt/tau), step std sqrt(K^2 tau/2 (1 - exp(-2 dt/tau)))), and a turn-on bias drawn
/// once; all three scaled by noise_amplitude. Gyro = body rates; accelerometer = specific force
/// R^T (a_world - g_world), gravity included.
class ImuModel {
 public:
  ImuModel(const ImuSpec& spec, double gravity, RngStream rng);
  /// One sample (roll pitch yaw wx wy wz ax ay az) at spacing dt from the previous one.
  std::array<double, 9> sample(const StateVector& truth);

  double dt() const { return dt_; }
  double gyro_white_std() const;
  double accel_white_std() const;
  double attitude_std() const;
  const Vec3& gyro_bias() const { return gyro_bias_; }
  const Vec3& accel_bias() const { return accel_bias_; }

 private:
  ImuSpec spec_;
  double gravity_;
  RngStream rng_;
  double dt_;
  double gyro_phi_, gyro_step_std_, accel_phi_, accel_step_std_;
  Vec3 gyro_bias_ = Vec3::Zero(), accel_bias_ = Vec3::Zero();
  Vec3 gyro_turn_on_, accel_turn_on_;
};

/// Discretisation of a first-order Gauss-Markov process: b[k] = phi b[k-1] + N(0, step_std^2).
struct GaussMarkov {
  double phi;
  double step_std;
  static GaussMarkov discretise(double random_walk, double correlation_time, double dt);
};

/// DVL: body-frame velocity over ground + amplitude x N(0, sigma) per axis; no output without
/// bottom lock (altitude outside [min_altitude, max_altitude]).
class DvlModel {
 public:
  DvlModel(const DvlSpec& spec, double seabed_depth, RngStream rng);
  std::optional<std::array<double, 3>> sample(const StateVector& truth);
  double velocity_std() const { return spec_.noise_amplitude * spec_.noise_sigma; }

 private:
  DvlSpec spec_;
  double seabed_depth_;
  RngStream rng_;
};

/// Pressure depth: p = p0 + kPa_per_m depth + amplitude x N(0, sigma) (kPa), converted back to
/// z (world up). Above the surface the sensor reads atmospheric pressure (depth 0).
class DepthModel {
 public:
  DepthModel(const DepthSpec& spec, RngStream rng);
  double sample(const StateVector& truth);
  double z_std() const { return spec_.noise_amplitude * spec_.noise_sigma / spec_.kpa_per_meter; }

 private:
  DepthSpec spec_;
  RngStream rng_;
};

/// USBL: position + N(0, sigma^2) per axis. A fresh fix gets stuck with stuck_probability: its
/// value is then repeated for the epochs within stuck_duration after it. Optional gross outliers
/// (an extra N(0, outlier_sigma^2) per axis) and dropouts (no output; a stuck hold still runs).
class UsblModel {
 public:
  struct Output {
    std::optional<std::array<double, 3>> fix;  // nothing on a dropout
    bool stuck_started = false;                // this epoch's fresh fix is going to be held
    bool held = false;                         // this epoch repeats a stuck value
    bool outlier = false;
    bool dropout = false;
  };
  UsblModel(const UsblSpec& spec, RngStream rng);
  Output sample(const StateVector& truth);
  /// Epochs after a stuck fix that repeat its value: round(stuck_duration * rate) - 1.
  int hold_epochs() const { return hold_epochs_; }

 private:
  UsblSpec spec_;
  RngStream rng_;
  int hold_epochs_;
  int held_remaining_ = 0;
  std::array<double, 3> held_{};
};

/// Precise surface position (GPS on the vehicle or a drone's camera): position + N(0, sigma^2)
/// on x and y.
class SurfaceFixModel {
 public:
  SurfaceFixModel(const SurfaceFixSpec& spec, RngStream rng);
  std::array<double, 2> sample(const StateVector& truth) { return sample(truth, spec_.noise_sigma); }
  /// The same draws at another accuracy (an RTK float solution): position + sigma N(0, 1).
  std::array<double, 2> sample(const StateVector& truth, double sigma);

 private:
  SurfaceFixSpec spec_;
  RngStream rng_;
};

}  // namespace navtune::sim
