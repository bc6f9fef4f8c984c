// Filter updates per second, each fast filter against its plain reference in one run, on a mixed
// stream: IMU 50 Hz as three measurements (orientation, angular velocity, linear acceleration),
// DVL 7 Hz (twist vx vy vz), depth 10 Hz (pose z), USBL 1 Hz (pose x y, with outliers and a
// gate). items_per_second = measurements processed per second; the EKFs run the whole hour, the
// UKFs (31 sigma points, 10-30 times the work) its first 6 minutes. Each reference run also checks
// that both filters end in the same place.
#include "../tests/filter/dense_reference_ekf.hpp"
#include "../tests/filter/plain_reference_ukf.hpp"
#include "../tests/filter/test_support.hpp"

#include "navtune/filter/ekf15.hpp"
#include "navtune/filter/process_model.hpp"
#include "navtune/filter/ukf15.hpp"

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

BENCHMARK(BM_Ekf15)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DenseReferenceEkf)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Ukf15)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlainReferenceUkf)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
