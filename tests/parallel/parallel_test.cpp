// The parallel module in one process: messages carry values bit for bit, a short message is an
// error, failures keep their type across ranks, and a single-process cluster needs no MPI.
#include "navtune/core/error.hpp"
#include "navtune/parallel/bytes.hpp"
#include "navtune/parallel/cluster.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace navtune::parallel {
namespace {

TEST(Bytes, RoundTripKeepsEveryBit) {
  const std::vector<double> values = {-0.0, std::numeric_limits<double>::denorm_min(), 0.1 + 0.2,
                                      std::numeric_limits<double>::infinity(), std::nan("0x5")};
  ByteWriter out;
  out.put(std::uint64_t{42}).put(-7).put(std::string_view("a,b\n\"c\"")).put(values).put(std::uint8_t{1});
  ByteReader in(out.bytes());
  EXPECT_EQ(in.get<std::uint64_t>(), 42u);
  EXPECT_EQ(in.get<int>(), -7);
  EXPECT_EQ(in.text(), "a,b\n\"c\"");
  const std::vector<double> back = in.doubles();
  ASSERT_EQ(back.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back[i]), std::bit_cast<std::uint64_t>(values[i])) << i;
  EXPECT_EQ(in.get<std::uint8_t>(), 1);
  EXPECT_TRUE(in.done());
}

TEST(Bytes, AShortMessageIsAnError) {
  const std::string bytes = ByteWriter().put(std::string_view("abcdef")).take();
  ByteReader cut(std::string_view(bytes).substr(0, bytes.size() - 1));
  EXPECT_THROW(cut.text(), InvalidArgument);
  const std::string claims_1000 = ByteWriter().put(std::uint64_t{1000}).take();
  ByteReader lying(claims_1000);
  EXPECT_THROW(lying.doubles(), InvalidArgument);
}

TEST(Failure, KeepsItsTypeAndNamesWhereItHappened) {
  const auto encoded = [](auto error) { return encode_failure(std::make_exception_ptr(error)); };
  try {
    rethrow_failure(encoded(IoError("disk full")), "rank 2 failed on suite s");
    FAIL() << "no throw";
  } catch (const IoError& e) {
    EXPECT_STREQ(e.what(), "rank 2 failed on suite s: disk full");
  }
  EXPECT_THROW(rethrow_failure(encoded(DataError("f.csv", 3, "bad")), "rank 1 failed"), DataError);
  EXPECT_THROW(rethrow_failure(encoded(ConfigError("f.yaml", 1, 2, "k", "bad")), "rank 1 failed"), ConfigError);
  EXPECT_THROW(rethrow_failure(encoded(InvalidArgument("no")), "rank 1 failed"), InvalidArgument);
  try {
    rethrow_failure(encoded(std::runtime_error("diverged")), "rank 3 failed");
    FAIL() << "no throw";
  } catch (const InvalidArgument&) {
    FAIL() << "a plain error became an InvalidArgument";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "rank 3 failed: diverged");
  }
}

TEST(Cluster, OneProcessRunsTheWorkItselfAndPassesItsErrorsOn) {
  const Cluster& one = Cluster::single();
  EXPECT_EQ(one.size(), 1);
  EXPECT_TRUE(one.is_root());
  EXPECT_FALSE(one.distributed());
  EXPECT_EQ(gather_checked(one, [] { return std::string("mine"); }), std::vector<std::string>{"mine"});
  EXPECT_EQ(broadcast_checked(one, [] { return std::string("root's"); }), "root's");
  EXPECT_EQ(one.all_gather("x"), std::vector<std::string>{"x"});
  EXPECT_THROW(gather_checked(one, []() -> std::string { throw DataError("f", 1, "bad"); }), DataError);
  EXPECT_FALSE(one.poll().has_value());
  // Without an MPI launcher's environment (ctest runs this without mpirun) the world is this
  // process alone and MPI is not started.
  EXPECT_EQ(Cluster::world().size(), 1);
}

}  // namespace
}  // namespace navtune::parallel
