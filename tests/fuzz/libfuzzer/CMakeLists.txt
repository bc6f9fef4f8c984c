# libFuzzer targets, one per parser family (see tests/fuzz/fuzz_targets.hpp). Configured by
# scripts/fuzz.sh with clang and -fsanitize=fuzzer-no-link,address,undefined for everything.
foreach(pair yaml_config:YamlConfig manifest:Manifest csv_log:CsvLog ros1_bag:Ros1Bag mcap:Mcap db3:Db3
                  rosbag2_metadata:Rosbag2Metadata)
  string(REPLACE ":" ";" parts ${pair})
  list(GET parts 0 name)
  list(GET parts 1 target)
  add_executable(fuzz_${name} fuzz_target.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE NAVTUNE_FUZZ_TARGET=${target}
                             NAVTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(fuzz_${name} PRIVATE navtune_all)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
