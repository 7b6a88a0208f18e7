# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK config needs MPI::MPI_C (see docs/building.md, "CMake").
project(Cablecell VERSION 0.1.0 DESCRIPTION "Workcell designer for reconfigurable suspended cable robots"
        HOMEPAGE_URL "https://example.invalid/cablecell" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CABLECELL_GUI "Build the Qt6/VTK designer (off: model + compute + command line only)" ON)
option(CABLECELL_TESTS "Build the tests" ON)
option(CABLECELL_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CABLECELL_WERROR "Treat warnings as errors" OFF)
option(CABLECELL_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(CABLECELL_TSAN "Build with ThreadSanitizer" OFF)
option(CABLECELL_FUZZ "Build the libFuzzer targets (clang)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(CablecellWarnings)
include(CablecellHardening)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(fcl REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

if(CABLECELL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CABLECELL_TSAN)
  # compute/src/parallel_for.hpp: std::threads instead of oneTBB, whose Debian build TSan cannot see into.
  add_compile_definitions(CABLECELL_STD_THREADS)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

add_subdirectory(model)
add_subdirectory(compute)
add_subdirectory(analysis)
if(CABLECELL_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(CABLECELL_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# Independent of the tests: a packager may build either, both or neither.
if(CABLECELL_BENCHMARKS)
  add_subdirectory(tests/benchmarks)
endif()
if(CABLECELL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(CablecellPackaging)
