find_package(GTest 1.12 REQUIRED CONFIG)
include(GoogleTest)

# One test executable per module folder, so a module's tests build and run on their own.
file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS test_dirs)
  if(IS_DIRECTORY ${dir})
    get_filename_component(module ${dir} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(sources)
      add_executable(test_${module} ${sources})
      target_link_libraries(test_${module} PRIVATE navtune_all GTest::gtest_main)
      target_include_directories(test_${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
      target_compile_definitions(test_${module} PRIVATE
        NAVTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        NAVTUNE_CLI_PATH="$<TARGET_FILE:navtune>")
      add_dependencies(test_${module} navtune)
      gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60
                           PROPERTIES LABELS ${module})
    endif()
  endif()
endforeach()

# The recording tests write ROS 1 bags with rosbag_storage, CDR with Fast CDR and edit rosbag2
# databases with sqlite, as writers independent of navtune's readers.
if(TARGET test_recording)
  find_package(fastcdr REQUIRED CONFIG)
  target_link_libraries(test_recording PRIVATE navtune_ros1 fastcdr PkgConfig::SQLITE3)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/recording/ros1_writer.cpp PROPERTIES COMPILE_OPTIONS -std=c++17)
endif()

# Style is not a matter of review: every C++ file must be as clang-format leaves it.
add_test(NAME format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
set_tests_properties(format PROPERTIES LABELS style)

# MPI: `mpirun --oversubscribe -np 2|3 navtune select|tune` on small configurations
# (tests/mpi/*.yaml) must write byte for byte what one process writes, and a job that loses a
# rank must resume to the same files. Each case takes a few seconds.
find_program(NAVTUNE_MPIRUN NAMES mpirun REQUIRED)
foreach(case IN ITEMS select-2 select-3 select-metric-2 tune-2 tune-3 tune-starts-2 tune-starts-3 tune-resume simulate-on-root
                     resume-after-failure resume-after-kill refused-out)
  add_test(NAME mpi_${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/run_mpi_test.sh $<TARGET_FILE:navtune> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi-work ${case})
  set_tests_properties(mpi_${case} PROPERTIES LABELS mpi TIMEOUT 120
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()
