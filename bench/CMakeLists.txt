find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE navtune_all benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE NAVTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# bench_import writes its one-hour ROS 1 bag with the recording tests' rosbag_storage writer.
target_sources(bench_import PRIVATE ${PROJECT_SOURCE_DIR}/tests/recording/ros1_writer.cpp)
target_include_directories(bench_import PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_import PRIVATE navtune_ros1)
set_source_files_properties(${PROJECT_SOURCE_DIR}/tests/recording/ros1_writer.cpp TARGET_DIRECTORY bench_import
                            PROPERTIES COMPILE_OPTIONS -std=c++17)
