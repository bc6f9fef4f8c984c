// A libFuzzer target for one parser family of tests/fuzz/fuzz_targets.hpp, chosen at compile
// time by NAVTUNE_FUZZ_TARGET (YamlConfig, Manifest, CsvLog, Ros1Bag, Mcap, Db3 or Rosbag2Metadata). Built by
// scripts/fuzz.sh with clang (-fsanitize=fuzzer,address,undefined); not part of the normal build.
#include "fuzz/fuzz_targets.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path scratch = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("navtune-fuzz-" + std::to_string(::getpid()));
    navtune::fuzz::prepare_workspace(dir, NAVTUNE_SOURCE_DIR);
    return dir;
  }();
  navtune::fuzz::run_one(navtune::fuzz::Target::NAVTUNE_FUZZ_TARGET,
                         std::string_view(reinterpret_cast<const char*>(data), size), scratch);
  return 0;
}
