// Ekf15 against the plain dense reference on a one-hour mixed stream:
//   IMU 50 Hz as three measurements (orientation, angular velocity, linear acceleration),
//   DVL 7 Hz (twist vx vy vz), depth 10 Hz (pose z), USBL 1 Hz (pose x y, with outliers and a
//   gate). items_per_second = measurements processed per second.
#include "../tests/filter/dense_reference_ekf.hpp"
#include "../tests/filter/test_support.hpp"

#include "navtune/filter/ekf15.hpp"
#include "navtune/filter/process_model.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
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

// Replays the stream through any filter with process(Measurement), reusing one Measurement per
// part (as a log replay would) so only the filter is timed.
template <class Filter>
int replay(Filter& filter, const Stream& s) {
  std::array<Measurement, kPartCount> parts = s.templates;
  const int first_index[kPartCount] = {kRoll, kVroll, kAx, kVx, kZ, kX};
  const int sizes[kPartCount] = {3, 3, 3, 3, 1, 2};
  int accepted = 0;
  for (const Record& r : s.records) {
    Measurement& m = parts[r.part];
    m.time = r.time;
    for (int k = 0; k < sizes[r.part]; ++k) m.values[first_index[r.part] + k] = r.values[k];
    const auto result = filter.process(m);
    if constexpr (std::is_same_v<Filter, ClockedEkf>) {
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

FinalEstimate run_fast() {
  ClockedEkf filter(bench_params());
  FinalEstimate e;
  e.accepted = replay(filter, stream());
  e.state = filter.state();
  e.covariance = filter.covariance();
  return e;
}

std::optional<FinalEstimate> fast_result;

void BM_Ekf15(benchmark::State& state) {
  const Stream& s = stream();
  FinalEstimate e;
  for (auto _ : state) {
    ClockedEkf filter(bench_params());
    e.accepted = replay(filter, s);
    benchmark::DoNotOptimize(filter.state().data());
    e.state = filter.state();
    e.covariance = filter.covariance();
  }
  fast_result = e;
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.records.size()));
  state.counters["measurements"] = static_cast<double>(s.records.size());
  state.counters["rejected"] = static_cast<double>(s.records.size() - 1 - e.accepted);
}

void BM_DenseReference(benchmark::State& state) {
  const Stream& s = stream();
  const FilterBaseParams params = bench_params();
  FinalEstimate e;
  for (auto _ : state) {
    reference::DenseReferenceEkf filter(params.process_noise_covariance, params.initial_estimate_covariance,
                                        params.initial_state, params.dynamic_process_noise_covariance);
    e.accepted = replay(filter, s);
    benchmark::DoNotOptimize(filter.state().data());
    e.state = filter.state();
    e.covariance = filter.covariance();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.records.size()));
  state.counters["measurements"] = static_cast<double>(s.records.size());

  // Outside the timed loop: the two implementations must end in the same place.
  if (!fast_result) fast_result = run_fast();
  const auto d = filter_test::relative_difference(fast_result->state, fast_result->covariance, e.state, e.covariance);
  state.counters["state_diff"] = d.state;
  state.counters["covariance_diff"] = d.covariance;
  if (d.state > 1e-9 || d.covariance > 1e-9 || fast_result->accepted != e.accepted) {
    state.SkipWithError(("fast and dense filters disagree: state " + std::to_string(d.state) + ", covariance " +
                         std::to_string(d.covariance) + ", accepted " + std::to_string(fast_result->accepted) + " vs " +
                         std::to_string(e.accepted))
                            .c_str());
  }
}

BENCHMARK(BM_Ekf15)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DenseReference)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
