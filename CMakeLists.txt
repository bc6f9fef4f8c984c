cmake_minimum_required(VERSION 3.25)
project(navtune VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NAVTUNE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(NAVTUNE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(NAVTUNE_WERROR "Treat compiler warnings as errors (the test command's build)" OFF)
option(NAVTUNE_BUILD_FUZZERS "Build the libFuzzer targets (clang; see scripts/fuzz.sh)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED CONFIG)
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(Threads REQUIRED)
find_package(NLopt 2.7 REQUIRED CONFIG)
# Open MPI (Debian's openmpi-bin, libopenmpi-dev) for `mpirun -np N navtune select|tune`; only the
# parallel module includes and links it. Its library is linked straight into the executable,
# so MPI_Init and friends resolve to it and not to sequential MUMPS's dummies (see below).
# The C API from C++: without MPI's deprecated C++ bindings (libmpi_cxx).
set(MPI_CXX_SKIP_MPICXX TRUE)
find_package(MPI 3.1 REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED ipopt>=3.11)
# A lean imported target: Ipopt's headers and libipopt itself. Linking pkg-config's whole list
# would put sequential MUMPS's dummy MPI symbols ahead of a real MPI (see the toolchain notes).
find_library(IPOPT_LIBRARY NAMES ipopt HINTS ${IPOPT_LIBRARY_DIRS} REQUIRED)
add_library(navtune_ipopt INTERFACE)
target_include_directories(navtune_ipopt SYSTEM INTERFACE ${IPOPT_INCLUDE_DIRS})
target_compile_definitions(navtune_ipopt INTERFACE HAVE_CSTDDEF)
target_link_libraries(navtune_ipopt INTERFACE ${IPOPT_LIBRARY})

# Recordings (src/recording): ROS 1 bags through Debian's rosbag_storage, whose headers pull in
# ROS 2-era pluginlib/class_loader/rcpputils/rcutils/ament_index_cpp headers, each nested one
# folder down; rosbag2 sqlite3 storage; MCAP chunks compressed with zstd or lz4.
set(NAVTUNE_ROS1_INCLUDE_DIRS)
foreach(probe IN ITEMS pluginlib/class_loader.hpp class_loader/class_loader.hpp rcpputils/shared_library.hpp
                       rcutils/types.h ament_index_cpp/get_package_prefix.hpp)
  string(REPLACE "/" ";" parts ${probe})
  list(GET parts 0 package)
  find_path(NAVTUNE_${package}_INCLUDE_DIR ${probe} PATH_SUFFIXES ${package} REQUIRED)
  list(APPEND NAVTUNE_ROS1_INCLUDE_DIRS ${NAVTUNE_${package}_INCLUDE_DIR})
endforeach()
set(NAVTUNE_ROS1_LIBRARIES)
foreach(lib IN ITEMS rosbag_storage rostime cpp_common roscpp_serialization console_bridge roslz4 class_loader bz2)
  find_library(NAVTUNE_${lib}_LIBRARY ${lib} REQUIRED)
  list(APPEND NAVTUNE_ROS1_LIBRARIES ${NAVTUNE_${lib}_LIBRARY})
endforeach()
add_library(navtune_ros1 INTERFACE)
target_include_directories(navtune_ros1 SYSTEM INTERFACE ${NAVTUNE_ROS1_INCLUDE_DIRS})
target_link_libraries(navtune_ros1 INTERFACE ${NAVTUNE_ROS1_LIBRARIES})
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
# GNSS fixes to a local ENU frame (navtune import).
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)

# Bit-identical results are a requirement: keep the compiler from contracting a*b+c into FMAs
# differently in different translation units or builds.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(NAVTUNE_WERROR)
  add_compile_options(-Werror)
endif()
# GCC 12 reports false -Wrestrict positives inside libstdc++ string concatenation (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()

# One static library per module (src/<module>/, headers in include/navtune/<module>/), linked
# only to the modules below it. Each module sees the headers of its own folder and of the modules
# it links, nothing else: its include root in the build tree holds a link to its own header
# folder only, so an include against the direction fails to compile.
set(NAVTUNE_MODULE_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/module_include)
function(navtune_module name)
  cmake_parse_arguments(ARG "" "" "DEPENDS;PRIVATE_LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(navtune_${name} STATIC ${sources})
  set(root ${NAVTUNE_MODULE_INCLUDE_ROOT}/${name})
  file(MAKE_DIRECTORY ${root}/navtune)
  if(NOT EXISTS ${root}/navtune/${name})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/navtune/${name} ${root}/navtune/${name} SYMBOLIC)
  endif()
  target_include_directories(navtune_${name} PUBLIC ${root})
  foreach(dependency IN LISTS ARG_DEPENDS)
    target_link_libraries(navtune_${name} PUBLIC navtune_${dependency})
  endforeach()
  target_link_libraries(navtune_${name} PRIVATE ${ARG_PRIVATE_LIBS})
  set_property(GLOBAL APPEND PROPERTY NAVTUNE_MODULE_TARGETS navtune_${name})
endfunction()

configure_file(${PROJECT_SOURCE_DIR}/include/navtune/core/version.hpp.in
               ${PROJECT_BINARY_DIR}/generated/navtune/core/version.hpp @ONLY)

# From the ground up (see docs/architecture.md).
navtune_module(core)
target_include_directories(navtune_core PUBLIC ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(navtune_core PUBLIC Eigen3::Eigen Threads::Threads)
navtune_module(log DEPENDS core PRIVATE_LIBS yaml-cpp)
navtune_module(recording DEPENDS core log
               PRIVATE_LIBS navtune_ros1 PkgConfig::SQLITE3 PkgConfig::ZSTD PkgConfig::LZ4 PkgConfig::GEOGRAPHICLIB yaml-cpp)
# ROS 1's message headers use std::allocator<void>::rebind, which C++20 removed.
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/recording/ros1_bag.cpp PROPERTIES COMPILE_OPTIONS -std=c++17)
navtune_module(optim DEPENDS core PRIVATE_LIBS NLopt::nlopt navtune_ipopt)
navtune_module(parallel DEPENDS core PRIVATE_LIBS MPI::MPI_CXX)
navtune_module(sim DEPENDS core log)
navtune_module(filter DEPENDS core log)
navtune_module(eval DEPENDS core log filter sim)
navtune_module(check DEPENDS core log filter)
navtune_module(tuning DEPENDS core log sim filter eval optim parallel)
navtune_module(selection DEPENDS tuning)
navtune_module(report DEPENDS eval selection tuning)
navtune_module(config DEPENDS recording sim filter eval optim tuning selection PRIVATE_LIBS yaml-cpp)

# Everything, for the executable, the tests and the benchmarks.
get_property(NAVTUNE_MODULE_TARGETS GLOBAL PROPERTY NAVTUNE_MODULE_TARGETS)
add_library(navtune_all INTERFACE)
target_link_libraries(navtune_all INTERFACE ${NAVTUNE_MODULE_TARGETS})

file(GLOB NAVTUNE_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(navtune ${NAVTUNE_CLI_SOURCES})
target_link_libraries(navtune PRIVATE navtune_all CLI11::CLI11)

if(NAVTUNE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NAVTUNE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(NAVTUNE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz/libfuzzer)
endif()
