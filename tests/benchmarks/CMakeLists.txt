# SPDX-License-Identifier: GPL-3.0-or-later
find_package(benchmark REQUIRED)
# One benchmark program per file; run them with `cmake --build --preset release --target benchmarks`
# or directly. They are never part of ctest: speed is measured, not asserted.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_benchmark.cpp)
add_custom_target(benchmarks)
foreach(source IN LISTS sources)
  get_filename_component(stem ${source} NAME_WE)
  add_executable(${stem} ${source})
  target_link_libraries(${stem} PRIVATE cablecell_analysis TBB::tbb fcl NLopt::nlopt benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${stem} PRIVATE CABLECELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(benchmarks ${stem})
endforeach()
