// Damaged copies of every fixture: cut short at many points, or with a few bytes flipped. None
// may crash, hang or throw anything but navtune's typed errors; a cut-short copy must be
// reported, and so must any flipped byte of an MCAP file whose CRCs cover it. (These tests were
// also run under -fsanitize=address,undefined.)
#include <algorithm>
#include <cstdlib>
#include <random>

#include "recording/recording_test_support.hpp"

namespace navtune::recording::testing {
namespace {

using navtune::testing::TempDir;

struct Outcome {
  bool failed = false;  // a navtune::Error (RecordingError, DataError or IoError)
  std::string what;
  std::uint64_t messages = 0;
};

// Opens and reads everything; any exception other than navtune::Error fails the test.
Outcome read_through(const std::filesystem::path& path) {
  Outcome out;
  try {
    Reader r(path);
    Message m;
    while (r.next(m)) ++out.messages;
  } catch (const navtune::Error& e) {
    out.failed = true;
    out.what = e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": untyped exception " << typeid(e).name() << ": " << e.what();
  } catch (...) {
    ADD_FAILURE() << path << ": unknown exception";
  }
  return out;
}

std::vector<std::size_t> cut_points(std::size_t size, int n) {
  std::vector<std::size_t> cuts = {0, 1, 4, 8, 12, 13, 16, 17, 100, 4096, 4200};
  for (int i = 1; i < n; ++i) cuts.push_back(size * i / n);
  cuts.push_back(size - 1);
  cuts.push_back(size - 8);
  cuts.push_back(size - 9);
  std::erase_if(cuts, [&](std::size_t c) { return c >= size; });
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  return cuts;
}

// A copy of a fixture file in `dir`, as `name`, with `edit` applied to its bytes.
template <typename Edit>
std::filesystem::path damaged(const TempDir& dir, const std::string& source, const std::string& name, Edit edit) {
  std::string bytes = navtune::testing::read_file(fixture(source));
  edit(bytes);
  const auto path = dir / name;
  navtune::testing::write_file(path, bytes);
  return path;
}

const std::vector<std::string> kFiles = {
    "test2.bag",           "x15_2017-11-18-22-17-01.bag", "ros2_test2/ros2_test2_0.db3", "ros2_test2_zstd.mcap",
    "ros2_test2_lz4.mcap", "ros2_test2_none.mcap"};

// 60 damaged copies per file; NAVTUNE_ROBUSTNESS_TRIALS=N for a longer run (by hand, under the
// sanitizers).
int trials_per_file() {
  const char* env = std::getenv("NAVTUNE_ROBUSTNESS_TRIALS");
  return env ? std::max(1, std::atoi(env)) : 60;
}

std::string extension_of(const std::string& file) { return std::filesystem::path(file).extension().string(); }

TEST(Robustness, EveryCutShortCopyIsReported) {
  TempDir dir("recording-cut");
  for (const auto& file : kFiles) {
    const std::size_t size = std::filesystem::file_size(fixture(file));
    for (const std::size_t cut : cut_points(size, 48)) {
      const auto path = damaged(dir, file, "cut" + extension_of(file), [&](std::string& b) { b.resize(cut); });
      const Outcome o = read_through(path);
      EXPECT_TRUE(o.failed) << file << " cut at " << cut << " of " << size << " read " << o.messages << " messages";
      if (o.failed) {
        EXPECT_NE(o.what.find(path.string()), std::string::npos) << o.what;
      }
    }
  }
}

TEST(Robustness, FlippedBytesNeverCrash) {
  TempDir dir("recording-flip");
  std::mt19937_64 rng(20240611);
  for (const auto& file : kFiles) {
    const std::size_t size = std::filesystem::file_size(fixture(file));
    int failed = 0;
    const int trials = trials_per_file();
    for (int trial = 0; trial < trials; ++trial) {
      std::vector<std::size_t> at(1 + trial % 3);
      for (auto& a : at) a = std::uniform_int_distribution<std::size_t>(0, size - 1)(rng);
      const auto path = damaged(dir, file, "flip" + extension_of(file), [&](std::string& b) {
        for (const auto a : at) b[a] = static_cast<char>(b[a] ^ 0x5a);
      });
      const Outcome o = read_through(path);
      failed += o.failed;
      // MCAP: the chunk, data-section and summary CRCs, the magics and the record structure
      // leave no byte unchecked in these files.
      if (extension_of(file) == ".mcap") {
        EXPECT_TRUE(o.failed) << file << " flipped at " << at[0];
      }
    }
    // Every format notices some of the damage (headers, structure, lengths).
    EXPECT_GT(failed, 0) << file;
  }
}

TEST(Robustness, FlipsInTheMcapHeaderAndFooterAreReported) {
  TempDir dir("recording-flip-ends");
  for (const std::string file : {"ros2_test2_zstd.mcap", "ros2_test2_none.mcap"}) {
    const std::size_t size = std::filesystem::file_size(fixture(file));
    for (std::size_t i = 0; i < 64; ++i) {
      for (const std::size_t at : {i, size - 1 - i}) {
        const auto path =
            damaged(dir, file, "ends.mcap", [&](std::string& b) { b[at] = static_cast<char>(b[at] ^ 1); });
        EXPECT_TRUE(read_through(path).failed) << file << " flipped at " << at;
      }
    }
  }
}

}  // namespace
}  // namespace navtune::recording::testing
