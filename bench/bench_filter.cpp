// Filter updates per second, each fast filter against its plain reference in one run.
//
// BM_Ekf15 ... BM_PlainReferenceUkf: a synthetic mixed stream, measurements only: IMU 50 Hz as
// three measurements (orientation, angular velocity, linear acceleration), DVL 7 Hz (twist vx vy
// vz), depth 10 Hz (pose z), USBL 1 Hz (pose x y, with outliers and a gate). items_per_second =
// measurements processed per second; the EKFs run the whole hour, the UKFs (31 sigma points,
// 10-30 times the work) its first 6 minutes. Each reference run also checks that both filters end
// in the same place.
//
// BM_Mission/<mission>/<filter>: a simulated mission (0 = the paper mission, configs/scenarios/
// paper.yaml; 1 = the one-hour litter survey, litter-survey-1h.yaml, its DVL on a lever arm), seed
// 1, the paper's IMU+DVL+USBL filter, EKF (0) or UKF (1). Each iteration runs, side by side, the
// fast filter and the plain robot_localization-formula reference (dense_reference_ekf.hpp,
// plain_reference_ukf.hpp) twice: through the node's schedule (timer ticks, queue, publication:
// what navtune run does) and measurements only (each measurement predicted to and fused in stamp
// order). Counters: microseconds per measurement for each, and the reference/fast ratios.
#include "../tests/filter/dense_reference_ekf.hpp"
#include "../tests/filter/plain_reference_ukf.hpp"
#include "../tests/filter/test_support.hpp"

#include "navtune/config/filter_loader.hpp"
#include "navtune/config/scenario_loader.hpp"
#include "navtune/filter/ekf15.hpp"
#include "navtune/filter/measurement_stream.hpp"
#include "navtune/filter/process_model.hpp"
#include "navtune/filter/replay.hpp"
#include "navtune/filter/ukf15.hpp"
#include "navtune/sim/simulator.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

namespace {

using namespace navtune;  // state layout and indices
using filter::FilterBaseParams;
using filter::Measurement;
using filter_test::ClockedEkf;
using filter_test::ClockedUkf;

enum Part { kImuOrientation, kImuRate, kImuAccel, kDvl, kDepth, kUsbl, kPartCount };

struct Record {
  double time;
  int part;
  double values[3];
};

struct Stream {
  std::vector<Record> records;
  std::array<Measurement, kPartCount> templates;  // mask, R and gate per part; values per record
};

// A lawnmower at 1.5 m/s and 20 m depth: 200 s legs joined by 180 deg turns at 0.05 rad/s.
double yaw_rate_at(double t) {
  const double turn = std::numbers::pi / 0.05;
  const double cycle = 200.0 + turn;
  const double phase = std::fmod(t, cycle);
  const int leg = static_cast<int>(t / cycle);
  return phase < 200.0 ? 0.0 : ((leg % 2) ? -0.05 : 0.05);
}

Stream make_stream() {
  constexpr double duration = 3600.0, imu_dt = 0.02;
  filter_test::TestRng rng(2024);
  Stream s;
  auto& t = s.templates;
  t[kImuOrientation].set(kRoll, 0, 1e-4).set(kPitch, 0, 1e-4).set(kYaw, 0, 4e-4);
  t[kImuRate].set(kVroll, 0, 2.5e-5).set(kVpitch, 0, 2.5e-5).set(kVyaw, 0, 2.5e-5);
  t[kImuAccel].set(kAx, 0, 2.5e-3).set(kAy, 0, 2.5e-3).set(kAz, 0, 2.5e-3);
  t[kDvl].set(kVx, 0, 4e-4).set(kVy, 0, 4e-4).set(kVz, 0, 4e-4);
  t[kDepth].set(kZ, 0, 2.5e-3);
  t[kUsbl].set(kX, 0, 1.0).set(kY, 0, 1.0);
  t[kUsbl].rejection_threshold = 5.0;
  const int first_index[kPartCount] = {kRoll, kVroll, kAx, kVx, kZ, kX};
  const int sizes[kPartCount] = {3, 3, 3, 3, 1, 2};

  // Truth on the IMU grid; the slower sensors read the latest grid state.
  StateVector truth = StateVector::Zero();
  truth[kZ] = -20.0;
  truth[kVx] = 1.5;
  double next_dvl = 0.0, next_depth = 0.0, next_usbl = 0.0;
  auto emit = [&](double time, int part) {
    Record r{time, part, {0, 0, 0}};
    for (int k = 0; k < sizes[part]; ++k) {
      const int i = first_index[part] + k;
      r.values[k] = truth[i] + rng.normal(std::sqrt(t[part].covariance(i, i)));
      if (is_angle_state(i)) r.values[k] = wrap_angle(r.values[k]);
    }
    if (part == kUsbl && rng.chance(0.02)) r.values[0] += 30.0;  // multipath outlier
    s.records.push_back(r);
  };
  for (int k = 0; k * imu_dt <= duration; ++k) {
    const double time = k * imu_dt;
    if (k > 0) truth = filter::process_model(truth, imu_dt);
    truth[kVyaw] = yaw_rate_at(time);
    // Slow roll/pitch oscillation so the attitude terms of the model are exercised.
    truth[kRoll] = 0.02 * std::sin(0.1 * time);
    truth[kPitch] = 0.03 * std::sin(0.07 * time);
    for (int part : {kImuOrientation, kImuRate, kImuAccel}) emit(time, part);
    for (auto [next, period, part] :
         {std::tuple{&next_dvl, 1.0 / 7.0, int{kDvl}}, std::tuple{&next_depth, 0.1, int{kDepth}},
          std::tuple{&next_usbl, 1.0, int{kUsbl}}}) {
      // Each sensor fires at its own rate; stamps fall between IMU samples.
      while (*next < time + imu_dt && *next <= duration) {
        if (*next >= time) emit(*next, part);
        *next += period;
      }
    }
  }
  std::stable_sort(s.records.begin(), s.records.end(),
                   [](const Record& a, const Record& b) { return a.time < b.time; });
  return s;
}

const Stream& stream() {
  static const Stream s = make_stream();
  return s;
}

FilterBaseParams bench_params() {
  FilterBaseParams params;
  params.initial_state[kZ] = -20.0;
  return params;
}

// Replays the first `count` records of the stream through any filter with process(Measurement),
// reusing one Measurement per part (as a log replay would) so only the filter is timed.
template <class Filter>
int replay(Filter& filter, const Stream& s, std::size_t count) {
  std::array<Measurement, kPartCount> parts = s.templates;
  const int first_index[kPartCount] = {kRoll, kVroll, kAx, kVx, kZ, kX};
  const int sizes[kPartCount] = {3, 3, 3, 3, 1, 2};
  int accepted = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const Record& r = s.records[i];
    Measurement& m = parts[r.part];
    m.time = r.time;
    for (int k = 0; k < sizes[r.part]; ++k) m.values[first_index[r.part] + k] = r.values[k];
    const auto result = filter.process(m);
    if constexpr (requires { result.correction; }) {
      accepted += result.correction.accepted;
    } else {
      accepted += result.accepted;
    }
  }
  return accepted;
}

struct FinalEstimate {
  StateVector state;
  StateMatrix covariance;
  int accepted = 0;
};

template <class Filter>
FinalEstimate run(Filter&& filter, std::size_t count) {
  FinalEstimate e;
  e.accepted = replay(filter, stream(), count);
  e.state = filter.state();
  e.covariance = filter.covariance();
  return e;
}

constexpr std::size_t kUkfRecords = 60000;  // about 6 minutes of the stream

ClockedEkf fast_ekf() { return ClockedEkf(bench_params()); }
reference::DenseReferenceEkf dense_ekf() {
  const FilterBaseParams p = bench_params();
  return {p.process_noise_covariance, p.initial_estimate_covariance, p.initial_state,
          p.dynamic_process_noise_covariance};
}
ClockedUkf fast_ukf() { return ClockedUkf(bench_params(), filter::UkfParams{}); }
reference::PlainReferenceUkf plain_ukf() {
  const FilterBaseParams p = bench_params();
  const filter::UkfParams u;
  return {p.process_noise_covariance,
          p.initial_estimate_covariance,
          p.initial_state,
          p.dynamic_process_noise_covariance,
          u.alpha,
          u.kappa,
          u.beta};
}

template <class MakeFilter>
void time_filter(benchmark::State& state, MakeFilter make, std::size_t count, FinalEstimate& e) {
  for (auto _ : state) {
    auto filter = make();
    e = run(filter, count);
    benchmark::DoNotOptimize(e.state.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(count));
  state.counters["measurements"] = static_cast<double>(count);
}

// Outside the timed loop: the reference must end where the fast filter does, to `tolerance`, with
// at most `decision_slack` gate decisions taken the other way (rounding can flip a d^2 that sits on
// the threshold).
void compare(benchmark::State& state, const FinalEstimate& fast, const FinalEstimate& reference, double tolerance,
             int decision_slack = 0) {
  const auto d = filter_test::relative_difference(fast.state, fast.covariance, reference.state, reference.covariance);
  state.counters["state_diff"] = d.state;
  state.counters["covariance_diff"] = d.covariance;
  state.counters["accepted_diff"] = std::abs(fast.accepted - reference.accepted);
  if (d.state > tolerance || d.covariance > tolerance || std::abs(fast.accepted - reference.accepted) > decision_slack)
    state.SkipWithError(("fast and reference filters disagree: state " + std::to_string(d.state) + ", covariance " +
                         std::to_string(d.covariance) + ", accepted " + std::to_string(fast.accepted) + " vs " +
                         std::to_string(reference.accepted))
                            .c_str());
}

void BM_Ekf15(benchmark::State& state) {
  FinalEstimate e;
  time_filter(state, fast_ekf, stream().records.size(), e);
}

void BM_DenseReferenceEkf(benchmark::State& state) {
  FinalEstimate e;
  time_filter(state, dense_ekf, stream().records.size(), e);
  compare(state, run(fast_ekf(), stream().records.size()), e, 1e-9);
}

void BM_Ukf15(benchmark::State& state) {
  FinalEstimate e;
  time_filter(state, fast_ukf, kUkfRecords, e);
}

void BM_PlainReferenceUkf(benchmark::State& state) {
  FinalEstimate e;
  time_filter(state, plain_ukf, kUkfRecords, e);
  // At ukf_localization_node's alpha = 1e-3 the sums cancel weights of 1e6: the two agree to
  // about 1e-8 relative, not the EKFs' 1e-13 (tests/filter/test_ukf15.cpp derives the bound), and
  // a USBL fix on the gate's edge can go either way.
  compare(state, run(fast_ukf(), kUkfRecords), e, 1e-5, 2);
}

// --- Missions -------------------------------------------------------------------------------

struct Mission {
  filter::FilterConfig config;
  filter::MeasurementStream stream;
  filter::Schedule schedule;
};

const Mission& mission(int which, filter::FilterType type) {
  static std::map<std::pair<int, int>, std::unique_ptr<Mission>> cache;
  auto& slot = cache[{which, static_cast<int>(type)}];
  if (!slot) {
    const std::filesystem::path root(NAVTUNE_SOURCE_DIR);
    const char* scenario = which == 0 ? "configs/scenarios/paper.yaml" : "configs/scenarios/litter-survey-1h.yaml";
    const log::MeasurementLog log = sim::simulate(config::load_scenario(root / scenario), 1);
    slot = std::make_unique<Mission>();
    slot->config = config::load_filter(root / "configs/filters/paper-imu-dvl-usbl.yaml");
    slot->config.type = type;
    slot->stream = filter::prepare_measurements(slot->config, log.sensors, log.manifest.transforms);
    slot->schedule = filter::make_schedule(slot->stream, slot->config.frequency, slot->config.sensor_timeout);
  }
  return *slot;
}

// The estimate a node would publish, kept as navtune run keeps it (one row per publication).
class Publications final : public filter::ScheduleObserver {
 public:
  void published(std::size_t, const filter::StateFilter& f) override { rows.push_back(f.state()); }
  std::vector<StateVector> rows;
};

// A plain reference driven by the node's steps. The references clock themselves from the stamps
// (process(z) predicts to z's stamp, then corrects); the schedule's predicts come as predict(dt),
// so every measurement is handed over stamped at the reference's own (initial) time, where
// process() only corrects.
template <class Reference>
std::vector<StateVector> run_reference_schedule(Reference& ref, const Mission& m) {
  filter::MeasurementFeed feed(m.stream);
  filter::NodeState node;
  std::vector<StateVector> rows;
  rows.reserve(m.schedule.publish_times.size());
  double clock = 0.0;
  for (const filter::Step& step : m.schedule.steps) {
    switch (step.kind) {
      case filter::StepKind::Arrive:
        feed.arrive(step.index, ref.state(), node.angular_acceleration);
        break;
      case filter::StepKind::Differentiate: {
        const Vec3 rate = ref.state().template segment<3>(kVroll);
        node.angular_acceleration = (rate - node.previous_rate) / step.dt;
        node.previous_rate = rate;
        break;
      }
      case filter::StepKind::Initialize:
      case filter::StepKind::Correct: {
        Measurement z = feed.at(step.index);
        if (step.kind == filter::StepKind::Initialize) clock = z.time;
        z.time = clock;
        ref.process(z);
        break;
      }
      case filter::StepKind::Predict:
        ref.predict(step.dt);
        break;
      case filter::StepKind::Publish:
        rows.push_back(ref.state());
        break;
    }
  }
  return rows;
}

// Measurements only: each one in stamp order, the filter's clock predicting to its stamp.
template <class Filter>
StateVector run_measurements(Filter& filter, const Mission& m) {
  filter::MeasurementFeed feed(m.stream);
  std::vector<std::size_t> order(m.stream.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return m.stream.time[a] < m.stream.time[b]; });
  for (std::size_t i : order) {
    // A lever-arm term from the state at the measurement (no angular acceleration: the same for both).
    if (m.stream.state_terms_of(i) != filter::kNoStateTerm) feed.arrive(i, filter.state(), Vec3::Zero());
    filter.process(feed.at(i));
  }
  return filter.state();
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class Fast, class Reference>
void time_mission(benchmark::State& state, const Mission& m, Fast make_fast, Reference make_reference,
                  double tolerance) {
  double fast_schedule = 0, ref_schedule = 0, fast_only = 0, ref_only = 0;
  double schedule_diff = 0, only_diff = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    const std::unique_ptr<filter::StateFilter> fast = filter::make_filter(m.config);
    filter::MeasurementFeed feed(m.stream);
    Publications published;
    published.rows.reserve(m.schedule.publish_times.size());
    filter::run_schedule(m.schedule, feed, *fast, published);
    fast_schedule += seconds_since(t0);

    t0 = std::chrono::steady_clock::now();
    auto ref = make_reference(m.config.base);
    const std::vector<StateVector> ref_rows = run_reference_schedule(ref, m);
    ref_schedule += seconds_since(t0);

    t0 = std::chrono::steady_clock::now();
    auto clocked = make_fast(m.config);
    const StateVector fast_end = run_measurements(clocked, m);
    fast_only += seconds_since(t0);

    t0 = std::chrono::steady_clock::now();
    auto ref_only_filter = make_reference(m.config.base);
    const StateVector ref_end = run_measurements(ref_only_filter, m);
    ref_only += seconds_since(t0);

    schedule_diff = ref_rows.empty() ? 0.0 : (published.rows.back() - ref_rows.back()).cwiseAbs().maxCoeff();
    only_diff = (fast_end - ref_end).cwiseAbs().maxCoeff();
    benchmark::DoNotOptimize(published.rows.data());
  }
  const double n = static_cast<double>(state.iterations()) * static_cast<double>(m.stream.size()) / 1e6;
  state.counters["measurements"] = static_cast<double>(m.stream.size());
  state.counters["schedule_us"] = fast_schedule / n;
  state.counters["schedule_reference_us"] = ref_schedule / n;
  state.counters["schedule_ratio"] = ref_schedule / fast_schedule;
  state.counters["only_us"] = fast_only / n;
  state.counters["only_reference_us"] = ref_only / n;
  state.counters["only_ratio"] = ref_only / fast_only;
  state.counters["schedule_end_diff"] = schedule_diff;
  state.counters["only_end_diff"] = only_diff;
  if (!(schedule_diff <= tolerance) || !(only_diff <= tolerance))
    state.SkipWithError("fast and reference filters end apart");
}

void BM_Mission(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  if (state.range(1) == 0) {
    const Mission& m = mission(which, filter::FilterType::Ekf);
    time_mission(
        state, m, [](const filter::FilterConfig& c) { return ClockedEkf(c.base); },
        [](const FilterBaseParams& p) {
          return reference::DenseReferenceEkf(p.process_noise_covariance, p.initial_estimate_covariance,
                                              p.initial_state, p.dynamic_process_noise_covariance);
        },
        1e-6);
  } else {
    const Mission& m = mission(which, filter::FilterType::Ukf);
    time_mission(
        state, m, [](const filter::FilterConfig& c) { return ClockedUkf(c.base, c.ukf); },
        [&](const FilterBaseParams& p) {
          return reference::PlainReferenceUkf(p.process_noise_covariance, p.initial_estimate_covariance,
                                              p.initial_state, p.dynamic_process_noise_covariance, m.config.ukf.alpha,
                                              m.config.ukf.kappa, m.config.ukf.beta);
        },
        1e-3);
  }
}

BENCHMARK(BM_Ekf15)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DenseReferenceEkf)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Ukf15)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlainReferenceUkf)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Mission)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"mission", "ukf"})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
