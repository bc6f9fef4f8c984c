// predict, correct and process must not touch the heap. Eigen allocates with malloc (not
// operator new), so the test interposes malloc itself: on glibc the executable's definitions
// take precedence and forward to __libc_malloc and friends.
#include "test_support.hpp"

#include "navtune/filter/ekf15.hpp"
#include "navtune/filter/ukf15.hpp"

#include <Eigen/Core>

#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#define NAVTUNE_COUNT_MALLOC 1

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
}

namespace {
thread_local bool counting_allocations = false;
thread_local long allocation_count = 0;
}  // namespace

extern "C" {
void* malloc(std::size_t size) noexcept {
  if (counting_allocations) ++allocation_count;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  if (counting_allocations) ++allocation_count;
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) noexcept {
  if (counting_allocations) ++allocation_count;
  return __libc_realloc(pointer, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  if (counting_allocations) ++allocation_count;
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12;  // ENOMEM
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  if (counting_allocations) ++allocation_count;
  return __libc_memalign(alignment, size);
}
}
#endif

namespace navtune::filter {
namespace {

TEST(Ekf15, ProcessPredictAndCorrectDoNotAllocate) {
#ifndef NAVTUNE_COUNT_MALLOC
  GTEST_SKIP() << "malloc interposition needs glibc";
#else
  // The counter itself must see Eigen's heap allocations, or a zero below would prove nothing.
  counting_allocations = true;
  Eigen::MatrixXd probe = Eigen::MatrixXd::Identity(40, 40);
  counting_allocations = false;
  volatile double sink = probe.trace();
  ASSERT_EQ(sink, 40.0);
  ASSERT_GE(allocation_count, 1);
  allocation_count = 0;

  filter_test::RandomStream stream(31);
  std::vector<Measurement> measurements;
  for (int i = 0; i < 3000; ++i) measurements.push_back(stream.next());
  FilterBaseParams params;
  params.dynamic_process_noise_covariance = true;
  filter_test::ClockedEkf filter(params);
  int sizes_seen = 0;
  counting_allocations = true;
  for (const Measurement& m : measurements) {
    const filter::ProcessResult r = filter.process(m);
    sizes_seen = std::max(sizes_seen, r.correction.measured_count);
    filter.predict_to(m.time + 0.01);
  }
  counting_allocations = false;
  EXPECT_EQ(allocation_count, 0);
  EXPECT_EQ(sizes_seen, kStateSize);  // every size up to m = 15 went through
#endif
}

TEST(Ukf15, PredictAndCorrectDoNotAllocate) {
#ifndef NAVTUNE_COUNT_MALLOC
  GTEST_SKIP() << "malloc interposition needs glibc";
#else
  filter_test::RandomStream stream(32);
  std::vector<Measurement> measurements;
  for (int i = 0; i < 2000; ++i) measurements.push_back(stream.next());
  UkfParams ukf;
  ukf.alpha = 0.3;
  filter_test::ClockedUkf filter(FilterBaseParams{}, ukf);
  Tape tape;
  tape.reserve(20000, 20000 * 1000);
  int sizes_seen = 0;
  allocation_count = 0;
  counting_allocations = true;
  for (const Measurement& m : measurements) {
    const filter::ProcessResult r = filter.process(m);
    sizes_seen = std::max(sizes_seen, r.correction.measured_count);
    filter.predict_to(m.time + 0.01);
  }
  counting_allocations = false;
  EXPECT_EQ(allocation_count, 0);
  EXPECT_EQ(sizes_seen, kStateSize);
#endif
}

}  // namespace
}  // namespace navtune::filter
