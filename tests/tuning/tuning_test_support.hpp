#pragma once
// Simulated logs and a finite-difference gradient check for the tuning tests.
#include "support/test_paths.hpp"

#include "navtune/config/filter_loader.hpp"
#include "navtune/config/scenario_loader.hpp"
#include "navtune/filter/replay.hpp"
#include "navtune/sim/simulator.hpp"
#include "navtune/tuning/parameters.hpp"
#include "navtune/tuning/replay_objective.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace navtune::tuning_test {

struct LogFixture {
  filter::FilterConfig config;
  filter::MeasurementStream stream;
  log::Table truth;
};

/// The paper scenario and its IMU+DVL+USBL filter, with the mission replaced by `waypoints`
/// (empty: the paper's own) and the stream cut after `duration` seconds (<= 0: whole log).
inline LogFixture make_log(std::vector<sim::Waypoint> waypoints, std::uint64_t seed, double duration,
                           bool start_at_surface = false,
                           const std::function<void(log::MeasurementLog&, filter::FilterConfig&)>& edit = {}) {
  sim::ScenarioSpec spec = config::load_scenario(testing::source_path("configs/scenarios/paper.yaml"));
  if (!waypoints.empty()) {
    spec.mission.waypoints = std::move(waypoints);
    spec.mission.start_at_surface = start_at_surface;
  }
  log::MeasurementLog log = sim::simulate(spec, seed);
  LogFixture f;
  f.config = config::load_filter(testing::source_path("configs/filters/paper-imu-dvl-usbl.yaml"));
  if (edit) edit(log, f.config);
  f.stream = filter::prepare_measurements(f.config, log.sensors, log.manifest.transforms);
  f.truth = *log.truth;
  if (duration > 0.0) {
    filter::MeasurementStream& s = f.stream;
    const std::size_t keep =
        static_cast<std::size_t>(std::upper_bound(s.time.begin(), s.time.end(), duration) - s.time.begin());
    if (keep < s.size()) {
      s.values.resize(s.offset[keep]);
      s.time.resize(keep);
      s.part.resize(keep);
      s.offset.resize(keep);
      if (!s.state_terms.empty()) s.state_terms.resize(keep);
      if (!s.arrival.empty()) s.arrival.resize(keep);
    }
  }
  return f;
}

/// The short mission with the IMU and the DVL mounted away from base_link (identity rotations, so
/// the simulated data stay close to consistent): the DVL's twist gets t x omega_state, the IMU's
/// acceleration t x alpha - (t x omega) x omega, both taken from the filter at each callback.
inline const LogFixture& lever_arm_log() {
  static const LogFixture f =
      make_log({{0, 0}, {8, 0}, {8, 6}}, 3, 15.0, false, [](log::MeasurementLog& log, filter::FilterConfig& config) {
        for (log::SensorSeries& s : log.sensors) {
          if (s.info.kind == log::SensorKind::Imu) s.info.frame = "imu_link";
          if (s.info.kind == log::SensorKind::Dvl) s.info.frame = "dvl_link";
        }
        config.static_transforms = {{"base_link", "imu_link", {0.2, -0.3, 0.5}, {0, 0, 0, 1}},
                                    {"base_link", "dvl_link", {0.6, 0.1, -0.4}, {0, 0, 0, 1}}};
      });
  return f;
}

/// Index of the measurement part named `name` (e.g. "pose1" for the USBL).
inline std::size_t part_index(const filter::MeasurementStream& stream, const std::string& name) {
  for (std::size_t p = 0; p < stream.parts.size(); ++p) {
    if (stream.parts[p].name == name) return p;
  }
  return stream.parts.size();
}

inline std::string parameter_name(const tuning::FilterParameters& p, const filter::MeasurementStream& stream,
                                  std::size_t i) {
  if (i < 15) return "Q." + std::string(kStateNames[i]);
  if (i < 30) return "P0." + std::string(kStateNames[i - 15]);
  (void)p;
  if (i < 30 + stream.parts.size()) return "scale." + stream.parts[i - 30].name;
  return "ukf." + std::string(tuning::kSigmaPointParameters[i - 30 - stream.parts.size()]);
}

struct GradientCheck {
  double worst_error = 0.0;  // max over checked parameters of the error measure below
  std::string worst_parameter;
  int checked = 0;
  int skipped = 0;                    // a gate decision flipped at every step tried
  int below_floor = 0;                // checked in absolute terms (elasticity < 1e-6)
  double worst_relative_error = 0.0;  // max |g - fd| / max(|g|, |fd|) over the others
  std::vector<double> analytic, numeric, error;
};

/// Relative noise of one objective evaluation (rounding through thousands of filter steps):
/// measured at about 4e-15 on the test logs, taken as 1e-14.
inline constexpr double kEvaluationNoise = 1e-14;

/// One evaluation's rounding noise, measured: the largest departure of f, relative to f, from its
/// tangent f + t g.u along u_i = max(|p_i|, 1) (every parameter at once), over t = k 1e-11,
/// k = 1..20. The curvature term is (2e-10)^2 relative, far below any noise measured.
inline double measured_noise(const tuning::ReplayObjective& objective, const tuning::FilterParameters& p) {
  tuning::FilterParameters gradient;
  const double f = objective.value_and_gradient(p, gradient);
  const std::vector<double> x = tuning::to_vector(p), g = tuning::to_vector(gradient);
  double slope = 0.0;
  std::vector<double> u(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    u[i] = std::max(std::fabs(x[i]), 1.0) * (x[i] < 0 ? -1.0 : 1.0);
    slope += g[i] * u[i];
  }
  double worst = 0.0;
  for (int k = 1; k <= 20; ++k) {
    const double t = k * 1e-11;
    std::vector<double> moved = x;
    for (std::size_t i = 0; i < x.size(); ++i) moved[i] += t * u[i];
    worst = std::max(worst, std::fabs(objective.value(tuning::from_vector(moved, p)) - (f + t * slope)) / std::fabs(f));
  }
  return worst;
}

/// Finite differences on every parameter against value_and_gradient().
///
/// The difference quotient: central differences D(h) = (f(p+h) - f(p-h)) / 2h at h and 2h,
/// Richardson-combined, (4 D(h) - D(2h)) / 3, whose truncation error is O(h^4) instead of O(h^2).
/// Parameters act on the objective on the scale of their own value (covariances enter as ratios),
/// so with the relative step r = h / |p| the truncation error relative to the gradient is about
/// r^4, and the rounding error about eps_f / (r e), with eps_f = kEvaluationNoise and e the
/// parameter's elasticity |g p / f| (how much a relative change of p moves f relatively).
/// Balancing the two gives r = (eps_f / e)^(1/5), clamped to [1e-5, 2e-2]: r ~ 1e-3 for the
/// strong parameters (errors ~1e-12), up to 2e-2 for the weak ones. A plain central difference at
/// r = 1e-5 would leave eps_f / (1e-5 e) = 1e-5 already at e = 1e-4, and several Q and scale
/// entries here have elasticities of 1e-5..1e-9. The steps actually taken are those of the
/// rounded p +- h, p +- 2h.
///
/// Error measure: |g - fd| / max(|g|, |fd|, floor_i) with floor_i = 1e-6 |f| / |p_i|, the
/// gradient of elasticity 1e-6 (doubling p_i moves f by one part per million). Below it the
/// rounding error eps_f / (r e) of even r = 2e-2 approaches 1e-5 relative, and the check becomes
/// absolute: |g - fd| <= 1e-11 |f| / |p_i| for a measure of 1e-5 (the noise is ~5e-13 there).
///
/// With `hold_decisions`, the gate's decisions at all four points must equal those at p;
/// otherwise the step is halved (up to 6 times) and the parameter skipped if they still differ.
///
/// `evaluation_noise` is eps_f; an objective noisier than the EKF's (the UKF at its default alpha)
/// passes its own, and the floor of the relative measure rises with it: the rounding error of the
/// quotient at the largest step is about 50 eps_f |f| / |p_i|, so elasticities below
/// max(1e-6, 50 eps_f / 1e-5) are checked absolutely, against 1e-5 of that floor.
///
/// `measure` >= 0 checks that consistency measure (ObjectiveOptions::measures) instead of the
/// objective, with the same steps and measures of error.
inline GradientCheck check_gradient(const tuning::ReplayObjective& objective, const tuning::FilterParameters& p,
                                    const filter::MeasurementStream& stream, bool hold_decisions,
                                    double evaluation_noise = kEvaluationNoise, int measure = -1) {
  const double floor_elasticity = std::max(1e-6, 50.0 * evaluation_noise / 1e-5);
  GradientCheck result;
  const auto value_of = [&](const tuning::FilterParameters& q) {
    return measure < 0 ? objective.value(q) : objective.evaluate(q, false).measures[static_cast<std::size_t>(measure)];
  };
  const tuning::ReplayOutputs at = objective.evaluate(p, true);
  const double f = measure < 0 ? at.value : at.measures[static_cast<std::size_t>(measure)];
  const std::vector<double> g =
      tuning::to_vector(measure < 0 ? at.gradient : at.measure_gradients[static_cast<std::size_t>(measure)]);
  const std::vector<double> x = tuning::to_vector(p);
  const std::vector<bool> decisions = hold_decisions ? objective.gate_decisions(p) : std::vector<bool>{};
  for (std::size_t i = 0; i < x.size(); ++i) {
    // A parameter at zero (kappa) moves on the scale of 1.
    const double magnitude = x[i] != 0.0 ? std::fabs(x[i]) : 1.0;
    const double elasticity = std::max(std::fabs(g[i] * magnitude / f), 1e-300);
    double relative_step = std::clamp(std::pow(evaluation_noise / elasticity, 0.2), 1e-5, 2e-2);
    bool ok = false;
    double fd = 0.0;
    for (int attempt = 0; attempt < 7 && !ok; ++attempt, relative_step /= 2.0) {
      double quotient[2];
      bool same = true;
      for (int k = 0; k < 2 && same; ++k) {
        const double h = (k + 1) * relative_step * magnitude;
        std::vector<double> plus = x, minus = x;
        plus[i] += h;
        minus[i] -= h;
        const tuning::FilterParameters pp = tuning::from_vector(plus, p), pm = tuning::from_vector(minus, p);
        if (hold_decisions && (objective.gate_decisions(pp) != decisions || objective.gate_decisions(pm) != decisions))
          same = false;
        else
          quotient[k] = (value_of(pp) - value_of(pm)) / (plus[i] - minus[i]);
      }
      if (!same) continue;
      fd = (4.0 * quotient[0] - quotient[1]) / 3.0;
      ok = true;
    }
    result.analytic.push_back(g[i]);
    result.numeric.push_back(fd);
    if (!ok) {
      ++result.skipped;
      result.error.push_back(0.0);
      continue;
    }
    ++result.checked;
    const double floor = floor_elasticity * std::fabs(f) / magnitude;
    if (std::fabs(g[i]) < floor) {
      ++result.below_floor;
    } else {
      result.worst_relative_error =
          std::max(result.worst_relative_error, std::fabs(g[i] - fd) / std::max(std::fabs(g[i]), std::fabs(fd)));
    }
    const double err = std::fabs(g[i] - fd) / std::max({std::fabs(g[i]), std::fabs(fd), floor});
    result.error.push_back(err);
    if (err >= result.worst_error) {
      result.worst_error = err;
      result.worst_parameter = parameter_name(p, stream, i);
    }
  }
  return result;
}

}  // namespace navtune::tuning_test
