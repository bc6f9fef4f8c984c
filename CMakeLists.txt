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

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED CONFIG)
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(Threads REQUIRED)
find_package(NLopt 2.7 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED ipopt>=3.11)
# A lean imported target: Ipopt's headers and libipopt itself. Linking pkg-config's whole list
# would put sequential MUMPS's dummy MPI symbols ahead of a real MPI (see the toolchain notes).
find_library(IPOPT_LIBRARY NAMES ipopt HINTS ${IPOPT_LIBRARY_DIRS} REQUIRED)
add_library(navtune_ipopt INTERFACE)
target_include_directories(navtune_ipopt SYSTEM INTERFACE ${IPOPT_INCLUDE_DIRS})
target_compile_definitions(navtune_ipopt INTERFACE HAVE_CSTDDEF)
target_link_libraries(navtune_ipopt INTERFACE ${IPOPT_LIBRARY})

# Bit-identical results are a requirement: keep the compiler from contracting a*b+c into FMAs
# differently in different translation units or builds.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
# GCC 12 reports false -Wrestrict positives inside libstdc++ string concatenation (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()

# One library, one folder per module (see README "Architecture"). Sources are globbed per module
# so that the module folders are the single source of truth.
set(NAVTUNE_MODULES core log sim config filter eval report tuning)
# Generic optimisation back-ends (Ipopt, NLopt); a separate line so module lists stay easy to edit.
list(APPEND NAVTUNE_MODULES optim selection)
set(NAVTUNE_LIB_SOURCES)
foreach(module IN LISTS NAVTUNE_MODULES)
  file(GLOB module_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${module}/*.cpp)
  list(APPEND NAVTUNE_LIB_SOURCES ${module_sources})
endforeach()

configure_file(${PROJECT_SOURCE_DIR}/include/navtune/core/version.hpp.in
               ${PROJECT_BINARY_DIR}/generated/navtune/core/version.hpp @ONLY)

add_library(navtune_lib STATIC ${NAVTUNE_LIB_SOURCES})
target_include_directories(navtune_lib PUBLIC ${PROJECT_SOURCE_DIR}/include
                                              ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(navtune_lib PUBLIC Eigen3::Eigen Threads::Threads PRIVATE yaml-cpp NLopt::nlopt navtune_ipopt)

file(GLOB NAVTUNE_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(navtune ${NAVTUNE_CLI_SOURCES})
target_link_libraries(navtune PRIVATE navtune_lib CLI11::CLI11)

if(NAVTUNE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NAVTUNE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
