#pragma once
// Seeded random streams. navtune does not use std::normal_distribution, whose output differs
// between standard libraries: the generator (xoshiro256++) and the normal transform (Marsaglia's
// polar method) are written here so the same seed gives the same numbers everywhere.
#include <cstdint>
#include <string_view>

namespace navtune {

class RngStream {
 public:
  /// A stream that depends only on (seed, name): each sensor gets its own stream, so adding or
  /// removing one sensor leaves the draws of the others unchanged.
  RngStream(std::uint64_t seed, std::string_view name);
  explicit RngStream(std::uint64_t seed);

  std::uint64_t next_u64();
  /// Uniform on [0, 1) with 53 random bits.
  double uniform();
  /// Standard normal N(0, 1).
  double normal();
  /// N(0, sigma^2).
  double normal(double sigma) { return sigma * normal(); }

 private:
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// 64-bit FNV-1a hash of a string (stable across platforms; used to derive stream seeds).
std::uint64_t fnv1a64(std::string_view text);

}  // namespace navtune
