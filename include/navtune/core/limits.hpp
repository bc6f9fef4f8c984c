#pragma once
// Every bound navtune puts on a count, rate, duration or size that comes from a file or the
// command line, in one place. Inputs are checked against them when they are read, before
// anything is allocated, so that a typo (`rate: 1e9`, `count: 100000000000`) is a clear error
// naming the file, line:column and key rather than std::bad_alloc or a silent wrap-around.
//
// The sizes derive from one memory cap. navtune's machines have 24 GiB and two cores, and a
// tuning run holds several simulated logs at once, so the data one input makes navtune hold is
// capped at 4 GiB. A row of a log table (truth: t + 15 states) costs 16 doubles = 128 B in
// memory and up to about 400 B more while it is formatted as or parsed from CSV text, so a row
// is budgeted at 512 B: 4 GiB / 512 B = 8,388,608 rows. That is a 15-hour mission with truth at
// 100 Hz and an IMU at 50 Hz, or 78 hours of a 30 Hz filter's estimate.
#include <cstddef>
#include <cstdint>

namespace navtune::limits {

inline constexpr double kMemoryCapBytes = 4.0 * 1024 * 1024 * 1024;
inline constexpr double kBytesPerRow = 512.0;
/// Rows of all the tables one log holds (truth, every sensor), or of one filter's estimate.
inline constexpr std::uint64_t kMaxRows = static_cast<std::uint64_t>(kMemoryCapBytes / kBytesPerRow);

/// Rates of sensors, of the truth and of a filter (Hz). No navigation sensor or filter runs
/// faster; the rows bound above usually binds first.
inline constexpr double kMaxRate = 1e5;
/// A mission's duration and a log's time span (last stamp minus first), in seconds: 11.6 days.
/// Longer is taken for a time-stamp error (a log row at t = 1e15).
inline constexpr double kMaxDuration = 1e6;
/// A compressed chunk of a recording (ROS 1 bz2/lz4, MCAP zstd/lz4) decompresses to at most this
/// many times its compressed size: real sensor recordings give 6-8 (robot_localization's test
/// bags, their rosbag2 MCAP conversions). A larger claim is refused before anything is allocated,
/// so the chunks a recording makes navtune hold at once are bounded by 100 times the file's size
/// (100 MB for a 1 MB file), whatever its headers say; an uncompressed chunk is read in place.
inline constexpr std::uint64_t kMaxDecompressionRatio = 100;
/// Vertices of a survey polygon (its self-intersection test is quadratic in them).
inline constexpr std::size_t kMaxPolygonVertices = 10'000;
/// Surfacings of one mission (each adds four phases to the trajectory).
inline constexpr double kMaxSurfacings = 1e5;

/// Seeds in one list (training, validation, an experiment's): each is one simulation and one
/// filter run per evaluation or configuration.
inline constexpr std::uint64_t kMaxSeeds = 10'000;
/// Optimiser iterations, and evaluations of one tuning run: every evaluation is kept in memory
/// (about 1 kB with 36 free parameters) and in the evaluation log, so 10^6 is about 1 GB.
inline constexpr std::uint64_t kMaxIterations = 1'000'000;
inline constexpr std::uint64_t kMaxEvaluations = 1'000'000;
/// A gradient's tape bound per seed (gradient.tape_memory_mb), in MB: 1e6 MB is a terabyte, so
/// larger is a typo (and would overflow the byte count on no machine, but means no bound anyway).
inline constexpr double kMaxTapeMemoryMb = 1e6;
// Starts of a multi-start tuning (each a whole optimisation).
inline constexpr std::uint64_t kMaxStarts = 1'000;
/// Candidate periods of one period search.
inline constexpr std::uint64_t kMaxPeriodCandidates = 1'000;
/// Threads and parallel jobs given on the command line.
inline constexpr std::uint64_t kMaxThreads = 1'024;
inline constexpr std::uint64_t kMaxJobs = 64;

/// Physical magnitudes. A noise standard deviation (any sensor unit) or amplitude of at most
/// 1e6 keeps its variance (1e12) and every sample far from overflow; coordinates within
/// 10,000 km cover any local ENU frame; depths within the deepest ocean trench.
inline constexpr double kMaxNoise = 1e6;
inline constexpr double kMaxCoordinate = 1e7;
inline constexpr double kMaxDepth = 11'000.0;
inline constexpr double kMaxSpeed = 100.0;  // m/s, and m/s^2 for accelerations; rad/s, rad/s^2

/// YAML documents: nesting depth (navtune's own files nest at most 5 levels) and nodes visited
/// (aliases can make a small text expand to exponentially many).
inline constexpr int kMaxYamlDepth = 64;
inline constexpr std::uint64_t kMaxYamlNodes = 1'000'000;
/// Bytes of one YAML configuration file (the largest navtune writes, a catalog, has 20 kB).
inline constexpr std::uint64_t kMaxYamlBytes = 16 * 1024 * 1024;

}  // namespace navtune::limits
